// Trace writer: encodes records into a chunk buffer on the calling thread,
// compresses and writes chunks on a background thread (format/SPEC.md).
#include "gltape/trace_writer.h"

#include <fcntl.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace gltape::trace {

void Header::set(const std::string& key, const std::string& value) {
  for (auto& f : fields)
    if (f.first == key) {
      f.second = value;
      return;
    }
  fields.emplace_back(key, value);
}

const std::string* Header::get(const std::string& key) const {
  for (const auto& f : fields)
    if (f.first == key) return &f.second;
  return nullptr;
}

TraceWriter::TraceWriter() = default;

TraceWriter::~TraceWriter() {
  if (fd_ >= 0) close();
}

bool TraceWriter::open(const std::string& path, const Header& header, const WriterOptions& options,
                       std::string* error) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (error) *error = path + ": " + std::strerror(errno);
    return false;
  }
  return open_fd(fd, header, options, error);
}

bool TraceWriter::open_fd(int fd, const Header& header, const WriterOptions& options, std::string* error) {
  fd_ = fd;
  options_ = options;
  // Every chunk must stay readable: no raw size over limit_ (format/SPEC.md,
  // "Large data"). A record without its blobs is at most record_max_ bytes
  // (its opcode, kMaxParams arguments and a return value, each a varint and
  // at most inline_max_ bytes); a chunk is handed on at a record boundary
  // past chunk_bytes (<= limit_ / 4); a blob goes in whole only while the
  // chunk keeps room for the rest of its record, and one larger than
  // part_bytes_ (<= limit_ / 4) goes in parts, each in a chunk of its own.
  limit_ = std::clamp(options_.max_chunk_raw, kMinChunkRawLimit, kMaxChunkRaw);
  options_.max_chunk_raw = limit_;
  inline_max_ = limit_ / 64;
  record_max_ = 10 + (kMaxParams + 1) * (11 + inline_max_);
  options_.chunk_bytes = std::clamp(options_.chunk_bytes, size_t{4096}, limit_ / 4);
  part_bytes_ = std::clamp(options_.blob_part_bytes, size_t{1024}, limit_ / 4);
  options_.blob_part_bytes = part_bytes_;
  local_id_.assign(api::kFunctionCount, 0);
  if (!write_header(header)) {
    if (error) *error = this->error();
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  zctx_ = ZSTD_createCCtx();
  auto* z = static_cast<ZSTD_CCtx*>(zctx_);
  ZSTD_CCtx_setParameter(z, ZSTD_c_compressionLevel, options_.zstd_level);
  // GL streams repeat at long distances (the same mesh every frame):
  // long-distance matching finds those repeats cheaply.
  ZSTD_CCtx_setParameter(z, ZSTD_c_enableLongDistanceMatching, 1);
  begin_chunk();
  if (options_.background) worker_ = std::thread([this] { compressor_loop(); });
  return true;
}

bool TraceWriter::write_header(const Header& header) {
  std::vector<uint8_t> text;
  for (const auto& [k, v] : header.fields) {
    text.insert(text.end(), k.begin(), k.end());
    text.push_back('=');
    for (char c : v) text.push_back(c == '\n' ? ' ' : static_cast<uint8_t>(c));
    text.push_back('\n');
  }
  std::vector<uint8_t> out(8 + 2 + 2 + 4);
  std::memcpy(out.data(), kMagic, 8);
  put_u16(out.data() + 8, kVersionMajor);
  put_u16(out.data() + 10, kWriterVersionMinor);
  put_u32(out.data() + 12, static_cast<uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
  uint8_t crc[4];
  put_u32(crc, crc32c(out.data() + 8, out.size() - 8));
  out.insert(out.end(), crc, crc + 4);
  return write_all(out.data(), out.size());
}

void TraceWriter::begin_chunk() {
  if (buf_.capacity() == 0) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!spare_.empty()) {
      buf_ = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  // (not up to a recycled buffer's capacity: resize zero-fills what it adds)
  buf_.resize(options_.chunk_bytes + (options_.chunk_bytes >> 2));
  p_ = buf_.data();
  end_ = buf_.data() + buf_.size();
  chunk_first_call_ = calls_;
  chunk_first_frame_ = frames_;
}

void TraceWriter::grow(size_t n) {
  size_t used = static_cast<size_t>(p_ - buf_.data());
  size_t want = std::max(buf_.size() * 2, used + n + 1024);
  buf_.resize(want);
  p_ = buf_.data() + used;
  end_ = buf_.data() + buf_.size();
}

void TraceWriter::put_bytes(const void* data, size_t size) {
  reserve(size);
  if (size) std::memcpy(p_, data, size);
  p_ += size;
}

void TraceWriter::begin_call(const api::Function& fn) {
  size_t index = api::index_of(&fn);
  uint32_t local = local_id_[index];
  if (local == 0) {
    local = ++next_local_;
    local_id_[index] = local;
    op(Op::FunctionDef);
    reserve(10);
    p_ = put_varint(p_, local - 1);
    arg_string(fn.name);
    reserve(2 + 10);
    *p_++ = static_cast<uint8_t>(fn.api);
    *p_++ = static_cast<uint8_t>(fn.ret);
    p_ = put_varint(p_, fn.nparams);
    for (const auto& prm : fn.param_span()) {
      reserve(2);
      *p_++ = static_cast<uint8_t>(prm.kind);
      *p_++ = static_cast<uint8_t>(prm.elem);
      arg_string(prm.name);
      arg_string(prm.group);
    }
  }
  call_start_ = static_cast<size_t>(p_ - buf_.data());
  reserve(10);
  p_ = put_varint(p_, kFirstCallOp + local - 1);
}

void TraceWriter::arg_string(const char* s) {
  if (!s) {
    arg_null();
    return;
  }
  size_t n = strnlen(s, inline_max_);  // longer strings are cut: a record must fit a chunk
  reserve(10 + n);
  p_ = put_varint(p_, n + 1);
  std::memcpy(p_, s, n);
  p_ += n;
}

void TraceWriter::arg_inline(const void* data, size_t size) {
  if (!data) {
    arg_null();
    return;
  }
  if (size > inline_max_) {
    arg_blob(data, size);
    return;
  }  // too large for one record
  reserve(10 + size);
  p_ = put_varint(p_, (static_cast<uint64_t>(size) << 2) | static_cast<uint64_t>(ArrayTag::Inline));
  if (size) std::memcpy(p_, data, size);
  p_ += size;
}

uint64_t TraceWriter::intern_blob(const void* data, size_t size) {
  uint64_t h = hash64(data, size);
  auto it = blobs_.find(h);
  if (it != blobs_.end() && it->second.second == size) return it->second.first;
  uint64_t id = next_blob_++;
  blobs_[h] = {id, size};
  if (size > part_bytes_) {
    write_blob_parts(id, data, size);
    return id;
  }
  uint8_t head[21];
  uint8_t* q = head;
  *q++ = static_cast<uint8_t>(Op::Blob);
  q = put_varint(q, id);
  q = put_varint(q, size);
  size_t head_len = static_cast<size_t>(q - head);
  // Room for the blob and the rest of its record, or the records before
  // this one go out first.
  if (static_cast<size_t>(p_ - buf_.data()) + head_len + size + record_max_ > limit_ && call_start_ > 0) {
    set_aside_record();
    restore_record();
  }
  // The blob record must precede the call that names it: insert it before
  // the call's bytes written so far (a few bytes) by moving them up.
  size_t partial = static_cast<size_t>(p_ - buf_.data()) - call_start_;
  reserve(head_len + size);
  uint8_t* start = buf_.data() + call_start_;
  std::memmove(start + head_len + size, start, partial);
  std::memcpy(start, head, head_len);
  std::memcpy(start + head_len, data, size);
  p_ += head_len + size;
  call_start_ += head_len + size;
  return id;
}

// The complete records before the record being encoded go out as a chunk;
// the record's bytes so far wait in carry_ until restore_record() puts them
// at the start of the next chunk.
void TraceWriter::set_aside_record() {
  uint8_t* start = buf_.data() + call_start_;
  carry_.assign(start, p_);
  p_ = start;
  flush();
}

void TraceWriter::restore_record() {
  call_start_ = static_cast<size_t>(p_ - buf_.data());
  put_bytes(carry_.data(), carry_.size());
}

// A blob too large for one record: parts of part_bytes_, in order, each the
// only record of its chunk, all before the record that names the blob.
void TraceWriter::write_blob_parts(uint64_t id, const void* data, size_t size) {
  set_aside_record();
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (size_t offset = 0; offset < size;) {
    size_t n = std::min(part_bytes_, size - offset);
    reserve(1 + 4 * 10);
    *p_++ = kOpBlobPart;
    p_ = put_varint(p_, id);
    p_ = put_varint(p_, size);
    p_ = put_varint(p_, offset);
    p_ = put_varint(p_, n);
    put_bytes(bytes + offset, n);
    offset += n;
    flush();
  }
  restore_record();
}

void TraceWriter::arg_blob(const void* data, size_t size) {
  if (!data) {
    arg_null();
    return;
  }
  uint64_t id = intern_blob(data, size);
  reserve(10);
  p_ = put_varint(p_, (id << 2) | static_cast<uint64_t>(ArrayTag::Blob));
}

void TraceWriter::arg_address(uint64_t address) {
  reserve(11);
  *p_++ = static_cast<uint8_t>(ArrayTag::Address);
  p_ = put_varint(p_, address);
}

void TraceWriter::arg_array(const void* data, size_t size) {
  if (!data) arg_null();
  else if (size <= 64) arg_inline(data, size);
  else arg_blob(data, size);
}

void TraceWriter::end_call() {
  ++calls_;
  maybe_flush();
}

void TraceWriter::maybe_flush() {
  if (static_cast<size_t>(p_ - buf_.data()) >= options_.chunk_bytes || flush_requested_.load(std::memory_order_relaxed))
    flush();
}

void TraceWriter::output(uint32_t param_index, const void* data, size_t size) {
  call_start_ = static_cast<size_t>(p_ - buf_.data());
  op(Op::Output);
  reserve(10);
  p_ = put_varint(p_, param_index);
  arg_array(data, size);
  maybe_flush();
}

void TraceWriter::client_array(ClientArraySlot slot, uint32_t size, uint32_t type, uint32_t stride, uint32_t first,
                               const void* data, size_t bytes) {
  call_start_ = static_cast<size_t>(p_ - buf_.data());
  op(Op::ClientArray);
  reserve(50);
  p_ = put_varint(p_, static_cast<uint64_t>(slot));
  p_ = put_varint(p_, size);
  p_ = put_varint(p_, type);
  p_ = put_varint(p_, stride);
  p_ = put_varint(p_, first);
  arg_array(data, bytes);
  end_record();
}

void TraceWriter::thread(uint32_t thread_index) {
  op(Op::Thread);
  reserve(10);
  p_ = put_varint(p_, thread_index);
  end_record();
}

void TraceWriter::context(uint64_t ctx, uint64_t share, const FramebufferConfig& c) {
  op(Op::Context);
  reserve(16 * 10);
  for (uint64_t v :
       {ctx, share, uint64_t{c.red}, uint64_t{c.green}, uint64_t{c.blue}, uint64_t{c.alpha}, uint64_t{c.depth},
        uint64_t{c.stencil}, uint64_t{c.accum_red}, uint64_t{c.accum_green}, uint64_t{c.accum_blue},
        uint64_t{c.accum_alpha}, uint64_t{c.samples}, uint64_t{c.double_buffered ? 1u : 0u}})
    p_ = put_varint(p_, v);
  end_record();
}

void TraceWriter::context_destroy(uint64_t ctx) {
  op(Op::ContextDestroy);
  reserve(10);
  p_ = put_varint(p_, ctx);
  end_record();
}

void TraceWriter::make_current(uint64_t ctx, uint64_t drawable, uint32_t width, uint32_t height) {
  op(Op::MakeCurrent);
  reserve(40);
  p_ = put_varint(p_, ctx);
  p_ = put_varint(p_, drawable);
  p_ = put_varint(p_, width);
  p_ = put_varint(p_, height);
  end_record();
}

void TraceWriter::frame_end(uint64_t ctx, uint32_t width, uint32_t height) {
  op(Op::FrameEnd);
  reserve(30);
  p_ = put_varint(p_, ctx);
  p_ = put_varint(p_, width);
  p_ = put_varint(p_, height);
  ++frames_;
  maybe_flush();
}

void TraceWriter::snapshot(uint32_t width, uint32_t height, const void* rgba, const float* depth,
                           const uint8_t* stencil) {
  size_t n = static_cast<size_t>(width) * height;
  call_start_ = static_cast<size_t>(p_ - buf_.data());
  op(Op::Snapshot);
  reserve(20);
  p_ = put_varint(p_, width);
  p_ = put_varint(p_, height);
  arg_array(rgba, rgba ? n * 4 : 0);
  arg_array(depth, depth ? n * 4 : 0);
  arg_array(stencil, stencil ? n : 0);
  maybe_flush();
}

void TraceWriter::untraced(const char* name) {
  op(Op::Untraced);
  arg_string(name);
  end_record();
}

void TraceWriter::note(const std::string& text) {
  op(Op::Note);
  arg_string(text.c_str());
  end_record();
}

void TraceWriter::flush() {
  flush_requested_.store(false, std::memory_order_relaxed);
  if (fd_ < 0 || p_ == buf_.data()) return;
  Chunk chunk;
  buf_.resize(static_cast<size_t>(p_ - buf_.data()));
  chunk.raw = std::move(buf_);
  chunk.first_call = chunk_first_call_;
  chunk.first_frame = chunk_first_frame_;
  buf_ = {};
  if (options_.background) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_space_.wait(lock, [&] { return queue_.size() < options_.max_queued_chunks || stop_; });
    queue_.push_back(std::move(chunk));
    cv_.notify_one();
  } else {
    write_chunk(chunk);
    if (chunk.raw.capacity() <= 2 * (options_.chunk_bytes + (options_.chunk_bytes >> 2)))
      spare_.push_back(std::move(chunk.raw));
  }
  begin_chunk();
}

void TraceWriter::compressor_loop() {
  for (;;) {
    Chunk chunk;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return !queue_.empty() || stop_; });
      if (queue_.empty()) return;
      chunk = std::move(queue_.front());
      queue_.pop_front();
    }
    write_chunk(chunk);
    std::lock_guard<std::mutex> lock(mu_);
    // (a buffer grown for a large blob is not kept)
    if (spare_.size() < 2 && chunk.raw.capacity() <= 2 * (options_.chunk_bytes + (options_.chunk_bytes >> 2)))
      spare_.push_back(std::move(chunk.raw));
    cv_space_.notify_one();
  }
}

void TraceWriter::write_chunk(Chunk& chunk) {
  if (failed()) return;
  size_t bound = ZSTD_compressBound(chunk.raw.size());
  zbuf_.resize(kChunkHeaderSize + bound);
  size_t z = ZSTD_compress2(static_cast<ZSTD_CCtx*>(zctx_), zbuf_.data() + kChunkHeaderSize, bound, chunk.raw.data(),
                            chunk.raw.size());
  if (ZSTD_isError(z)) {
    fail(std::string("zstd: ") + ZSTD_getErrorName(z));
    return;
  }
  // Data that does not compress is stored: the stored size never exceeds
  // the raw size (the reader's limit applies to both).
  Codec codec = Codec::Zstd;
  if (z >= chunk.raw.size()) {
    codec = Codec::None;
    z = chunk.raw.size();
    std::memcpy(zbuf_.data() + kChunkHeaderSize, chunk.raw.data(), z);
  }
  uint8_t* h = zbuf_.data();
  put_u32(h, kChunkMagic);
  h[4] = static_cast<uint8_t>(ChunkType::Records);
  h[5] = static_cast<uint8_t>(codec);
  put_u16(h + 6, 0);
  put_u32(h + 8, static_cast<uint32_t>(z));
  put_u32(h + 12, static_cast<uint32_t>(chunk.raw.size()));
  put_u64(h + 16, chunk.first_call);
  put_u32(h + 24, crc32c(zbuf_.data() + kChunkHeaderSize, z));
  put_u32(h + 28, crc32c(h, 28));
  uint64_t offset = file_offset_;
  if (write_all(zbuf_.data(), kChunkHeaderSize + z)) {
    frame_index_.emplace_back(chunk.first_frame, offset);
    chunk_calls_.push_back(chunk.first_call);
  }
}

bool TraceWriter::write_all(const void* data, size_t size) {
  const auto* p = static_cast<const uint8_t*>(data);
  while (size) {
    ssize_t n = ::write(fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(std::strerror(errno));
      return false;
    }
    p += n;
    size -= static_cast<size_t>(n);
    file_offset_ += static_cast<uint64_t>(n);
    bytes_written_.fetch_add(static_cast<uint64_t>(n), std::memory_order_relaxed);
  }
  return true;
}

void TraceWriter::fail(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(err_mu_);
    if (error_.empty()) error_ = why;
  }
  failed_.store(true, std::memory_order_release);
}

std::string TraceWriter::error() const {
  std::lock_guard<std::mutex> lock(err_mu_);
  return error_;
}

bool TraceWriter::close(std::string* error) {
  if (fd_ < 0) return !failed();
  flush();
  if (worker_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
      cv_.notify_all();
    }
    worker_.join();
  }
  if (!failed()) {
    // Index chunk: per record chunk (offset, first call, first frame); totals.
    std::vector<uint8_t> idx(32 + frame_index_.size() * 30);
    uint8_t* q = idx.data();
    q = put_varint(q, calls_);
    q = put_varint(q, frames_);
    q = put_varint(q, frame_index_.size());
    for (size_t i = 0; i < frame_index_.size(); ++i) {
      q = put_varint(q, frame_index_[i].second);
      q = put_varint(q, chunk_calls_[i]);
      q = put_varint(q, frame_index_[i].first);
    }
    size_t n = static_cast<size_t>(q - idx.data());
    uint8_t h[kChunkHeaderSize];
    put_u32(h, kChunkMagic);
    h[4] = static_cast<uint8_t>(ChunkType::Index);
    h[5] = static_cast<uint8_t>(Codec::None);
    put_u16(h + 6, 0);
    put_u32(h + 8, static_cast<uint32_t>(n));
    put_u32(h + 12, static_cast<uint32_t>(n));
    put_u64(h + 16, calls_);
    put_u32(h + 24, crc32c(idx.data(), n));
    put_u32(h + 28, crc32c(h, 28));
    uint64_t index_offset = file_offset_;
    uint8_t trailer[16];
    put_u64(trailer, index_offset);
    std::memcpy(trailer + 8, kTrailerMagic, 8);
    write_all(h, sizeof h) && write_all(idx.data(), n) && write_all(trailer, sizeof trailer);
  }
  ::fsync(fd_);
  ::close(fd_);
  fd_ = -1;
  ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zctx_));
  zctx_ = nullptr;
  if (failed() && error) *error = this->error();
  return !failed();
}

}  // namespace gltape::trace
