// Stored reference frames (format/FRAMES.md): every frame's colour (RGBA8),
// depth (float window z) and stencil (u8) as one backend rendered a trace,
// lossless and compressed, with the backend's and the trace's description.
//
//   gltape::frames::FramesWriter w;
//   if (!w.open("gears.frames", {{"backend", "soft"}, {"trace.file", "gears.gltape"}}, &err)) ...
//   w.write({frame, last_call, width, height, rgba, depth, stencil}, &err);  // each frame, in order
//   w.finish(&err);                                                         // the index and the trailer
//
//   gltape::frames::FramesReader r;
//   if (!r.open("gears.frames", &err)) ...
//   gltape::frames::StoredFrame f;
//   while (r.next(&f)) use(f);                 // one frame at a time: constant memory
//   if (!r.ok()) puts(r.error().c_str());      // "FILE: frame 3 at byte offset 81234: truncated ..."
//
// The reader holds two frames (the one returned and the one a delta-coded
// frame is relative to), never the whole file; it reads the frames in order
// without the index, so a file cut anywhere gives every frame before the cut.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace gltape::frames {

inline constexpr uint8_t kFramesMagic[8] = {0x89, 'G', 'L', 'F', 'R', 'M', 'S', '\n'};
inline constexpr uint16_t kFramesVersionMajor = 1;
inline constexpr uint16_t kFramesVersionMinor = 0;
inline constexpr uint32_t kFrameRecordMagic = 0x4d524647;  // "GFRM" little-endian
inline constexpr uint32_t kIndexRecordMagic = 0x58494647;  // "GFIX"
inline constexpr uint8_t kFramesTrailerMagic[8] = {'G', 'F', 'E', 'N', 'D', 0, 0, 1};
inline constexpr size_t kFrameRecordHeaderSize = 56;
inline constexpr size_t kIndexEntrySize = 48;
inline constexpr size_t kIndexHeaderSize = 16;
inline constexpr size_t kFramesTrailerSize = 16;
inline constexpr uint32_t kMaxFrameSide = 16384;   // a reader refuses larger frames
inline constexpr uint32_t kKeyframeInterval = 32;  // at most this many frames between frames without a delta

// Planes present (record header byte 12).
enum PlaneBits : uint8_t { kPlaneColor = 1, kPlaneDepth = 2, kPlaneStencil = 4 };
// How a frame's bytes were filtered before compression (record header byte 13).
enum class Filter : uint8_t {
  Planes = 0,    // byte planes only
  Temporal = 1,  // minus the previous frame's byte planes
  Spatial = 2,   // minus the previous byte of the same plane
};

using Fields = std::vector<std::pair<std::string, std::string>>;

// One frame to write: pointers into the caller's buffers (rows bottom-up,
// tightly packed); nullptr for a buffer the drawable lacks.
struct FrameData {
  uint64_t frame = 0;      // the frame number in the trace (from 0)
  uint64_t last_call = 0;  // the call after which the buffers were read (the frame's end)
  uint32_t width = 0, height = 0;
  const uint8_t* color = nullptr;  // width*height*4 RGBA8
  const float* depth = nullptr;    // width*height window z
  const uint8_t* stencil = nullptr;
};

// One frame read back.
struct StoredFrame {
  uint64_t frame = 0, last_call = 0;
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> color;  // empty when the frame has no colour plane
  std::vector<float> depth;
  std::vector<uint8_t> stencil;
  uint64_t offset = 0;       // byte offset of its record in the file
  uint64_t stored_size = 0;  // bytes the record takes in the file (header and payload)
};

struct IndexEntry {
  uint64_t frame = 0, last_call = 0, offset = 0;
  uint32_t width = 0, height = 0;
  uint8_t planes = 0;
  Filter filter = Filter::Planes;
  uint64_t stored_size = 0;
};

class FramesWriter {
 public:
  FramesWriter() = default;
  FramesWriter(const FramesWriter&) = delete;
  FramesWriter& operator=(const FramesWriter&) = delete;
  ~FramesWriter();

  // Creates (truncates) the file and writes its header with these fields
  // (keys without '=' or newlines; values any bytes but NUL).
  bool open(const std::string& path, const Fields& fields, std::string* error);
  // Appends one frame (frames in the order they were rendered).
  bool write(const FrameData& frame, std::string* error);
  // Writes the index and the trailer and closes the file.
  bool finish(std::string* error);

  uint64_t frames_written() const { return index_.size(); }
  uint64_t bytes_written() const { return offset_; }
  uint64_t raw_bytes() const { return raw_bytes_; }  // the frames' unfiltered, uncompressed size

 private:
  bool put(const void* data, size_t size, std::string* error);

  std::FILE* file_ = nullptr;
  std::string path_;
  uint64_t offset_ = 0;
  uint64_t raw_bytes_ = 0;
  void* zctx_ = nullptr;
  std::vector<uint8_t> previous_, planes_, filtered_, best_, zbuf_;
  uint32_t previous_width_ = 0, previous_height_ = 0;
  uint8_t previous_planes_ = 0;
  std::vector<IndexEntry> index_;
};

class FramesReader {
 public:
  FramesReader() = default;
  FramesReader(const FramesReader&) = delete;
  FramesReader& operator=(const FramesReader&) = delete;
  ~FramesReader();

  // Opens the file and reads its header. False and a one-line *error
  // ("FILE: not a gltape frames file", a version it does not know...).
  bool open(const std::string& path, std::string* error);
  const Fields& fields() const { return fields_; }
  std::string field(const std::string& key) const;  // "" when absent

  // The next frame in file order. False at the end (ok() true) or at damage
  // (ok() false, error() names the file, the frame and the byte offset).
  bool next(StoredFrame* out);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  // After next() returned false with ok(): whether the file ended with its
  // index and trailer (false: the writer did not finish; every frame it
  // wrote was still read).
  bool complete() const { return complete_; }
  uint64_t frames_read() const { return frames_read_; }

  // The index at the end of the file (no frame payload is read). False when
  // the file has no valid trailer or index (use next() to scan instead).
  bool read_index(std::vector<IndexEntry>* out, std::string* error);

 private:
  bool fail(const std::string& what);

  std::FILE* file_ = nullptr;
  std::string path_;
  uint64_t file_size_ = 0, offset_ = 0, frames_read_ = 0;
  Fields fields_;
  std::string error_;
  bool complete_ = false, ended_ = false;
  void* dctx_ = nullptr;
  std::vector<uint8_t> previous_, filtered_, zbuf_;
  uint32_t previous_width_ = 0, previous_height_ = 0;
  uint8_t previous_planes_ = 0;
  uint64_t previous_frame_ = 0;
  bool have_previous_ = false;
};

// A trace's identity as a frames file records it: trace.file (the name
// without directories), trace.size, trace.crc32c (8 hex digits, of the whole
// file, read in pieces) and trace.header.KEY for each of `header`.
bool trace_identity(const std::string& trace_path, const Fields& header, Fields* out, std::string* error);

// Bytes of a frame's planes before filtering: 4 per pixel of colour, 4 of
// depth, 1 of stencil, for the planes present.
uint64_t raw_frame_bytes(uint32_t width, uint32_t height, uint8_t planes);

}  // namespace gltape::frames
