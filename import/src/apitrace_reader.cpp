// apitrace .trace reader: snappy chunks, then the event stream (see the header).
#include "gltape/apitrace_reader.h"

#include <snappy.h>

#include <cstring>
#include <limits>

namespace gltape::apitrace {

namespace {

// Chunks apitrace writes hold 1 MiB of events (more when one write is
// larger); a length past this is damage, not a chunk.
constexpr uint64_t kMaxChunkBytes = uint64_t{1} << 30;
constexpr int kMaxValueDepth = 32;
constexpr uint64_t kMaxCount = uint64_t{1} << 32;

// Event, detail and value tags of the stream (docs/FORMAT.markdown of apitrace).
enum : uint8_t { kEnter = 0, kLeave = 1 };
enum : uint8_t {
  kDetailEnd = 0,
  kDetailArg = 1,
  kDetailRet = 2,
  kDetailThread = 3,
  kDetailBacktrace = 4,
  kDetailFlags = 5
};
constexpr uint64_t kFlagFake = 1;

}  // namespace

std::string printable(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size() && i < 80; ++i) {
    auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) out += static_cast<char>(c);
    else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (s.size() > 80) out += "...";
  return out;
}

int64_t Value::as_int() const { return static_cast<int64_t>(as_uint()); }

uint64_t Value::as_uint() const {
  switch (type) {
    case Type::True: return 1;
    case Type::SInt:
    case Type::UInt:
    case Type::Enum:
    case Type::Bitmask:
    case Type::Opaque: return u;
    case Type::Float:
    case Type::Double:  // truncated; out of range (or NaN) is 0, not undefined behaviour
      return d > -9.2e18 && d < 9.2e18 ? static_cast<uint64_t>(static_cast<int64_t>(d)) : 0;
    case Type::Array: return elems.size() == 1 ? elems[0].as_uint() : 0;
    default: return 0;
  }
}

double Value::as_double() const {
  switch (type) {
    case Type::Float:
    case Type::Double: return d;
    case Type::SInt:
    case Type::Enum: return static_cast<double>(static_cast<int64_t>(u));
    case Type::Array: return elems.size() == 1 ? elems[0].as_double() : 0;
    default: return static_cast<double>(as_uint());
  }
}

Reader::Reader() = default;

Reader::~Reader() {
  if (file_) std::fclose(file_);
}

bool Reader::open(const std::string& path, std::string* error) {
  name_ = path;
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    *error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  if (std::fseek(file_, 0, SEEK_END) == 0) {
    long size = std::ftell(file_);
    file_size_ = size > 0 ? static_cast<uint64_t>(size) : 0;
    std::fseek(file_, 0, SEEK_SET);
  }
  return start(error);
}

bool Reader::open_memory(std::string data, const std::string& name, std::string* error) {
  name_ = name;
  memory_ = std::move(data);
  file_size_ = memory_.size();
  return start(error);
}

bool Reader::start(std::string* error) {
  uint8_t magic[2] = {0, 0};
  size_t got = 0;
  if (file_) got = std::fread(magic, 1, 2, file_);
  else {
    got = std::min<size_t>(2, memory_.size());
    std::memcpy(magic, memory_.data(), got);
    memory_pos_ = got;
  }
  if (got < 2 || magic[0] != 'a' || magic[1] != 't') {
    if (got == 2 && magic[0] == 0x1f && magic[1] == 0x8b)
      *error =
          name_ + ": a gzip-compressed apitrace trace (apitrace before 3.0): only snappy-compressed traces are read";
    else if (got == 2 && magic[0] == 0x28 && magic[1] == 0xb5)
      *error =
          name_ + ": a zstd-compressed apitrace trace: only snappy-compressed traces (apitrace's default) are read";
    else *error = name_ + ": not an apitrace trace (no snappy \"at\" signature at byte 0)";
    return false;
  }
  try {
    version_ = uint();
    if (version_ < 3 || version_ > 6)
      damage("apitrace trace format version " + std::to_string(version_) + " (versions 3 to 6 are read)");
    if (version_ >= 6) {
      uint();  // semantic version
      for (;;) {
        std::string key, value;
        read_string(&key);
        if (key.empty()) break;
        read_string(&value);
        properties_[key] = value;
      }
    }
  } catch (const Damage& d) {
    *error = d.what;
    error_.clear();
    return false;
  }
  return true;
}

std::string Reader::where() const {
  return "call " + std::to_string(current_call_) + ", snappy chunk at byte " + std::to_string(chunk_offset_) +
         ", byte " + std::to_string(pos_) + " of its " + std::to_string(chunk_.size()) + " decompressed bytes";
}

void Reader::damage(const std::string& what) { throw Damage{name_ + ": " + what + " (" + where() + ")"}; }

// Reads the next chunk into chunk_; false at the end of the file.
bool Reader::load_chunk() {
  uint8_t len[4];
  uint64_t offset = file_ ? static_cast<uint64_t>(std::ftell(file_)) : memory_pos_;
  size_t got;
  if (file_) got = std::fread(len, 1, 4, file_);
  else {
    got = std::min<size_t>(4, memory_.size() - memory_pos_);
    std::memcpy(len, memory_.data() + memory_pos_, got);
    memory_pos_ += got;
  }
  if (got == 0) return false;
  chunk_offset_ = offset;
  pos_ = 0;
  chunk_.clear();
  if (got < 4) damage("truncated file: " + std::to_string(got) + " bytes of a 4-byte chunk length");
  uint64_t n = static_cast<uint64_t>(len[0]) | static_cast<uint64_t>(len[1]) << 8 |
               static_cast<uint64_t>(len[2]) << 16 | static_cast<uint64_t>(len[3]) << 24;
  if (n == 0) return false;  // apitrace's end marker
  if (n > kMaxChunkBytes || (file_size_ && n > file_size_ - offset - 4)) {
    uint64_t left = file_size_ > offset + 4 ? file_size_ - offset - 4 : 0;
    damage("truncated file: a chunk of " + std::to_string(n) + " compressed bytes, " + std::to_string(left) +
           " left in the file");
  }
  compressed_.resize(static_cast<size_t>(n));
  if (file_) got = std::fread(compressed_.data(), 1, compressed_.size(), file_);
  else {
    got = std::min<size_t>(compressed_.size(), memory_.size() - memory_pos_);
    std::memcpy(compressed_.data(), memory_.data() + memory_pos_, got);
    memory_pos_ += got;
  }
  if (got < compressed_.size()) damage("truncated file in a snappy chunk");
  size_t raw = 0;
  if (!snappy::GetUncompressedLength(compressed_.data(), compressed_.size(), &raw) || raw > kMaxChunkBytes ||
      !snappy::Uncompress(compressed_.data(), compressed_.size(), &chunk_)) {
    chunk_.clear();
    damage("corrupt snappy chunk of " + std::to_string(n) + " bytes");
  }
  return true;
}

int Reader::get_byte() {
  while (pos_ >= chunk_.size()) {
    if (eof_ || !load_chunk()) {
      eof_ = true;
      return -1;
    }
  }
  return static_cast<uint8_t>(chunk_[pos_++]);
}

uint8_t Reader::byte() {
  int c = get_byte();
  if (c < 0) damage("truncated trace: the file ends inside a call");
  return static_cast<uint8_t>(c);
}

uint64_t Reader::uint() {
  uint64_t v = 0;
  for (unsigned shift = 0;; shift += 7) {
    uint8_t c = byte();
    if (shift >= 64 || (shift == 63 && (c & 0x7e))) damage("corrupt integer (more than 64 bits)");
    v |= static_cast<uint64_t>(c & 0x7f) << shift;
    if (!(c & 0x80)) return v;
  }
}

void Reader::read_bytes(void* dst, size_t n) {
  auto* out = static_cast<uint8_t*>(dst);
  while (n) {
    if (pos_ >= chunk_.size() && get_byte() >= 0) --pos_;  // loads the next chunk
    if (pos_ >= chunk_.size()) damage("truncated trace: the file ends inside a value");
    size_t k = std::min(n, chunk_.size() - pos_);
    std::memcpy(out, chunk_.data() + pos_, k);
    pos_ += k;
    out += k;
    n -= k;
  }
}

// Strings and blobs grow as their bytes arrive, so a corrupt length ends at
// the end of the file instead of in one huge allocation.
void Reader::read_string(std::string* out) {
  uint64_t n = uint();
  if (n > kMaxCount) damage("corrupt length " + std::to_string(n));
  out->clear();
  while (n) {
    if (pos_ >= chunk_.size() && get_byte() >= 0) --pos_;
    if (pos_ >= chunk_.size()) damage("truncated trace: the file ends inside a string or blob");
    size_t k = static_cast<size_t>(std::min<uint64_t>(n, chunk_.size() - pos_));
    out->append(chunk_.data() + pos_, k);
    pos_ += k;
    n -= k;
  }
}

void Reader::skip_string() {
  std::string s;
  read_string(&s);
}

int64_t Reader::sint_value() {
  uint8_t t = byte();
  if (t == static_cast<uint8_t>(Value::Type::SInt)) return static_cast<int64_t>(0 - uint());  // wraps, never overflows
  if (t == static_cast<uint8_t>(Value::Type::UInt)) return static_cast<int64_t>(uint());
  damage("corrupt enum value (type " + std::to_string(t) + ")");
}

const FunctionSig* Reader::function_sig() {
  uint64_t id = uint();
  if (id > kMaxCount) damage("corrupt function id " + std::to_string(id));
  if (id < functions_.size() && functions_[id]) return functions_[id].get();
  auto sig = std::make_unique<FunctionSig>();
  read_string(&sig->name);
  uint64_t n = uint();
  if (n > 4096) damage("corrupt signature of " + printable(sig->name) + ": " + std::to_string(n) + " arguments");
  sig->arg_names.resize(static_cast<size_t>(n));
  for (auto& a : sig->arg_names) read_string(&a);
  if (id >= functions_.size()) functions_.resize(static_cast<size_t>(id) + 1);
  functions_[id] = std::move(sig);
  return functions_[id].get();
}

// Enum and bitmask signatures: their names only print values; read past them.
void Reader::enum_sig() {
  uint64_t id = uint();
  if (id > kMaxCount) damage("corrupt enum signature id");
  if (id < enums_.size() && enums_[id]) return;
  uint64_t n = uint();
  for (uint64_t i = 0; i < n; ++i) {
    skip_string();
    sint_value();
  }
  if (id >= enums_.size()) enums_.resize(static_cast<size_t>(id) + 1);
  enums_[id] = true;
}

void Reader::bitmask_sig() {
  uint64_t id = uint();
  if (id > kMaxCount) damage("corrupt bitmask signature id");
  if (id < bitmasks_.size() && bitmasks_[id]) return;
  uint64_t n = uint();
  for (uint64_t i = 0; i < n; ++i) {
    skip_string();
    uint();
  }
  if (id >= bitmasks_.size()) bitmasks_.resize(static_cast<size_t>(id) + 1);
  bitmasks_[id] = true;
}

size_t Reader::struct_sig() {
  uint64_t id = uint();
  if (id > kMaxCount) damage("corrupt struct signature id");
  if (id < structs_.size() && structs_[id]) return structs_[id] - 1;
  skip_string();  // struct name
  uint64_t n = uint();
  if (n > 4096) damage("corrupt struct signature: " + std::to_string(n) + " members");
  for (uint64_t i = 0; i < n; ++i) skip_string();
  if (id >= structs_.size()) structs_.resize(static_cast<size_t>(id) + 1);
  structs_[id] = static_cast<size_t>(n) + 1;
  return static_cast<size_t>(n);
}

void Reader::backtrace() {
  uint64_t n = uint();
  if (n > 65536) damage("corrupt backtrace of " + std::to_string(n) + " frames");
  for (uint64_t i = 0; i < n; ++i) {
    uint64_t id = uint();
    if (id > kMaxCount) damage("corrupt backtrace frame id");
    if (id < frames_.size() && frames_[id]) continue;
    for (;;) {
      uint8_t d = byte();
      if (d == 0) break;
      if (d <= 3) skip_string();  // module, function, file name
      else if (d <= 5) uint();    // line number, offset
      else damage("corrupt backtrace frame detail " + std::to_string(d));
    }
    if (id >= frames_.size()) frames_.resize(static_cast<size_t>(id) + 1);
    frames_[id] = true;
  }
}

Value Reader::value(int depth) {
  if (depth > kMaxValueDepth) damage("corrupt value: nested more than " + std::to_string(kMaxValueDepth) + " deep");
  Value v;
  uint8_t t = byte();
  using T = Value::Type;
  if (t > static_cast<uint8_t>(T::WString)) damage("corrupt value: unknown type " + std::to_string(t));
  v.type = static_cast<T>(t);
  switch (v.type) {
    case T::Null:
    case T::False:
    case T::True: break;
    case T::SInt: v.u = 0 - uint(); break;  // two's complement of the magnitude
    case T::UInt:
    case T::Opaque: v.u = uint(); break;
    case T::Float:
      read_bytes(&v.f, 4);
      v.d = v.f;
      break;
    case T::Double: read_bytes(&v.d, 8); break;
    case T::String:
    case T::Blob: read_string(&v.bytes); break;
    case T::Enum:
      enum_sig();
      v.u = static_cast<uint64_t>(sint_value());
      break;
    case T::Bitmask:
      bitmask_sig();
      v.u = uint();
      break;
    case T::Array: {
      uint64_t n = uint();
      if (n > kMaxCount) damage("corrupt array length " + std::to_string(n));
      for (uint64_t i = 0; i < n; ++i) v.elems.push_back(value(depth + 1));
      break;
    }
    case T::Struct: {
      size_t n = struct_sig();
      for (size_t i = 0; i < n; ++i) v.elems.push_back(value(depth + 1));
      break;
    }
    case T::WString: {
      uint64_t n = uint();
      if (n > kMaxCount) damage("corrupt wide string length " + std::to_string(n));
      for (uint64_t i = 0; i < n; ++i) {
        auto c = static_cast<uint32_t>(uint());
        v.bytes.append(reinterpret_cast<const char*>(&c), 4);
      }
      break;
    }
  }
  return v;
}

void Reader::details(Call& call, bool in_leave) {
  for (;;) {
    uint8_t d = byte();
    switch (d) {
      case kDetailEnd: return;
      case kDetailArg: {
        uint64_t index = uint();
        if (index > 4096) damage("corrupt argument index " + std::to_string(index));
        Value v = value(0);
        if (index >= call.args.size()) call.args.resize(static_cast<size_t>(index) + 1);
        call.args[index] = std::move(v);
        break;
      }
      case kDetailRet:
        call.ret = value(0);
        call.has_ret = true;
        break;
      case kDetailThread: call.thread = static_cast<uint32_t>(uint()); break;
      case kDetailBacktrace: backtrace(); break;
      case kDetailFlags:
        if (uint() & kFlagFake) call.fake = true;
        break;
      default: damage(std::string("corrupt call detail ") + std::to_string(d) + (in_leave ? " in a leave event" : ""));
    }
  }
}

bool Reader::next(Call& call) {
  if (!error_.empty()) return false;
  try {
    for (;;) {
      int e = get_byte();
      if (e < 0) {
        unfinished_ = pending_.size();
        return false;
      }
      if (e == kEnter) {
        Call c;
        c.number = next_call_++;
        current_call_ = c.number;
        if (version_ >= 4) c.thread = static_cast<uint32_t>(uint());
        c.sig = function_sig();
        details(c, false);
        pending_[c.number] = std::move(c);
      } else if (e == kLeave) {
        uint64_t no = uint();
        current_call_ = no;
        auto it = pending_.find(no);
        if (it == pending_.end()) damage("leave event of call " + std::to_string(no) + ", which was not entered");
        details(it->second, true);
        call = std::move(it->second);
        pending_.erase(it);
        return true;
      } else {
        damage("corrupt event type " + std::to_string(e));
      }
    }
  } catch (const Damage& d) {
    error_ = d.what;
    return false;
  }
}

}  // namespace gltape::apitrace
