// Trace reader: chunk by chunk, records decoded in place (format/SPEC.md).
#include "gltape/trace_reader.h"

#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstdarg>
#include <cinttypes>
#include <cstring>

namespace gltape::trace {

namespace {
// Fuzz builds accept any checksum so the fuzzer reaches the decoder.
#ifdef GLTAPE_FUZZING
constexpr bool kCheckCrc = false;
#else
constexpr bool kCheckCrc = true;
#endif

constexpr size_t kHeldAtCompletion = 4;

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}
}  // namespace

TraceReader::TraceReader() = default;

TraceReader::~TraceReader() {
  if (file_) std::fclose(file_);
  if (dctx_) ZSTD_freeDCtx(static_cast<ZSTD_DCtx*>(dctx_));
}

bool TraceReader::fail(const std::string& what) {
  if (error_.empty())
    error_ = fmt("%s: %s at byte %" PRIu64 " (chunk %" PRIu64 "; read %" PRIu64 " calls, %" PRIu64 " frames before it)",
                 path_.c_str(), what.c_str(), chunk_offset_, chunk_index_, next_call_, frames_);
  done_ = true;
  return false;
}

bool TraceReader::fail_at_record(const std::string& what) {
  uint64_t at = chunk_offset_ + kChunkHeaderSize;
  if (error_.empty())
    error_ = fmt("%s: %s at call %" PRIu64 " (frame %" PRIu64 "), byte %" PRIu64 " of chunk %" PRIu64
                 " (chunk at file byte %" PRIu64 ")",
                 path_.c_str(), what.c_str(), next_call_, frames_, static_cast<uint64_t>(record_start_ - raw_.data()),
                 chunk_index_, at - kChunkHeaderSize);
  done_ = true;
  return false;
}

bool TraceReader::open(const std::string& path, const ReaderOptions& options) {
  path_ = path;
  options_ = options;
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    error_ = path + ": " + std::strerror(errno);
    return false;
  }
  return open_stream();
}

bool TraceReader::open_memory(const void* data, size_t size, const std::string& name, const ReaderOptions& options) {
  path_ = name;
  options_ = options;
  if (size == 0) {
    error_ = name + ": not a gltape trace (empty)";
    return false;
  }
  file_ = fmemopen(const_cast<void*>(data), size, "rb");
  if (!file_) {
    error_ = name + ": " + std::strerror(errno);
    return false;
  }
  return open_stream();
}

bool TraceReader::open_stream() {
  const std::string& path = path_;
  std::fseek(file_, 0, SEEK_END);
  file_size_ = static_cast<uint64_t>(std::ftell(file_));
  std::fseek(file_, 0, SEEK_SET);
  uint8_t fixed[16];
  if (std::fread(fixed, 1, 16, file_) != 16 || std::memcmp(fixed, kMagic, 8) != 0) {
    error_ = path + ": not a gltape trace (bad magic)";
    return false;
  }
  major_ = get_u16(fixed + 8);
  minor_ = get_u16(fixed + 10);
  uint32_t text_len = get_u32(fixed + 12);
  if (major_ != kVersionMajor) {
    error_ = fmt("%s: trace format version %u.%u, this gltape reads version %u.x only%s", path.c_str(), major_, minor_,
                 kVersionMajor, major_ > kVersionMajor ? " (the trace is newer: upgrade gltape)" : "");
    return false;
  }
  if (text_len > kMaxHeaderBytes || 16 + text_len + 4 > file_size_) {
    error_ = fmt("%s: header length %u is invalid", path.c_str(), text_len);
    return false;
  }
  std::vector<uint8_t> hdr(12 + text_len + 4);
  std::memcpy(hdr.data(), fixed + 8, 8);
  if (std::fread(hdr.data() + 8, 1, text_len + 4, file_) != text_len + 4) {
    error_ = path + ": truncated header";
    return false;
  }
  uint32_t want = get_u32(hdr.data() + 8 + text_len);
  if (kCheckCrc && crc32c(hdr.data(), 8 + text_len) != want) {
    error_ = path + ": header checksum mismatch";
    return false;
  }
  std::string text(reinterpret_cast<const char*>(hdr.data() + 8), text_len);
  size_t start = 0;
  while (start < text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    std::string line = text.substr(start, nl - start);
    size_t eq = line.find('=');
    if (eq != std::string::npos) header_.set(line.substr(0, eq), line.substr(eq + 1));
    start = nl + 1;
  }
  pos_ = 16 + text_len + 4;
  dctx_ = ZSTD_createDCtx();
  return true;
}

// A chunk's payload (zsize bytes of z) decoded into *out (rsize bytes);
// nullptr, or what is wrong.
const char* TraceReader::unpack(Codec codec, const std::vector<uint8_t>& z, uint32_t zsize, uint32_t rsize,
                                std::vector<uint8_t>* out) {
  out->resize(rsize);
  if (codec == Codec::Zstd) {
    size_t n = ZSTD_decompressDCtx(static_cast<ZSTD_DCtx*>(dctx_), out->data(), rsize, z.data(), zsize);
    if (ZSTD_isError(n) || n != rsize) return "chunk does not decompress";
  } else if (codec == Codec::None) {
    if (zsize != rsize) return "stored chunk size mismatch";
    if (rsize) std::memcpy(out->data(), z.data(), rsize);  // an empty chunk has no buffers (null)
  } else {
    return "unknown codec";
  }
  return nullptr;
}

bool TraceReader::load_chunk() {
  chunk_offset_ = pos_;
  if (pos_ == file_size_) {  // clean end without trailer: the writer did not finish
    done_ = true;
    return false;
  }
  uint8_t h[kChunkHeaderSize];
  std::fseek(file_, static_cast<long>(pos_), SEEK_SET);
  size_t got = std::fread(h, 1, kChunkHeaderSize, file_);
  if (got >= 8 && std::memcmp(h + 8, kTrailerMagic, 8) == 0 && got == 16 && pos_ + 16 == file_size_) {
    done_ = true;
    complete_ = true;
    return false;
  }
  if (got < kChunkHeaderSize) return fail("truncated chunk header");
  if (get_u32(h) != kChunkMagic) return fail("bad chunk magic");
  if (kCheckCrc && crc32c(h, 28) != get_u32(h + 28)) return fail("chunk header checksum mismatch");
  auto type = static_cast<ChunkType>(h[4]);
  auto codec = static_cast<Codec>(h[5]);
  uint32_t zsize = get_u32(h + 8), rsize = get_u32(h + 12);
  if (rsize > options_.max_chunk_bytes || zsize > options_.max_chunk_bytes)
    return fail(fmt("chunk size %u exceeds the limit of %zu bytes", rsize, options_.max_chunk_bytes));
  if (pos_ + kChunkHeaderSize + zsize > file_size_) return fail("truncated chunk (file cut short)");
  zbuf_.resize(zsize);
  if (std::fread(zbuf_.data(), 1, zsize, file_) != zsize) return fail("read error");
  if (kCheckCrc && crc32c(zbuf_.data(), zsize) != get_u32(h + 24)) return fail("chunk checksum mismatch");
  pos_ += kChunkHeaderSize + zsize;
  if (type == ChunkType::Index) {
    // The index is for random access; a sequential reader only checks it is last.
    uint8_t t[16];
    if (std::fread(t, 1, 16, file_) == 16 && std::memcmp(t + 8, kTrailerMagic, 8) == 0) {
      complete_ = true;
      done_ = true;
      return false;
    }
    return load_chunk();
  }
  if (type != ChunkType::Records) return fail(fmt("unknown chunk type %u", h[4]));
  if (get_u64(h + 16) != next_call_)
    return fail(fmt("chunk starts at call %" PRIu64 ", expected %" PRIu64, get_u64(h + 16), next_call_));
  chunk_first_call_ = next_call_;
  // The chunk before stays decompressed: its blobs are the likeliest to be
  // referred to from this one.
  if (raw_prev_offset_ != kNoChunk) {
    raw_.swap(prev_raw_);
    prev_offset_ = raw_prev_offset_;
  }
  raw_prev_offset_ = kNoChunk;
  if (codec != Codec::Zstd && codec != Codec::None) return fail(fmt("unknown codec %u", h[5]));
  if (const char* why = unpack(codec, zbuf_, zsize, rsize, &raw_)) return fail(why);
  ++chunk_index_;
  raw_prev_offset_ = chunk_offset_;
  p_ = raw_.data();
  end_ = p_ + raw_.size();
  return true;
}

bool TraceReader::varint(uint64_t* out) {
  uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (p_ >= end_) return false;
    uint8_t b = *p_++;
    v |= static_cast<uint64_t>(b & 0x7f) << shift;
    if (!(b & 0x80)) {
      *out = v;
      return true;
    }
  }
  return false;
}

bool TraceReader::read_string(std::string* out, Value* v) {
  uint64_t n;
  if (!varint(&n)) return false;
  if (n == 0) {
    if (v) {
      v->tag = Value::Tag::Null;
      v->data = nullptr;
      v->size = 0;
    }
    if (out) out->clear();
    return true;
  }
  --n;
  if (n > static_cast<uint64_t>(end_ - p_)) return false;
  if (out) out->assign(reinterpret_cast<const char*>(p_), n);
  if (v) {
    v->tag = Value::Tag::String;
    v->data = p_;
    v->size = n;
  }
  p_ += n;
  return true;
}

// Frees the least recently used blobs until `size` more bytes fit the
// budget. Never frees a blob the current record named (its spans must stay
// valid until the next next()): those are at the front of lru_.
bool TraceReader::make_room(size_t size) {
  if (size > options_.blob_cache_bytes) return false;
  while (cache_bytes_ + size > options_.blob_cache_bytes) {
    if (lru_.empty()) return false;
    auto it = blob_cache_.find(lru_.back());
    if (it->second.used_by == next_seq_) return false;
    cache_bytes_ -= it->second.data.size();
    blob_cache_.erase(it);
    lru_.pop_back();
  }
  return true;
}

// A blob read again (or assembled from its parts): into the cache when it
// fits, else held for the current record (held_).
std::span<const uint8_t> TraceReader::hold_blob(uint64_t id, std::vector<uint8_t>&& data) {
  if (make_room(data.size())) {
    lru_.push_front(id);
    CachedBlob& e = blob_cache_[id];
    e.data = std::move(data);
    e.lru = lru_.begin();
    e.used_by = next_seq_;
    cache_bytes_ += e.data.size();
    return {e.data.data(), e.data.size()};
  }
  held_.emplace_back(id, std::move(data));  // (moving the vectors keeps their buffers: spans stay valid)
  return {held_.back().second.data(), held_.back().second.size()};
}

// Decompresses the records chunk at `chunk_offset` into prev_raw_ (unless
// it is there already, or is the current chunk).
bool TraceReader::load_prev(uint64_t chunk_offset) {
  if (chunk_offset == prev_offset_) return true;
  uint8_t h[kChunkHeaderSize];
  std::fseek(file_, static_cast<long>(chunk_offset), SEEK_SET);
  if (std::fread(h, 1, kChunkHeaderSize, file_) != kChunkHeaderSize) return false;
  uint32_t zsize = get_u32(h + 8), rsize = get_u32(h + 12);
  if (rsize > options_.max_chunk_bytes || zsize > options_.max_chunk_bytes) return false;
  std::vector<uint8_t> z(zsize);
  if (std::fread(z.data(), 1, zsize, file_) != zsize) return false;
  prev_offset_ = kNoChunk;
  if (unpack(static_cast<Codec>(h[5]), z, zsize, rsize, &prev_raw_)) return false;
  prev_offset_ = chunk_offset;
  return true;
}

// The content of a blob of an earlier record, read again from its chunk (the
// previous chunk's buffer when it is that one), or from the chunks of its parts.
bool TraceReader::read_blob_again(uint64_t id, std::vector<uint8_t>* out) {
  const BlobLoc& loc = blob_locs_.at(id);
  auto append = [&](const BlobLoc& at) {
    const std::vector<uint8_t>* c = &raw_;
    if (at.chunk_offset != raw_prev_offset_) {
      if (!load_prev(at.chunk_offset)) return false;
      c = &prev_raw_;
    }
    if (at.offset > c->size() || at.size > c->size() - at.offset) return false;
    out->insert(out->end(), c->data() + at.offset, c->data() + at.offset + at.size);
    return true;
  };
  out->clear();
  if (loc.chunk_offset != kNoChunk) return append(loc);
  auto parts = blob_parts_.find(id);
  if (parts == blob_parts_.end()) return false;
  out->reserve(loc.size);
  for (const BlobLoc& part : parts->second)
    if (!append(part)) return false;
  return out->size() == loc.size;
}

std::span<const uint8_t> TraceReader::blob(uint64_t id) {
  auto loc = blob_locs_.find(id);
  if (loc == blob_locs_.end()) return {};
  if (loc->second.chunk_offset == chunk_offset_) return {raw_.data() + loc->second.offset, loc->second.size};
  auto it = blob_cache_.find(id);
  if (it != blob_cache_.end()) {
    lru_.splice(lru_.begin(), lru_, it->second.lru);
    it->second.used_by = next_seq_;
    return {it->second.data.data(), it->second.data.size()};
  }
  for (const auto& [held_id, data] : held_)
    if (held_id == id) return {data.data(), data.size()};
  std::vector<uint8_t> data;
  if (!read_blob_again(id, &data)) return {};
  return hold_blob(id, std::move(data));
}

// One blob part (format 1.1): appended to the blob being assembled; the last
// part defines the blob. False: malformed (the caller reports it).
bool TraceReader::blob_part(uint64_t id, uint64_t total, uint64_t offset, uint64_t size) {
  if (size == 0 || size > static_cast<uint64_t>(end_ - p_) || offset > total || size > total - offset) return false;
  if (part_id_ == 0 && id != 0 && blob_locs_.count(id) && rereading()) {  // read again after a seek
    p_ += size;
    return true;
  }
  if (offset == 0) {
    if (part_id_ != 0 || id == 0 || blob_locs_.count(id)) return false;
    part_id_ = id;
    part_total_ = total;
    part_data_.clear();
    part_locs_.clear();
  } else if (id != part_id_ || total != part_total_ || offset != part_data_.size()) {
    return false;
  }
  // Grows with the data actually read (a damaged total never allocates).
  if (part_data_.capacity() < offset + size)
    part_data_.reserve(
        static_cast<size_t>(std::min<uint64_t>(total, std::max<uint64_t>(2 * part_data_.capacity(), offset + size))));
  part_data_.insert(part_data_.end(), p_, p_ + size);
  part_locs_.push_back({chunk_offset_, static_cast<size_t>(p_ - raw_.data()), static_cast<size_t>(size)});
  p_ += size;
  if (part_data_.size() == total) {
    blob_locs_[id] = {kNoChunk, 0, static_cast<size_t>(total)};
    blob_parts_[id] = std::move(part_locs_);
    part_locs_ = {};
    // No span points into held_ yet (blobs are completed before the record
    // that names them is decoded): however many blobs in parts come before
    // it, hold a few (a snapshot names three); an earlier one is assembled
    // again if named.
    if (held_.size() >= kHeldAtCompletion) held_.erase(held_.begin());
    hold_blob(id, std::move(part_data_));
    part_data_ = {};
    part_id_ = 0;
  }
  return true;
}

bool TraceReader::read_array(Value& v) {
  uint64_t tag;
  if (!varint(&tag)) return false;
  v.blob = 0;
  switch (static_cast<ArrayTag>(tag & 3)) {
    case ArrayTag::Null:
      if (tag != 0) return false;
      v.tag = Value::Tag::Null;
      v.data = nullptr;
      v.size = 0;
      return true;
    case ArrayTag::Inline: {
      uint64_t n = tag >> 2;
      if (n > static_cast<uint64_t>(end_ - p_)) return false;
      v.tag = Value::Tag::Data;
      v.data = p_;
      v.size = n;
      p_ += n;
      return true;
    }
    case ArrayTag::Blob: {
      uint64_t id = tag >> 2;
      auto span = blob(id);
      if (span.data() == nullptr && !blob_locs_.count(id)) return false;
      v.tag = Value::Tag::Data;
      v.data = span.data();
      v.size = span.size();
      v.blob = id;
      return true;
    }
    case ArrayTag::Address:
      if (tag != 3) return false;
      v.tag = Value::Tag::Address;
      return varint(&v.u);
  }
  return false;
}

bool TraceReader::read_value(api::Kind kind, Value& v) {
  using api::Kind;
  v.kind = kind;
  v.tag = Value::Tag::Scalar;
  switch (kind) {
    case Kind::Void: return true;
    case Kind::Bool:
    case Kind::U8:
    case Kind::U16:
    case Kind::U32:
    case Kind::U64:
    case Kind::Enum:
    case Kind::Bitfield:
    case Kind::Handle:
    case Kind::Opaque: return varint(&v.u);
    case Kind::I8:
    case Kind::I16:
    case Kind::I32:
    case Kind::I64: {
      uint64_t z;
      if (!varint(&z)) return false;
      v.i = unzigzag(z);
      return true;
    }
    case Kind::F32:
      if (end_ - p_ < 4) return false;
      std::memcpy(&v.f, p_, 4);
      v.d = v.f;
      p_ += 4;
      return true;
    case Kind::F64:
      if (end_ - p_ < 8) return false;
      std::memcpy(&v.d, p_, 8);
      v.f = static_cast<float>(v.d);
      p_ += 8;
      return true;
    case Kind::String: return read_string(nullptr, &v);
    case Kind::Array: return read_array(v);
  }
  return false;
}

// Caller guarantees fn.max_bytes bytes are available.
void TraceReader::decode_scalars_unchecked(const TraceFunction& fn, Call& c) {
  const uint8_t* p = p_;
  auto uvarint = [&p]() {
    uint64_t v = *p & 0x7f;
    if (*p++ & 0x80) {
      int shift = 7;
      do {
        v |= static_cast<uint64_t>(*p & 0x7f) << shift;
        shift += 7;
      } while ((*p++ & 0x80) && shift < 70);
    }
    return v;
  };
  auto one = [&](api::Kind kind, Value& v) {
    v.kind = kind;
    v.tag = Value::Tag::Scalar;
    switch (kind) {
      case api::Kind::Void: break;
      case api::Kind::F32:
        std::memcpy(&v.f, p, 4);
        v.d = v.f;
        p += 4;
        break;
      case api::Kind::F64:
        std::memcpy(&v.d, p, 8);
        v.f = static_cast<float>(v.d);
        p += 8;
        break;
      case api::Kind::I8:
      case api::Kind::I16:
      case api::Kind::I32:
      case api::Kind::I64: v.i = unzigzag(uvarint()); break;
      default: v.u = uvarint(); break;
    }
  };
  for (uint32_t i = 0; i < c.nargs; ++i) one(fn.params[i].kind, c.args[i]);
  one(fn.ret, c.ret);
  p_ = p;
}

bool TraceReader::next(Record& rec) {
  // The spans handed out with the last record are no longer needed: of the
  // blobs held outside the cache, only the last one is kept.
  ++next_seq_;
  if (held_.size() > 1) held_.erase(held_.begin(), held_.end() - 1);
  for (;;) {
    if (done_) return false;
    if (p_ == end_ && !load_chunk()) return false;
    const uint8_t* start = p_;
    const uint64_t call_before = next_call_, frames_before = frames_;
    const uint32_t thread_before = thread_;
    const bool in_parts = part_id_ != 0;
    bool got = decode(rec);
    pending_bytes_ += static_cast<uint64_t>(p_ - start);
    if (got) {
      last_record_valid_ = !in_parts;
      last_record_ = {chunk_offset_, chunk_first_call_, chunk_index_, static_cast<uint64_t>(start - raw_.data()),
                      call_before,   frames_before,     thread_before};
      rec.bytes = pending_bytes_;
      pending_bytes_ = 0;
      return true;
    }
    if (done_) return false;
  }
}

bool TraceReader::last_record_position(Position* out) const {
  if (!last_record_valid_ || !error_.empty()) return false;
  *out = last_record_;
  return true;
}

bool TraceReader::seek(const Position& at) {
  if (!file_ || !error_.empty()) return false;
  const uint64_t reached = next_call_;
  if (raw_prev_offset_ != at.chunk_offset) {
    pos_ = at.chunk_offset;
    next_call_ = at.chunk_first_call;
    chunk_index_ = at.chunk_index - 1;
    done_ = false;
    if (!load_chunk()) return false;
  } else {
    chunk_offset_ = at.chunk_offset;
    chunk_first_call_ = at.chunk_first_call;
    chunk_index_ = at.chunk_index;
    // pos_: the chunk after this one
    uint8_t h[kChunkHeaderSize];
    std::fseek(file_, static_cast<long>(at.chunk_offset), SEEK_SET);
    if (std::fread(h, 1, kChunkHeaderSize, file_) != kChunkHeaderSize) return fail("read error");
    pos_ = at.chunk_offset + kChunkHeaderSize + get_u32(h + 8);
  }
  if (at.in_chunk > raw_.size()) return fail("seek past the end of a chunk");
  high_call_ = std::max(high_call_, reached);
  sought_ = true;
  p_ = raw_.data() + at.in_chunk;
  end_ = raw_.data() + raw_.size();
  next_call_ = at.next_call;
  frames_ = at.frames;
  thread_ = at.thread;
  done_ = false;
  pending_bytes_ = 0;
  part_id_ = 0;
  part_data_.clear();
  part_locs_.clear();
  held_.clear();
  last_record_valid_ = false;
  return true;
}

bool TraceReader::decode(Record& rec) {
  record_start_ = p_;
  rec.offset = chunk_offset_;
  uint64_t op;
  if (!varint(&op)) return fail_at_record("truncated record");
  auto bad = [&](const char* what) { return fail_at_record(what); };
  if (part_id_ != 0 && op != kOpBlobPart) return bad("blob parts interrupted by another record");
  if (op == kOpBlobPart) {
    uint64_t id, total, offset, size;
    if (!varint(&id) || !varint(&total) || !varint(&offset) || !varint(&size) || !blob_part(id, total, offset, size))
      return bad("malformed blob part");
    return false;  // not a record for the caller; keep going
  }
  if (op >= kFirstCallOp) {
    uint64_t local = op - kFirstCallOp;
    if (local >= functions_.size()) return bad("call of an undefined function id");
    const TraceFunction& fn = functions_[local];
    Call& c = rec.call;
    rec.type = RecordType::Call;
    c.number = next_call_;
    c.thread = thread_;
    c.fn = &fn;
    c.nargs = static_cast<uint32_t>(fn.params.size());
    if (fn.scalar_only && static_cast<size_t>(end_ - p_) >= fn.max_bytes) {
      decode_scalars_unchecked(fn, c);
      ++next_call_;
      return true;
    }
    for (uint32_t i = 0; i < c.nargs; ++i)
      if (!read_value(fn.params[i].kind, c.args[i])) return bad("malformed argument");
    if (!read_value(fn.ret, c.ret)) return bad("malformed return value");
    ++next_call_;
    return true;
  }
  switch (static_cast<Op>(op)) {
    case Op::FunctionDef: {
      uint64_t local;
      if (!varint(&local)) return bad("function ids out of order");
      // read again after a seek: the definition is known already
      const bool known = rereading() && local < functions_.size();
      if (local != functions_.size() && !known) return bad("function ids out of order");
      TraceFunction fn;
      fn.local_id = static_cast<uint32_t>(local);
      if (!read_string(&fn.name, nullptr) || end_ - p_ < 2) return bad("malformed function definition");
      fn.api = static_cast<api::Api>(*p_++);
      fn.ret = static_cast<api::Kind>(*p_++);
      uint64_t n;
      if (!varint(&n) || n > kMaxParams || fn.ret > api::Kind::Opaque) return bad("malformed function definition");
      for (uint64_t i = 0; i < n; ++i) {
        ParamDef pd;
        if (end_ - p_ < 2) return bad("malformed function definition");
        pd.kind = static_cast<api::Kind>(*p_++);
        pd.elem = static_cast<api::Kind>(*p_++);
        if (pd.kind > api::Kind::Opaque || pd.elem > api::Kind::Opaque) return bad("unknown value kind");
        if (!read_string(&pd.name, nullptr) || !read_string(&pd.group, nullptr))
          return bad("malformed function definition");
        fn.params.push_back(std::move(pd));
      }
      fn.model = api::find_function(fn.name);
      // A known name with another signature is treated as unknown: never
      // dispatch arguments into a function of a different shape.
      if (fn.model && (fn.model->nparams != fn.params.size() || fn.model->ret != fn.ret)) fn.model = nullptr;
      for (size_t i = 0; fn.model && i < fn.params.size(); ++i)
        if (fn.model->params[i].kind != fn.params[i].kind) fn.model = nullptr;
      fn.scalar_only = true;
      fn.max_bytes = 0;
      auto scalar_bytes = [](api::Kind k) -> size_t {
        switch (k) {
          case api::Kind::String:
          case api::Kind::Array: return 0;
          case api::Kind::Void: return 1;  // counted as 1 so Void never disables the path
          case api::Kind::F32: return 4;
          case api::Kind::F64: return 8;
          default: return 10;
        }
      };
      for (const auto& pd : fn.params) {
        size_t b = scalar_bytes(pd.kind);
        if (b == 0) fn.scalar_only = false;
        fn.max_bytes += b;
      }
      if (scalar_bytes(fn.ret) == 0) fn.scalar_only = false;
      fn.max_bytes += scalar_bytes(fn.ret);
      if (!known) functions_.push_back(std::move(fn));
      return false;  // not a record for the caller; keep going
    }
    case Op::Thread: {
      uint64_t t;
      if (!varint(&t)) return bad("malformed thread record");
      thread_ = static_cast<uint32_t>(t);
      rec.type = RecordType::Thread;
      rec.thread = thread_;
      return true;
    }
    case Op::FrameEnd: {
      uint64_t ctx, w, h;
      if (!varint(&ctx) || !varint(&w) || !varint(&h)) return bad("malformed frame record");
      rec.type = RecordType::FrameEnd;
      rec.ctx = ctx;
      rec.width = static_cast<uint32_t>(w);
      rec.height = static_cast<uint32_t>(h);
      rec.frame = frames_++;
      return true;
    }
    case Op::Context: {
      uint64_t v[14];
      for (auto& x : v)
        if (!varint(&x)) return bad("malformed context record");
      rec.type = RecordType::Context;
      rec.ctx = v[0];
      rec.share = v[1];
      auto& c = rec.config;
      c.red = static_cast<uint32_t>(v[2]);
      c.green = static_cast<uint32_t>(v[3]);
      c.blue = static_cast<uint32_t>(v[4]);
      c.alpha = static_cast<uint32_t>(v[5]);
      c.depth = static_cast<uint32_t>(v[6]);
      c.stencil = static_cast<uint32_t>(v[7]);
      c.accum_red = static_cast<uint32_t>(v[8]);
      c.accum_green = static_cast<uint32_t>(v[9]);
      c.accum_blue = static_cast<uint32_t>(v[10]);
      c.accum_alpha = static_cast<uint32_t>(v[11]);
      c.samples = static_cast<uint32_t>(v[12]);
      c.double_buffered = v[13] != 0;
      return true;
    }
    case Op::ContextDestroy:
      rec.type = RecordType::ContextDestroy;
      if (!varint(&rec.ctx)) return bad("malformed context record");
      return true;
    case Op::MakeCurrent: {
      uint64_t w, h;
      if (!varint(&rec.ctx) || !varint(&rec.drawable) || !varint(&w) || !varint(&h))
        return bad("malformed make-current record");
      rec.type = RecordType::MakeCurrent;
      rec.width = static_cast<uint32_t>(w);
      rec.height = static_cast<uint32_t>(h);
      return true;
    }
    case Op::Blob: {
      uint64_t id, size;
      if (!varint(&id) || !varint(&size) || size > static_cast<uint64_t>(end_ - p_)) return bad("malformed blob");
      if (id != 0 && blob_locs_.count(id) && rereading()) {  // read again after a seek
        p_ += size;
        return false;
      }
      if (id == 0 || blob_locs_.count(id)) return bad("duplicate blob id");
      // copied to the cache only when a later chunk refers to it (blob())
      blob_locs_[id] = {chunk_offset_, static_cast<size_t>(p_ - raw_.data()), static_cast<size_t>(size)};
      p_ += size;
      return false;
    }
    case Op::Snapshot: {
      uint64_t w, h;
      if (!varint(&w) || !varint(&h) || !read_array(rec.data) || !read_array(rec.depth) || !read_array(rec.stencil))
        return bad("malformed snapshot");
      uint64_t n = w * h;
      if (w > 65536 || h > 65536 || (rec.data.tag == Value::Tag::Data && rec.data.size != n * 4) ||
          (rec.depth.tag == Value::Tag::Data && rec.depth.size != n * 4) ||
          (rec.stencil.tag == Value::Tag::Data && rec.stencil.size != n))
        return bad("snapshot sizes do not match its dimensions");
      rec.type = RecordType::Snapshot;
      rec.width = static_cast<uint32_t>(w);
      rec.height = static_cast<uint32_t>(h);
      return true;
    }
    case Op::Untraced:
      rec.type = RecordType::Untraced;
      if (!read_string(&rec.text, nullptr)) return bad("malformed untraced record");
      return true;
    case Op::Note:
      rec.type = RecordType::Note;
      if (!read_string(&rec.text, nullptr)) return bad("malformed note");
      return true;
    case Op::Output: {
      uint64_t idx;
      if (!varint(&idx) || !read_array(rec.data)) return bad("malformed output record");
      rec.type = RecordType::Output;
      rec.param_index = static_cast<uint32_t>(idx);
      return true;
    }
    case Op::ClientArray: {
      uint64_t v[5];
      for (auto& x : v)
        if (!varint(&x)) return bad("malformed client array");
      if (!read_array(rec.data)) return bad("malformed client array");
      rec.type = RecordType::ClientArray;
      rec.slot = static_cast<uint32_t>(v[0]);
      rec.size = static_cast<uint32_t>(v[1]);
      rec.type_ = static_cast<uint32_t>(v[2]);
      rec.stride = static_cast<uint32_t>(v[3]);
      rec.first = static_cast<uint32_t>(v[4]);
      return true;
    }
  }
  return bad("unknown record type");
}

}  // namespace gltape::trace
