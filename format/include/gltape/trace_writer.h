// Streaming trace writer (format/SPEC.md).
//
//   gltape::trace::TraceWriter w;
//   std::string err;
//   if (!w.open("out.gltape", header, {}, &err)) ...
//   w.begin_call(gltape::api::function(gltape::api::Fn::glVertex3f));
//   w.arg_f32(x); w.arg_f32(y); w.arg_f32(z);
//   w.end_call();
//   w.frame_end(ctx, width, height);
//   w.close();
//
// Not thread-safe: the caller serializes (the capture shim holds one lock per
// record so records keep their true order).  Compression and file writes run
// on a background thread; the calling thread only encodes into a buffer.
// After a write error the writer turns into a no-op and failed() says why.
//
// Whatever is encoded, no chunk's raw size exceeds WriterOptions::max_chunk_raw
// (the reader's limit): blobs larger than blob_part_bytes are written as blob
// parts, each in a chunk of its own; inline arrays too large for a record are
// stored as blobs; strings longer than max_chunk_raw / 64 bytes are cut to that
// length (format/SPEC.md, "Large data").
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gltape/api_model.h"
#include "gltape/trace_format.h"

namespace gltape::trace {

// Format 1.1: the blob part record (SPEC.md). These belong with the other
// constants in trace_format.h (Op::BlobPart, kVersionMinor = 1); they live
// here until that header moves to 1.1.
inline constexpr uint16_t kWriterVersionMinor = 1;
inline constexpr uint8_t kOpBlobPart = 12;
inline constexpr size_t kMinChunkRawLimit = 64u << 10;  // max_chunk_raw is raised to at least this

struct Header {
  std::vector<std::pair<std::string, std::string>> fields;  // creator, program, command_line, time...
  void set(const std::string& key, const std::string& value);
  const std::string* get(const std::string& key) const;
};

struct FramebufferConfig {
  uint32_t red = 8, green = 8, blue = 8, alpha = 8, depth = 24, stencil = 8;
  uint32_t accum_red = 0, accum_green = 0, accum_blue = 0, accum_alpha = 0;
  uint32_t samples = 0;
  bool double_buffered = true;
};

struct WriterOptions {
  size_t chunk_bytes = 1u << 20;  // raw bytes per chunk before compression
  int zstd_level = 1;
  bool background = true;        // compress on a background thread
  size_t max_queued_chunks = 8;  // the calling thread waits beyond this
  // No chunk's raw size exceeds this (clamped to [kMinChunkRawLimit,
  // kMaxChunkRaw]); chunk_bytes and blob_part_bytes are clamped to a quarter of it.
  size_t max_chunk_raw = kMaxChunkRaw;
  size_t blob_part_bytes = 16u << 20;  // blobs larger than this are written in parts of this size
};

class TraceWriter {
 public:
  TraceWriter();
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  bool open(const std::string& path, const Header& header, const WriterOptions& options, std::string* error);
  // Takes over an already open file descriptor (the shim opens with O_CLOEXEC itself).
  bool open_fd(int fd, const Header& header, const WriterOptions& options, std::string* error);
  bool is_open() const { return fd_ >= 0; }

  // --- calls ---
  void begin_call(const api::Function& fn);
  void arg_uint(uint64_t v) {
    reserve(10);
    p_ = put_varint(p_, v);
  }
  void arg_sint(int64_t v) {
    reserve(10);
    p_ = put_varint(p_, zigzag(v));
  }
  void arg_f32(float v) {
    reserve(4);
    std::memcpy(p_, &v, 4);
    p_ += 4;
  }
  void arg_f64(double v) {
    reserve(8);
    std::memcpy(p_, &v, 8);
    p_ += 8;
  }
  void arg_string(const char* s);  // nullptr allowed; cut to max_chunk_raw / 64 bytes
  void arg_null() {
    reserve(1);
    *p_++ = 0;
  }
  void arg_inline(const void* data, size_t size);  // small arrays, stored in the record (a blob if too large)
  void arg_blob(const void* data, size_t size);    // big data, stored once per content
  void arg_address(uint64_t address);              // a pointer not recorded as data
  void arg_array(const void* data, size_t size);   // inline or blob by size; null if !data
  void end_call();

  // Output data of the call just ended (glReadPixels pixels, glGenTextures names).
  void output(uint32_t param_index, const void* data, size_t size);
  // Client array contents read by the next draw call.
  void client_array(ClientArraySlot slot, uint32_t size, uint32_t type, uint32_t stride, uint32_t first,
                    const void* data, size_t bytes);

  // --- events ---
  void thread(uint32_t thread_index);
  void context(uint64_t ctx, uint64_t share, const FramebufferConfig& config);
  void context_destroy(uint64_t ctx);
  void make_current(uint64_t ctx, uint64_t drawable, uint32_t width, uint32_t height);
  void frame_end(uint64_t ctx, uint32_t width, uint32_t height);
  // Colour RGBA8, depth float window z, stencil uint8, rows bottom-up; any may be null.
  void snapshot(uint32_t width, uint32_t height, const void* rgba, const float* depth, const uint8_t* stencil);
  void untraced(const char* name);
  void note(const std::string& text);

  // Hand the current chunk to the compressor now (the shim calls it on a timer).
  void flush();
  // Asks end_call to flush at the next call boundary (async-signal-safe).
  void request_flush() { flush_requested_.store(true, std::memory_order_relaxed); }
  // Flush, write the frame index and the trailer, close the file.
  bool close(std::string* error = nullptr);

  bool failed() const { return failed_.load(std::memory_order_acquire); }
  std::string error() const;
  uint64_t calls() const { return calls_; }
  uint64_t frames() const { return frames_; }
  uint64_t bytes_written() const { return bytes_written_.load(); }

 private:
  struct Chunk {
    std::vector<uint8_t> raw;
    uint64_t first_call = 0;
    uint64_t first_frame = 0;
  };
  void reserve(size_t n) {
    if (static_cast<size_t>(end_ - p_) < n) grow(n);
  }
  void grow(size_t n);
  void begin_chunk();
  void op(Op o) {
    reserve(1);
    *p_++ = static_cast<uint8_t>(o);
  }
  void put_bytes(const void* data, size_t size);
  uint64_t intern_blob(const void* data, size_t size);
  void write_blob_parts(uint64_t id, const void* data, size_t size);
  void set_aside_record();
  void restore_record();
  void end_record() { maybe_flush(); }
  void maybe_flush();
  void compressor_loop();
  void write_chunk(Chunk& chunk);
  bool write_all(const void* data, size_t size);
  void fail(const std::string& why);
  bool write_header(const Header& header);

  int fd_ = -1;
  WriterOptions options_;
  std::vector<uint8_t> buf_;
  uint8_t* p_ = nullptr;
  uint8_t* end_ = nullptr;
  size_t call_start_ = 0;  // offset of the record being encoded
  // Limits derived from the options (open_fd): a chunk never holds more than
  // limit_ raw bytes; no record without its blobs exceeds record_max_.
  size_t limit_ = kMaxChunkRaw;
  size_t inline_max_ = kMaxChunkRaw / 64;  // longest inline array or string
  size_t record_max_ = 0;
  size_t part_bytes_ = 16u << 20;
  std::vector<uint8_t> carry_;  // the record being encoded, while a chunk goes out under it
  uint64_t chunk_first_call_ = 0;
  uint64_t chunk_first_frame_ = 0;
  uint64_t calls_ = 0;
  uint64_t frames_ = 0;
  uint64_t next_blob_ = 1;
  std::vector<uint32_t> local_id_;  // api index -> local id + 1 (0 = undefined)
  uint32_t next_local_ = 0;
  std::unordered_map<uint64_t, std::pair<uint64_t, size_t>> blobs_;  // hash -> (id, size)
  std::atomic<bool> flush_requested_{false};

  // Background compression.
  std::mutex mu_;
  std::condition_variable cv_;
  std::condition_variable cv_space_;
  std::deque<Chunk> queue_;
  bool stop_ = false;
  std::thread worker_;
  std::vector<std::vector<uint8_t>> spare_;  // recycled raw buffers
  // Written by the worker only.
  std::vector<uint8_t> zbuf_;
  void* zctx_ = nullptr;
  uint64_t file_offset_ = 0;
  std::vector<std::pair<uint64_t, uint64_t>> frame_index_;  // (first frame in chunk, chunk offset)
  std::vector<uint64_t> chunk_calls_;
  std::atomic<uint64_t> bytes_written_{0};
  std::atomic<bool> failed_{false};
  mutable std::mutex err_mu_;
  std::string error_;
};

}  // namespace gltape::trace
