// Constants and small encoders shared by the trace writer and reader.
// The byte layout is specified in format/SPEC.md; keep the two in step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace gltape::trace {

inline constexpr uint8_t kMagic[8] = {0x89, 'G', 'L', 'T', 'A', 'P', 'E', '\n'};
inline constexpr uint16_t kVersionMajor = 1;
inline constexpr uint16_t kVersionMinor = 0;
inline constexpr uint32_t kChunkMagic = 0x4b435447;  // "GTCK" little-endian
inline constexpr uint8_t kTrailerMagic[8] = {'G', 'T', 'E', 'N', 'D', 0, 0, 1};
inline constexpr size_t kChunkHeaderSize = 32;
inline constexpr size_t kMaxChunkRaw = 256u << 20;  // a reader refuses bigger chunks
inline constexpr size_t kMaxHeaderBytes = 1u << 20;
inline constexpr size_t kMaxParams = 16;

enum class ChunkType : uint8_t { Records = 1, Index = 2 };
enum class Codec : uint8_t { None = 0, Zstd = 1 };

// Record opcodes. Opcodes >= kFirstCallOp are calls of trace-local function
// (opcode - kFirstCallOp).
enum class Op : uint8_t {
  FunctionDef = 0,
  Thread = 1,
  FrameEnd = 2,
  Context = 3,
  MakeCurrent = 4,
  Blob = 5,
  Snapshot = 6,
  Untraced = 7,
  ContextDestroy = 8,
  Output = 9,
  ClientArray = 10,
  Note = 11,
};
inline constexpr uint64_t kFirstCallOp = 16;

// Array argument tags (low 2 bits of the first varint).
enum class ArrayTag : uint8_t { Null = 0, Inline = 1, Blob = 2, Address = 3 };

// Client array slots for ClientArray records.
enum class ClientArraySlot : uint8_t {
  Vertex = 0,
  Normal = 1,
  Color = 2,
  Index = 3,
  EdgeFlag = 4,
  FogCoord = 5,
  SecondaryColor = 6,
  TexCoord0 = 7,  // TexCoord0 + unit
  Interleaved = 31,
};

inline uint8_t* put_varint(uint8_t* p, uint64_t v) {
  while (v >= 0x80) {
    *p++ = static_cast<uint8_t>(v) | 0x80;
    v >>= 7;
  }
  *p++ = static_cast<uint8_t>(v);
  return p;
}
inline uint64_t zigzag(int64_t v) { return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63); }
inline int64_t unzigzag(uint64_t v) { return static_cast<int64_t>(v >> 1) ^ -static_cast<int64_t>(v & 1); }

inline void put_u16(uint8_t* p, uint16_t v) { std::memcpy(p, &v, 2); }
inline void put_u32(uint8_t* p, uint32_t v) { std::memcpy(p, &v, 4); }
inline void put_u64(uint8_t* p, uint64_t v) { std::memcpy(p, &v, 8); }
inline uint16_t get_u16(const uint8_t* p) {
  uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}
inline uint32_t get_u32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline uint64_t get_u64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// CRC-32C (Castagnoli) of a byte range.
uint32_t crc32c(const void* data, size_t size, uint32_t seed = 0);
// 64-bit content hash used to address blobs.
uint64_t hash64(const void* data, size_t size);

}  // namespace gltape::trace
