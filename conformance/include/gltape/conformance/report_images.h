// PNG files of the report: the frames themselves, thumbnails, and pictures
// of depth, stencil and of where the buffers differ.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gltape/conformance/image_compare.h"
#include "gltape/conformance/results.h"

namespace gltape::conformance {

// RGBA8, rows bottom-up as GL gives them (a PNG is written top row first).
struct Rgba {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

bool write_png(const std::string& path, const Rgba& image, std::string* error);
bool read_png(const std::string& path, Rgba* image, std::string* error);

// Box-filtered copy whose longer side is at most max_side (a copy when smaller).
Rgba thumbnail(const Rgba& image, uint32_t max_side);
Rgba color_image(const FrameView& f);
// Depth as greyscale, near bright, over the range [lo, hi] of window z.
Rgba depth_image(const FrameView& f, float lo, float hi);
// Stencil values as distinct colours (0 black).
Rgba stencil_image(const FrameView& f);
// Where buffer `kind` differs: a dimmed picture of A, pixels accepted by the
// position search in blue, failing pixels from yellow (small) to red (the
// largest difference). `cmp` must have been made with keep_classes.
Rgba difference_image(const FrameView& a, const FrameView& b, const FrameCompare& cmp, BufferKind kind);

// Writes the PNGs of one frame into report_dir/subdir and records their
// paths (relative to report_dir) in out->images. With details, also the
// difference, depth and stencil pictures.
bool write_frame_images(const std::string& report_dir, const std::string& subdir, const FrameView& a,
                        const FrameView& b, const FrameCompare& cmp, bool details, FrameResult* out,
                        std::string* error);

// mkdir -p
bool make_dirs(const std::string& path, std::string* error);

}  // namespace gltape::conformance
