// Stored reference frames: writer and reader (format/FRAMES.md).
#include "gltape/frames_file.h"

#include <sys/stat.h>
#include <zstd.h>

#include <cerrno>
#include <cstring>

#include "gltape/trace_format.h"

namespace gltape::frames {

using trace::crc32c;
using trace::get_u32;
using trace::get_u64;
using trace::put_u16;
using trace::put_u32;
using trace::put_u64;

namespace {

constexpr int kZstdLevel = 3;
constexpr size_t kFileHeaderFixed = 16;  // magic, version, text length

// The frame's planes, byte-shuffled: R, G, B, A planes of the colour, the
// four bytes of each depth float as four planes (least significant first),
// the stencil plane.
void shuffle_planes(const FrameData& f, uint8_t planes, std::vector<uint8_t>* out) {
  const size_t n = size_t(f.width) * f.height;
  out->resize(raw_frame_bytes(f.width, f.height, planes));
  uint8_t* p = out->data();
  if (planes & kPlaneColor) {
    for (int c = 0; c < 4; ++c, p += n)
      for (size_t i = 0; i < n; ++i) p[i] = f.color[i * 4 + c];
  }
  if (planes & kPlaneDepth) {
    const auto* d = reinterpret_cast<const uint8_t*>(f.depth);
    for (int b = 0; b < 4; ++b, p += n)
      for (size_t i = 0; i < n; ++i) p[i] = d[i * 4 + b];
  }
  if (planes & kPlaneStencil) std::memcpy(p, f.stencil, n);
}

void unshuffle_planes(const uint8_t* p, uint32_t width, uint32_t height, uint8_t planes, StoredFrame* out) {
  const size_t n = size_t(width) * height;
  out->color.clear();
  out->depth.clear();
  out->stencil.clear();
  if (planes & kPlaneColor) {
    out->color.resize(n * 4);
    for (int c = 0; c < 4; ++c, p += n)
      for (size_t i = 0; i < n; ++i) out->color[i * 4 + c] = p[i];
  }
  if (planes & kPlaneDepth) {
    out->depth.resize(n);
    auto* d = reinterpret_cast<uint8_t*>(out->depth.data());
    for (int b = 0; b < 4; ++b, p += n)
      for (size_t i = 0; i < n; ++i) d[i * 4 + b] = p[i];
  }
  if (planes & kPlaneStencil) out->stencil.assign(p, p + n);
}

// Spatial filter: each byte minus the byte before it in the same plane.
void spatial_filter(const std::vector<uint8_t>& in, size_t plane_size, std::vector<uint8_t>* out) {
  out->resize(in.size());
  for (size_t start = 0; start < in.size(); start += plane_size) {
    uint8_t prev = 0;
    for (size_t i = start; i < start + plane_size; ++i) {
      (*out)[i] = static_cast<uint8_t>(in[i] - prev);
      prev = in[i];
    }
  }
}

void spatial_unfilter(std::vector<uint8_t>* data, size_t plane_size) {
  for (size_t start = 0; start < data->size(); start += plane_size) {
    uint8_t prev = 0;
    for (size_t i = start; i < start + plane_size; ++i) {
      prev = static_cast<uint8_t>((*data)[i] + prev);
      (*data)[i] = prev;
    }
  }
}

std::string escape_value(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

std::string unescape_value(const std::string& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i] == '\\' && i + 1 < v.size()) {
      ++i;
      out += v[i] == 'n' ? '\n' : v[i];
    } else {
      out += v[i];
    }
  }
  return out;
}

}  // namespace

uint64_t raw_frame_bytes(uint32_t width, uint32_t height, uint8_t planes) {
  const uint64_t n = uint64_t(width) * height;
  return ((planes & kPlaneColor) ? 4 * n : 0) + ((planes & kPlaneDepth) ? 4 * n : 0) +
         ((planes & kPlaneStencil) ? n : 0);
}

bool trace_identity(const std::string& trace_path, const Fields& header, Fields* out, std::string* error) {
  std::FILE* f = std::fopen(trace_path.c_str(), "rb");
  if (!f) {
    *error = trace_path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  std::vector<uint8_t> buf(1 << 20);
  uint32_t crc = 0;
  uint64_t size = 0;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    crc = crc32c(buf.data(), n, crc);
    size += n;
  }
  bool ok = !std::ferror(f);
  std::fclose(f);
  if (!ok) {
    *error = trace_path + ": cannot read: " + std::strerror(errno);
    return false;
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", crc);
  size_t slash = trace_path.find_last_of('/');
  out->emplace_back("trace.file", slash == std::string::npos ? trace_path : trace_path.substr(slash + 1));
  out->emplace_back("trace.size", std::to_string(size));
  out->emplace_back("trace.crc32c", hex);
  for (const auto& [k, v] : header) out->emplace_back("trace.header." + k, v);
  return true;
}

// ---------------------------------------------------------------- writer

FramesWriter::~FramesWriter() {
  if (file_) std::fclose(file_);
  if (zctx_) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zctx_));
}

bool FramesWriter::put(const void* data, size_t size, std::string* error) {
  if (std::fwrite(data, 1, size, file_) != size) {
    *error = path_ + ": cannot write: " + std::strerror(errno);
    return false;
  }
  offset_ += size;
  return true;
}

bool FramesWriter::open(const std::string& path, const Fields& fields, std::string* error) {
  path_ = path;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) {
    *error = path + ": cannot create: " + std::strerror(errno);
    return false;
  }
  std::string text;
  for (const auto& [k, v] : fields) {
    if (k.empty() || k.find_first_of("=\n") != std::string::npos) {
      *error = path + ": field name '" + k + "' is empty or holds '=' or a newline";
      return false;
    }
    text += k + "=" + escape_value(v) + "\n";
  }
  std::vector<uint8_t> h(kFileHeaderFixed + text.size() + 4);
  std::memcpy(h.data(), kFramesMagic, 8);
  put_u16(&h[8], kFramesVersionMajor);
  put_u16(&h[10], kFramesVersionMinor);
  put_u32(&h[12], static_cast<uint32_t>(text.size()));
  std::memcpy(&h[16], text.data(), text.size());
  put_u32(&h[16 + text.size()], crc32c(&h[8], 8 + text.size()));
  zctx_ = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(static_cast<ZSTD_CCtx*>(zctx_), ZSTD_c_compressionLevel, kZstdLevel);
  return put(h.data(), h.size(), error);
}

bool FramesWriter::write(const FrameData& f, std::string* error) {
  if (!file_) {
    *error = path_ + ": not open";
    return false;
  }
  if (f.width == 0 || f.height == 0 || f.width > kMaxFrameSide || f.height > kMaxFrameSide) {
    *error = path_ + ": frame " + std::to_string(f.frame) + ": size " + std::to_string(f.width) + "x" +
             std::to_string(f.height) + " cannot be stored";
    return false;
  }
  const uint8_t planes = (f.color ? kPlaneColor : 0) | (f.depth ? kPlaneDepth : 0) | (f.stencil ? kPlaneStencil : 0);
  const size_t plane_size = size_t(f.width) * f.height;
  shuffle_planes(f, planes, &planes_);
  raw_bytes_ += planes_.size();

  // Try each filter the frame allows and keep the smallest result.
  size_t since_key = 0;
  for (size_t i = index_.size(); i-- > 0 && index_[i].filter == Filter::Temporal;) ++since_key;
  const bool temporal_ok = !index_.empty() && previous_width_ == f.width && previous_height_ == f.height &&
                           previous_planes_ == planes && since_key + 1 < kKeyframeInterval;
  auto* z = static_cast<ZSTD_CCtx*>(zctx_);
  const size_t bound = ZSTD_compressBound(planes_.size());
  zbuf_.resize(bound);
  Filter chosen = Filter::Planes;
  size_t best_size = 0;
  for (Filter filter : {Filter::Planes, Filter::Spatial, Filter::Temporal}) {
    const std::vector<uint8_t>* src = &planes_;
    if (filter == Filter::Spatial) {
      spatial_filter(planes_, plane_size, &filtered_);
      src = &filtered_;
    } else if (filter == Filter::Temporal) {
      if (!temporal_ok) continue;
      filtered_.resize(planes_.size());
      for (size_t i = 0; i < planes_.size(); ++i) filtered_[i] = static_cast<uint8_t>(planes_[i] - previous_[i]);
      src = &filtered_;
    }
    size_t n = ZSTD_compress2(z, zbuf_.data(), bound, src->data(), src->size());
    if (ZSTD_isError(n)) {
      *error = path_ + ": frame " + std::to_string(f.frame) + ": zstd: " + ZSTD_getErrorName(n);
      return false;
    }
    if (best_size == 0 || n < best_size) {
      best_size = n;
      chosen = filter;
      best_.assign(zbuf_.begin(), zbuf_.begin() + static_cast<std::ptrdiff_t>(n));
    }
  }

  uint8_t h[kFrameRecordHeaderSize] = {};
  put_u32(&h[0], kFrameRecordMagic);
  put_u32(&h[4], f.width);
  put_u32(&h[8], f.height);
  h[12] = planes;
  h[13] = static_cast<uint8_t>(chosen);
  put_u64(&h[16], f.frame);
  put_u64(&h[24], f.last_call);
  put_u64(&h[32], planes_.size());
  put_u64(&h[40], best_.size());
  put_u32(&h[48], crc32c(best_.data(), best_.size()));
  put_u32(&h[52], crc32c(h, 52));
  IndexEntry e;
  e.frame = f.frame;
  e.last_call = f.last_call;
  e.offset = offset_;
  e.width = f.width;
  e.height = f.height;
  e.planes = planes;
  e.filter = chosen;
  e.stored_size = kFrameRecordHeaderSize + best_.size();
  if (!put(h, sizeof h, error) || !put(best_.data(), best_.size(), error)) return false;
  index_.push_back(e);
  previous_.swap(planes_);
  previous_width_ = f.width;
  previous_height_ = f.height;
  previous_planes_ = planes;
  return true;
}

bool FramesWriter::finish(std::string* error) {
  if (!file_) {
    *error = path_ + ": not open";
    return false;
  }
  const uint64_t index_offset = offset_;
  std::vector<uint8_t> ix(kIndexHeaderSize + index_.size() * kIndexEntrySize + 4);
  put_u32(&ix[0], kIndexRecordMagic);
  put_u64(&ix[8], index_.size());
  for (size_t i = 0; i < index_.size(); ++i) {
    uint8_t* p = &ix[kIndexHeaderSize + i * kIndexEntrySize];
    const IndexEntry& e = index_[i];
    put_u64(p, e.frame);
    put_u64(p + 8, e.last_call);
    put_u64(p + 16, e.offset);
    put_u64(p + 24, e.stored_size);
    put_u32(p + 32, e.width);
    put_u32(p + 36, e.height);
    p[40] = e.planes;
    p[41] = static_cast<uint8_t>(e.filter);
  }
  put_u32(&ix[ix.size() - 4], crc32c(ix.data(), ix.size() - 4));
  uint8_t trailer[kFramesTrailerSize];
  put_u64(trailer, index_offset);
  std::memcpy(trailer + 8, kFramesTrailerMagic, 8);
  bool ok = put(ix.data(), ix.size(), error) && put(trailer, sizeof trailer, error);
  if (std::fclose(file_) != 0 && ok) {
    *error = path_ + ": cannot write: " + std::strerror(errno);
    ok = false;
  }
  file_ = nullptr;
  return ok;
}

// ---------------------------------------------------------------- reader

FramesReader::~FramesReader() {
  if (file_) std::fclose(file_);
  if (dctx_) ZSTD_freeDCtx(static_cast<ZSTD_DCtx*>(dctx_));
}

std::string FramesReader::field(const std::string& key) const {
  for (const auto& [k, v] : fields_)
    if (k == key) return v;
  return "";
}

bool FramesReader::fail(const std::string& what) {
  if (error_.empty()) error_ = path_ + ": " + what;
  ended_ = true;
  return false;
}

bool FramesReader::open(const std::string& path, std::string* error) {
  path_ = path;
  struct stat st;
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_ || ::fstat(fileno(file_), &st) != 0) {
    *error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  file_size_ = static_cast<uint64_t>(st.st_size);
  uint8_t h[kFileHeaderFixed];
  if (std::fread(h, 1, sizeof h, file_) != sizeof h || std::memcmp(h, kFramesMagic, 8) != 0) {
    *error = path + ": not a gltape frames file (no frames magic at byte offset 0)";
    return false;
  }
  const uint16_t major = trace::get_u16(&h[8]), minor = trace::get_u16(&h[10]);
  if (major != kFramesVersionMajor) {
    *error = path + ": frames format version " + std::to_string(major) + "." + std::to_string(minor) +
             ", this gltape reads version " + std::to_string(kFramesVersionMajor) + ".x";
    return false;
  }
  const uint32_t len = get_u32(&h[12]);
  if (uint64_t(kFileHeaderFixed) + len + 4 > file_size_ || len > (1u << 20)) {
    *error = path + ": header at byte offset 0: truncated or too long (" + std::to_string(len) + " bytes of text)";
    return false;
  }
  std::vector<uint8_t> text(len + 4);
  if (std::fread(text.data(), 1, text.size(), file_) != text.size()) {
    *error = path + ": header at byte offset 0: truncated";
    return false;
  }
  uint32_t crc = crc32c(&h[8], 8);
  crc = crc32c(text.data(), len, crc);
  if (crc != get_u32(&text[len])) {
    *error = path + ": header at byte offset 0: checksum mismatch (corrupt)";
    return false;
  }
  size_t start = 0;
  while (start < len) {
    size_t end = start;
    while (end < len && text[end] != '\n') ++end;
    std::string line(reinterpret_cast<const char*>(&text[start]), end - start);
    size_t eq = line.find('=');
    if (eq != std::string::npos) fields_.emplace_back(line.substr(0, eq), unescape_value(line.substr(eq + 1)));
    start = end + 1;
  }
  offset_ = kFileHeaderFixed + len + 4;
  dctx_ = ZSTD_createDCtx();
  return true;
}

bool FramesReader::next(StoredFrame* out) {
  if (ended_ || !file_) return false;
  const uint64_t at = offset_;
  const std::string which =
      "frame " + std::to_string(have_previous_ ? previous_frame_ + 1 : 0) + " at byte offset " + std::to_string(at);
  if (at == file_size_) {
    ended_ = true;  // the writer did not finish: no index; every frame it wrote was read
    return false;
  }
  if (std::fseek(file_, static_cast<long>(at), SEEK_SET) != 0) return fail(which + ": cannot seek");
  uint8_t h[kFrameRecordHeaderSize];
  size_t got = std::fread(h, 1, 4, file_);
  if (got == 4 && get_u32(h) == kIndexRecordMagic) {
    uint8_t ih[kIndexHeaderSize];
    std::memcpy(ih, h, 4);
    if (std::fread(ih + 4, 1, kIndexHeaderSize - 4, file_) != kIndexHeaderSize - 4)
      return fail("index at byte offset " + std::to_string(at) + ": truncated");
    const uint64_t count = get_u64(&ih[8]);
    const uint64_t expected = at + kIndexHeaderSize + count * kIndexEntrySize + 4 + kFramesTrailerSize;
    if (count != frames_read_ || expected != file_size_)
      return fail("index at byte offset " + std::to_string(at) + ": " +
                  (expected > file_size_
                       ? "truncated"
                       : "does not match the " + std::to_string(frames_read_) + " frames before it (corrupt)"));
    complete_ = true;
    ended_ = true;
    return false;
  }
  if (got < 4 || std::fread(h + 4, 1, kFrameRecordHeaderSize - 4, file_) != kFrameRecordHeaderSize - 4)
    return fail(which + ": truncated (the file ends inside the frame's header)");
  if (get_u32(h) != kFrameRecordMagic) return fail(which + ": no frame record there (corrupt)");
  if (crc32c(h, 52) != get_u32(&h[52])) return fail(which + ": frame header checksum mismatch (corrupt)");
  const uint32_t width = get_u32(&h[4]), height = get_u32(&h[8]);
  const uint8_t planes = h[12];
  const auto filter = static_cast<Filter>(h[13]);
  const uint64_t frame = get_u64(&h[16]), last_call = get_u64(&h[24]);
  const uint64_t raw = get_u64(&h[32]), stored = get_u64(&h[40]);
  const std::string named = "frame " + std::to_string(frame) + " at byte offset " + std::to_string(at);
  if (width == 0 || height == 0 || width > kMaxFrameSide || height > kMaxFrameSide || planes == 0 || planes > 7 ||
      h[13] > 2 || raw != raw_frame_bytes(width, height, planes))
    return fail(named + ": impossible frame header (size " + std::to_string(width) + "x" + std::to_string(height) +
                ", planes " + std::to_string(planes) + ", filter " + std::to_string(h[13]) + ")");
  if (at + kFrameRecordHeaderSize + stored > file_size_)
    return fail(named + ": truncated (the record needs " + std::to_string(kFrameRecordHeaderSize + stored) +
                " bytes, the file has " + std::to_string(file_size_ - at) + " from there)");
  zbuf_.resize(stored);
  if (std::fread(zbuf_.data(), 1, stored, file_) != stored) return fail(named + ": cannot read the payload");
  if (crc32c(zbuf_.data(), stored) != get_u32(&h[48])) return fail(named + ": payload checksum mismatch (corrupt)");
  filtered_.resize(raw);
  size_t n = ZSTD_decompressDCtx(static_cast<ZSTD_DCtx*>(dctx_), filtered_.data(), raw, zbuf_.data(), stored);
  if (ZSTD_isError(n) || n != raw) return fail(named + ": payload does not decompress to its size (corrupt)");
  if (filter == Filter::Spatial) {
    spatial_unfilter(&filtered_, size_t(width) * height);
  } else if (filter == Filter::Temporal) {
    if (!have_previous_ || previous_width_ != width || previous_height_ != height || previous_planes_ != planes)
      return fail(named + ": coded against a previous frame of another size or planes (corrupt)");
    for (size_t i = 0; i < raw; ++i) filtered_[i] = static_cast<uint8_t>(filtered_[i] + previous_[i]);
  }
  unshuffle_planes(filtered_.data(), width, height, planes, out);
  out->frame = frame;
  out->last_call = last_call;
  out->width = width;
  out->height = height;
  out->offset = at;
  out->stored_size = kFrameRecordHeaderSize + stored;
  previous_.swap(filtered_);
  previous_width_ = width;
  previous_height_ = height;
  previous_planes_ = planes;
  previous_frame_ = frame;
  have_previous_ = true;
  offset_ = at + kFrameRecordHeaderSize + stored;
  ++frames_read_;
  return true;
}

bool FramesReader::read_index(std::vector<IndexEntry>* out, std::string* error) {
  out->clear();
  uint8_t trailer[kFramesTrailerSize];
  if (file_size_ < kFramesTrailerSize ||
      std::fseek(file_, static_cast<long>(file_size_ - kFramesTrailerSize), SEEK_SET) != 0 ||
      std::fread(trailer, 1, sizeof trailer, file_) != sizeof trailer ||
      std::memcmp(trailer + 8, kFramesTrailerMagic, 8) != 0) {
    *error = path_ + ": no trailer at byte offset " +
             std::to_string(file_size_ >= kFramesTrailerSize ? file_size_ - kFramesTrailerSize : 0) +
             " (the writer did not finish, or the file was cut)";
    return false;
  }
  const uint64_t at = get_u64(trailer);
  const std::string where = path_ + ": index at byte offset " + std::to_string(at);
  uint8_t ih[kIndexHeaderSize];
  if (at + kIndexHeaderSize + 4 + kFramesTrailerSize > file_size_ ||
      std::fseek(file_, static_cast<long>(at), SEEK_SET) || std::fread(ih, 1, sizeof ih, file_) != sizeof ih ||
      get_u32(ih) != kIndexRecordMagic) {
    *error = where + ": no index there (corrupt)";
    return false;
  }
  const uint64_t count = get_u64(&ih[8]);
  if (at + kIndexHeaderSize + count * kIndexEntrySize + 4 + kFramesTrailerSize != file_size_) {
    *error = where + ": its size does not fit the file (corrupt)";
    return false;
  }
  uint32_t crc = crc32c(ih, sizeof ih);
  uint8_t e[kIndexEntrySize];
  for (uint64_t i = 0; i < count; ++i) {
    if (std::fread(e, 1, sizeof e, file_) != sizeof e) {
      *error = where + ": cannot read entry " + std::to_string(i);
      return false;
    }
    crc = crc32c(e, sizeof e, crc);
    IndexEntry x;
    x.frame = get_u64(e);
    x.last_call = get_u64(e + 8);
    x.offset = get_u64(e + 16);
    x.stored_size = get_u64(e + 24);
    x.width = get_u32(e + 32);
    x.height = get_u32(e + 36);
    x.planes = e[40];
    x.filter = static_cast<Filter>(e[41]);
    out->push_back(x);
  }
  uint8_t c[4];
  if (std::fread(c, 1, 4, file_) != 4 || get_u32(c) != crc) {
    *error = where + ": checksum mismatch (corrupt)";
    out->clear();
    return false;
  }
  std::fseek(file_, static_cast<long>(offset_), SEEK_SET);
  return true;
}

}  // namespace gltape::frames
