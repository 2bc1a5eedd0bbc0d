// Compressed texture formats softgl decodes on upload (glCompressedTexImage*):
// EXT_texture_compression_s3tc (DXT1 RGB and RGBA, DXT3, DXT5) and
// ARB_texture_compression_rgtc (RED_RGTC1, SIGNED_RED_RGTC1, RG_RGTC2,
// SIGNED_RG_RGTC2), the sRGB DXT formats EXT_texture_sRGB adds with
// S3TC (their texels sRGB-encoded), EXT_texture_compression_latc's
// LATC1/LATC2 (RGTC's blocks of luminance, and of luminance and alpha) and
// ATI_texture_compression_3dc's LUMINANCE_ALPHA_3DC (LATC2's blocks). Each 4x4 block is decoded to texels exactly as the
// extension specs give them, in the integer arithmetic Mesa's decoders use:
// 5- and 6-bit colour endpoints widened to 8 bits by replicating their high
// bits, the interpolated colours (2 c0 + c1) / 3 and (c0 + c1) / 2, the
// interpolated alphas and red/green values (k a0 + (n - k) a1) / n truncated.
// The texels are then stored as the format's 8-bit unsigned (or signed)
// normalized components; the blocks themselves are not kept.
//
//   const CompressedFormat* f = compressed_format(GL_COMPRESSED_RGBA_S3TC_DXT5_EXT);
//   uint8_t rgba[16][4];               // (signed formats: int8_t codes as bytes)
//   decode_block(*f, block, rgba);     // texel (i, j) of the block at rgba[j * 4 + i]
#pragma once
#include <cstddef>
#include <cstdint>

#include "main/context.h"

// ATI_texture_compression_3dc's one format (not in Khronos' glext.h)
#ifndef GL_COMPRESSED_LUMINANCE_ALPHA_3DC_ATI
#define GL_COMPRESSED_LUMINANCE_ALPHA_3DC_ATI 0x8837
#endif

namespace sgl {

struct CompressedFormat {
  GLenum internal_format;
  GLenum base;      // GL_RGB, GL_RGBA, GL_RED, GL_RG, GL_LUMINANCE or GL_LUMINANCE_ALPHA
  int block_bytes;  // 8 or 16 per 4x4 block
  bool is_signed;   // the SIGNED_*_RGTC formats: codes are int8_t
};

// The format of a compressed internal format, or null when softgl does not
// decode it.
const CompressedFormat* compressed_format(GLenum internal_format);

// Bytes of a w x h image of the format (whole blocks: ceil(w / 4) * ceil(h / 4)).
size_t compressed_image_bytes(const CompressedFormat& f, int w, int h);

// The 16 texels of one block, row j column i at out[j * 4 + i], as RGBA
// bytes: missing components 0 (green, blue) and 255 (alpha); the signed
// formats give their red and green (LATC: luminance in red, alpha) codes as
// int8_t stored in the bytes.
void decode_block(const CompressedFormat& f, const uint8_t* block, uint8_t out[16][4]);

// The internal formats softgl decodes, for GL_COMPRESSED_TEXTURE_FORMATS
// (the eight S3TC and RGTC ones; the sRGB DXT, LATC and 3DC ones are taken but not listed).
extern const GLenum kCompressedTextureFormats[];
extern const int kCompressedTextureFormatCount;

}  // namespace sgl
