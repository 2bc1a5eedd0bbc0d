// apitrace trace -> gltape trace (see gltape/apitrace_import.h and import/README.md).
#include "gltape/apitrace_import.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <ctime>
#include <map>
#include <unordered_map>

#include "gltape/api_model.h"
#include "gltape/apitrace_reader.h"
#include "gltape/trace_writer.h"

namespace gltape::apitrace {

namespace {

using api::Kind;
using api::SizeRule;
using trace::ClientArraySlot;

// GLX attributes the requested framebuffer config is read from (glx.xml).
constexpr uint64_t kGlxRgba = 4, kGlxDoublebuffer = 5, kGlxStereo = 6, kGlxAlphaSize = 11, kGlxDepthSize = 12,
                   kGlxStencilSize = 13, kGlxAccumRedSize = 14, kGlxAccumAlphaSize = 17, kGlxSamples = 100001;

// GL enums of the client array types, for their element sizes.
uint32_t gl_type_bytes(uint64_t type) {
  switch (type) {
    case 0x1400:  // GL_BYTE
    case 0x1401: return 1;
    case 0x1402:  // GL_SHORT
    case 0x1403:
    case 0x140B: return 2;  // GL_HALF_FLOAT
    case 0x1404:            // GL_INT
    case 0x1405:
    case 0x1406: return 4;  // GL_FLOAT
    case 0x140A: return 8;  // GL_DOUBLE
    default: return 0;
  }
}

// A user-memory array apitrace wrote before a draw, held until the draw
// says which elements it reads.
struct PendingArray {
  int slot = 0;
  uint32_t size = 0, type = 0, stride = 0, element_bytes = 0;
  std::string bytes;  // elements 0 to the last one read
};

struct PendingMakeCurrent {
  bool pending = false;
  uint64_t ctx = 0, drawable = 0;
};

// Bytes of a value as the program's memory held them, elements of `elem` kind.
void pack(const Value& v, Kind elem, std::string* out) {
  using T = Value::Type;
  switch (v.type) {
    case T::Blob:
    case T::String: out->append(v.bytes); return;
    case T::Array:
    case T::Struct:
      for (const Value& e : v.elems) pack(e, elem, out);
      return;
    default: break;
  }
  size_t n = api::kind_size(elem);
  if (n == 0) n = 8;  // a pointer in a struct
  uint8_t b[8] = {};
  if (elem == Kind::F32) {
    float f = v.type == T::Float ? v.f : static_cast<float>(v.as_double());
    std::memcpy(b, &f, 4);
  } else if (elem == Kind::F64) {
    double d = v.as_double();
    std::memcpy(b, &d, 8);
  } else {
    uint64_t u = v.as_uint();
    std::memcpy(b, &u, n);  // little-endian: the low bytes
  }
  out->append(reinterpret_cast<const char*>(b), n);
}

class Converter {
 public:
  Converter(trace::TraceWriter& w, ImportResult& r) : w_(w), r_(r) {}

  void call(const Call& c);
  void finish();

 private:
  struct Tally {
    uint64_t count = 0, first = 0;
  };
  void tally(std::map<std::string, Tally>& m, const std::string& key, uint64_t call_no);
  void emit_pending_make_current();
  void fake_call(const Call& c);
  void client_array(const Call& c, const std::string& name);
  void emit_client_arrays(const Call* draw);
  void encode_call(const Call& c, const api::Function& fn);
  void scalar(const Value& v, Kind k);
  void events_after(const Call& c, const std::string& name);
  trace::FramebufferConfig requested_config(const Value& attribs, bool choose_visual) const;
  std::pair<uint32_t, uint32_t> drawable_size(uint64_t drawable) const {
    auto it = sizes_.find(drawable);
    return it == sizes_.end() ? std::make_pair(0u, 0u) : it->second;
  }

  trace::TraceWriter& w_;
  ImportResult& r_;
  std::unordered_map<uint32_t, uint32_t> threads_;  // apitrace thread -> gltape thread index
  uint32_t last_thread_ = 0;
  std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> sizes_;  // drawable -> size
  std::unordered_map<uint64_t, trace::FramebufferConfig> configs_;     // context -> config
  trace::FramebufferConfig last_requested_;
  PendingMakeCurrent pending_;
  std::vector<PendingArray> arrays_;
  uint64_t current_ctx_ = 0, current_drawable_ = 0;
  uint32_t client_unit_ = 0;
  std::map<std::string, Tally> unknown_, fake_skipped_, mapped_writes_;
  std::map<std::string, bool> untraced_written_;
};

void Converter::tally(std::map<std::string, Tally>& m, const std::string& key, uint64_t call_no) {
  Tally& t = m[key];
  if (t.count++ == 0) t.first = call_no;
}

void Converter::emit_pending_make_current() {
  if (!pending_.pending) return;
  pending_.pending = false;
  auto [wd, ht] = drawable_size(pending_.drawable);
  w_.make_current(pending_.ctx, pending_.drawable, wd, ht);
}

trace::FramebufferConfig Converter::requested_config(const Value& attribs, bool choose_visual) const {
  // What Mesa's GLX gives such a request: 8-bit colour, alpha only when
  // asked for, depth 24 (32 when more than 24 is asked), stencil 8, accum
  // 16 per channel when asked, double buffering as asked.
  trace::FramebufferConfig c;
  c.alpha = 0;
  c.depth = 0;
  c.stencil = 0;
  c.double_buffered = !choose_visual;  // glXChooseFBConfig: GLX_DONT_CARE; Mesa lists double-buffered first
  bool accum = false;
  const auto& e = attribs.elems;
  for (size_t i = 0; i < e.size(); ++i) {
    uint64_t a = e[i].as_uint();
    if (a == 0) break;
    if (choose_visual && (a == kGlxRgba || a == kGlxDoublebuffer || a == kGlxStereo)) {
      if (a == kGlxDoublebuffer) c.double_buffered = true;
      continue;
    }
    if (i + 1 >= e.size()) break;
    uint64_t v = e[++i].as_uint();
    if (a == kGlxDoublebuffer) c.double_buffered = v != 0;
    else if (a == kGlxAlphaSize) c.alpha = v ? 8 : 0;
    else if (a == kGlxDepthSize) c.depth = v == 0 ? 0 : v > 24 ? 32 : 24;
    else if (a == kGlxStencilSize) c.stencil = v ? 8 : 0;
    else if (a >= kGlxAccumRedSize && a <= kGlxAccumAlphaSize && v) accum = true;
    else if (a == kGlxSamples) c.samples = static_cast<uint32_t>(v);
  }
  if (accum) c.accum_red = c.accum_green = c.accum_blue = c.accum_alpha = 16;
  return c;
}

void Converter::scalar(const Value& v, Kind k) {
  switch (k) {
    case Kind::I8:
    case Kind::I16:
    case Kind::I32:
    case Kind::I64: w_.arg_sint(v.as_int()); break;
    case Kind::F32: w_.arg_f32(v.type == Value::Type::Float ? v.f : static_cast<float>(v.as_double())); break;
    case Kind::F64: w_.arg_f64(v.as_double()); break;
    case Kind::String:
      if (v.type == Value::Type::String || v.type == Value::Type::Blob) w_.arg_string(v.bytes.c_str());
      else w_.arg_string(nullptr);
      break;
    case Kind::Void: break;
    default: {
      // Handles that apitrace wrote as a struct (XVisualInfo *) or an array
      // (glXChooseFBConfig's list) keep a non-zero stand-in: only their
      // identity matters to a replay.
      uint64_t u = v.as_uint();
      if (!u && (v.type == Value::Type::Struct || (v.type == Value::Type::Array && !v.elems.empty()))) u = 1;
      w_.arg_uint(u);
      break;
    }
  }
}

void Converter::encode_call(const Call& c, const api::Function& fn) {
  static const Value kNull;
  w_.begin_call(fn);
  std::vector<std::pair<uint32_t, std::string>> outputs;
  for (uint32_t i = 0; i < fn.nparams; ++i) {
    const api::Param& p = fn.params[i];
    const Value& v = i < c.args.size() ? c.args[i] : kNull;
    if (p.kind != Kind::Array) {
      scalar(v, p.kind);
      continue;
    }
    using T = Value::Type;
    if (p.size_rule == SizeRule::ClientArray) {
      w_.arg_address(v.as_uint());
      continue;
    }
    bool is_input = !p.output || p.size_rule == SizeRule::AttribsGlx || p.size_rule == SizeRule::AttribsEgl;
    if (!is_input) {
      // Outputs: an address, then what apitrace recorded the call wrote there.
      if (v.is_null()) {
        w_.arg_null();
        continue;
      }
      w_.arg_address(v.type == T::Opaque ? v.u : 1);
      bool recorded_rule = p.size_rule == SizeRule::Fixed || p.size_rule == SizeRule::Param ||
                           p.size_rule == SizeRule::Pname || p.size_rule == SizeRule::PackImage ||
                           p.size_rule == SizeRule::PixelMap || p.size_rule == SizeRule::TexImage;
      // apitrace writes a select/feedback buffer at the call that names it,
      // before GL filled it: not an output (the capture shim's are at glRenderMode).
      bool names_buffer = std::strcmp(fn.name, "glSelectBuffer") == 0 || std::strcmp(fn.name, "glFeedbackBuffer") == 0;
      if (recorded_rule && !names_buffer && (v.type == T::Array || v.type == T::Blob)) {
        std::string bytes;
        pack(v, p.elem, &bytes);
        outputs.emplace_back(i, std::move(bytes));
      }
      continue;
    }
    switch (v.type) {
      case T::Null: w_.arg_null(); break;
      case T::Opaque:
      case T::UInt:
      case T::SInt: w_.arg_address(v.u); break;  // an offset into a bound buffer
      default: {
        std::string bytes;
        pack(v, p.elem, &bytes);
        w_.arg_array(bytes.data(), bytes.size());
        break;
      }
    }
  }
  if (std::strcmp(fn.ret_ctype, "void") != 0) scalar(c.ret, fn.ret == Kind::Void ? Kind::Handle : fn.ret);
  w_.end_call();
  ++r_.calls_written;
  for (auto& [index, bytes] : outputs) w_.output(index, bytes.data(), bytes.size());
}

void Converter::client_array(const Call& c, const std::string& name) {
  // apitrace writes a user-memory array before each draw that reads it, as a
  // made-up pointer call whose pointer is a blob of elements 0 to the last read.
  auto arg = [&](size_t i) -> const Value& {
    static const Value kNull;
    return i < c.args.size() ? c.args[i] : kNull;
  };
  int slot = -1;
  uint64_t size = 0, type = 0, stride = 0;
  const Value* data = nullptr;
  std::string base =
      name.size() > 3 && (name.compare(name.size() - 3, 3, "ARB") == 0 || name.compare(name.size() - 3, 3, "EXT") == 0)
          ? name.substr(0, name.size() - 3)
          : name;
  if (base == "glVertexPointer" || base == "glColorPointer" || base == "glTexCoordPointer" ||
      base == "glSecondaryColorPointer") {
    size = arg(0).as_uint(), type = arg(1).as_uint(), stride = arg(2).as_uint(), data = &arg(3);
    slot = base == "glVertexPointer"  ? static_cast<int>(ClientArraySlot::Vertex)
           : base == "glColorPointer" ? static_cast<int>(ClientArraySlot::Color)
           : base == "glSecondaryColorPointer"
               ? static_cast<int>(ClientArraySlot::SecondaryColor)
               : static_cast<int>(ClientArraySlot::TexCoord0) + static_cast<int>(client_unit_);
  } else if (base == "glNormalPointer" || base == "glIndexPointer" || base == "glFogCoordPointer") {
    size = base == "glNormalPointer" ? 3 : 1, type = arg(0).as_uint(), stride = arg(1).as_uint(), data = &arg(2);
    slot = base == "glNormalPointer"  ? static_cast<int>(ClientArraySlot::Normal)
           : base == "glIndexPointer" ? static_cast<int>(ClientArraySlot::Index)
                                      : static_cast<int>(ClientArraySlot::FogCoord);
  } else if (base == "glEdgeFlagPointer") {
    size = 1, type = 0x1401, stride = arg(0).as_uint(), data = &arg(1);
    slot = static_cast<int>(ClientArraySlot::EdgeFlag);
  } else if (base == "glVertexAttribPointer") {
    uint64_t index = arg(0).as_uint();
    if (index < 16) {
      size = arg(1).as_uint() + (arg(3).as_uint() ? 256 : 0), type = arg(2).as_uint(), stride = arg(4).as_uint();
      data = &arg(5);
      slot = 32 + static_cast<int>(index);
    }
  }
  if (slot < 0 || !data || data->type != Value::Type::Blob) {
    tally(fake_skipped_, name, c.number);
    return;
  }
  uint64_t components = slot >= 32 ? (size & 255) : size;
  if (components == 0x80E1) components = 4;  // GL_BGRA colours
  uint64_t element_bytes = slot == static_cast<int>(ClientArraySlot::EdgeFlag) ? 1 : components * gl_type_bytes(type);
  if (!stride) stride = element_bytes;
  PendingArray a;
  a.slot = slot;
  a.size = static_cast<uint32_t>(size);
  a.type = static_cast<uint32_t>(type);
  a.stride = static_cast<uint32_t>(stride);
  a.element_bytes = static_cast<uint32_t>(element_bytes);
  a.bytes = data->bytes;
  arrays_.push_back(std::move(a));
}

// The held arrays as client array records of the elements `draw` reads (as
// the capture shim records them: first = the lowest index); all of each
// when the range is not known.
void Converter::emit_client_arrays(const Call* draw) {
  if (arrays_.empty()) return;
  int64_t lo = 0, hi = INT64_MAX;
  if (draw) {
    const std::string& n = draw->sig->name;
    auto arg = [&](size_t i) -> const Value& {
      static const Value kNull;
      return i < draw->args.size() ? draw->args[i] : kNull;
    };
    const Value* indices = nullptr;
    uint64_t type = 0, count = 0;
    // Ranges past 2^32 elements are not a real draw's: all of each array then.
    auto in_range = [](int64_t v) { return v >= 0 && v < (int64_t{1} << 32); };
    if (n == "glDrawArrays" || n == "glDrawArraysEXT") {
      if (in_range(arg(1).as_int()) && in_range(arg(2).as_int()) && arg(2).as_int() > 0) {
        lo = arg(1).as_int();
        hi = lo + arg(2).as_int() - 1;
      }
    } else if (n == "glArrayElement" || n == "glArrayElementEXT") {
      if (in_range(arg(0).as_int())) lo = hi = arg(0).as_int();
    } else if (n == "glDrawElements") {
      count = arg(1).as_uint(), type = arg(2).as_uint(), indices = &arg(3);
    } else if (n == "glDrawRangeElements" || n == "glDrawRangeElementsEXT") {
      count = arg(3).as_uint(), type = arg(4).as_uint(), indices = &arg(5);
    }
    uint32_t ts = gl_type_bytes(type);
    if (indices && indices->type == Value::Type::Blob && ts && ts != 8 && count &&
        count <= indices->bytes.size() / ts) {
      uint32_t mn = UINT32_MAX, mx = 0;
      for (uint64_t i = 0; i < count; ++i) {
        uint32_t v = 0;
        std::memcpy(&v, indices->bytes.data() + i * ts, ts);
        mn = std::min(mn, v);
        mx = std::max(mx, v);
      }
      lo = mn, hi = mx;
    }
    if (lo < 0 || hi < lo) lo = 0, hi = INT64_MAX;
  }
  for (const PendingArray& a : arrays_) {
    uint64_t start = static_cast<uint64_t>(lo) * a.stride;
    uint64_t end = a.bytes.size();
    if (hi != INT64_MAX) end = std::min<uint64_t>(end, static_cast<uint64_t>(hi) * a.stride + a.element_bytes);
    uint32_t first = static_cast<uint32_t>(lo);
    if (start >= end) start = 0, end = a.bytes.size(), first = 0;
    w_.client_array(static_cast<ClientArraySlot>(a.slot), a.size, a.type, a.stride, first, a.bytes.data() + start,
                    end - start);
    ++r_.client_arrays;
  }
  arrays_.clear();
}

void Converter::fake_call(const Call& c) {
  const std::string& name = c.sig->name;
  if (name == "glViewport" || name == "glScissor") {
    // Written after a make-current (and when the drawable's size changed): the size.
    if (name == "glViewport" && c.args.size() >= 4) {
      uint64_t drawable = pending_.pending ? pending_.drawable : current_drawable_;
      sizes_[drawable] = {static_cast<uint32_t>(c.args[2].as_uint()), static_cast<uint32_t>(c.args[3].as_uint())};
    }
    return;
  }
  if (name == "glClientActiveTexture" || name == "glClientActiveTextureARB") {
    if (!c.args.empty()) client_unit_ = static_cast<uint32_t>(c.args[0].as_uint() - 0x84C0) & 31;
    return;
  }
  if (name.find("Pointer") != std::string::npos) {
    client_array(c, name);
    return;
  }
  tally(fake_skipped_, name, c.number);
}

void Converter::events_after(const Call& c, const std::string& name) {
  auto arg = [&](size_t i) -> uint64_t { return i < c.args.size() ? c.args[i].as_uint() : 0; };
  uint64_t ret = c.has_ret ? c.ret.as_uint() : 0;
  if (name == "glXChooseFBConfig" || name == "glXChooseVisual") {
    if (c.args.size() > 2) last_requested_ = requested_config(c.args[2], name == "glXChooseVisual");
  } else if (name == "glXCreateContext" || name == "glXCreateNewContext" || name == "glXCreateContextAttribsARB" ||
             name == "eglCreateContext") {
    if (!ret) return;
    uint64_t share = name == "glXCreateNewContext" ? arg(3) : arg(2);
    trace::FramebufferConfig config = name == "eglCreateContext" ? trace::FramebufferConfig{} : last_requested_;
    configs_[ret] = config;
    w_.context(ret, share, config);
    ++r_.contexts;
  } else if (name == "glXDestroyContext" || name == "eglDestroyContext") {
    if (arg(1)) w_.context_destroy(arg(1));
  } else if (name == "glXMakeCurrent" || name == "glXMakeContextCurrent" || name == "eglMakeCurrent") {
    if (c.has_ret && !ret) return;
    uint64_t ctx = name == "glXMakeCurrent" ? arg(2) : arg(3);
    uint64_t drawable = arg(1);
    current_ctx_ = ctx;
    current_drawable_ = ctx ? drawable : 0;
    if (!ctx) {
      pending_.pending = false;
      w_.make_current(0, 0, 0, 0);
      return;
    }
    // Emitted before the next record, once apitrace's size call (if any) is read.
    pending_ = {true, ctx, drawable};
  } else if (name == "glXSwapBuffers" || name == "eglSwapBuffers") {
    auto it = configs_.find(current_ctx_);
    if (it != configs_.end() && !it->second.double_buffered) return;
    auto [wd, ht] = drawable_size(current_drawable_);
    w_.frame_end(current_ctx_, wd, ht);
    ++r_.frames;
  } else if (name == "glFlush" || name == "glFinish") {
    auto it = configs_.find(current_ctx_);
    if (!current_ctx_ || it == configs_.end() || it->second.double_buffered) return;
    auto [wd, ht] = drawable_size(current_drawable_);
    w_.frame_end(current_ctx_, wd, ht);
    ++r_.frames;
  } else if (name == "glClientActiveTexture" || name == "glClientActiveTextureARB") {
    client_unit_ = static_cast<uint32_t>(arg(0) - 0x84C0) & 31;
  }
}

void Converter::call(const Call& c) {
  ++r_.calls_read;
  const std::string& name = c.sig->name;
  if (c.fake) {
    fake_call(c);
    return;
  }
  emit_pending_make_current();
  if (name == "memcpy") {
    // apitrace's record of the bytes a program wrote through a mapped buffer.
    tally(mapped_writes_, name, c.number);
    return;
  }
  const api::Function* fn = api::find_function(name);
  if (!fn) {
    tally(unknown_, name, c.number);
    if (!untraced_written_[name]) {
      untraced_written_[name] = true;
      w_.untraced(name.c_str());
    }
    return;
  }
  auto [it, added] = threads_.emplace(c.thread, static_cast<uint32_t>(threads_.size()));
  if (it->second != last_thread_) {
    last_thread_ = it->second;
    w_.thread(last_thread_);
  }
  emit_client_arrays(&c);
  encode_call(c, *fn);
  events_after(c, name);
}

void Converter::finish() {
  emit_pending_make_current();
  emit_client_arrays(nullptr);
  for (auto& [name, t] : unknown_)
    r_.not_imported.push_back(printable(name) + ": " + std::to_string(t.count) +
                              " calls left out (not in gltape's API model), first at call " + std::to_string(t.first));
  for (auto& [name, t] : mapped_writes_)
    r_.not_imported.push_back("mapped-buffer writes (apitrace's " + name + "): " + std::to_string(t.count) +
                              " left out, first at call " + std::to_string(t.first));
  for (auto& [name, t] : fake_skipped_)
    r_.not_imported.push_back(printable(name) + " (made up by apitrace): " + std::to_string(t.count) +
                              " left out, first at call " + std::to_string(t.first));
}

uint64_t file_size(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? static_cast<uint64_t>(st.st_size) : 0;
}

}  // namespace

bool import_trace(const std::string& input, const std::string& output, ImportResult* result) {
  ImportResult& r = *result;
  struct stat st;
  if (::stat(input.c_str(), &st) != 0) {
    r.status = 2;
    r.error = input + ": no such file";
    return false;
  }
  Reader reader;
  std::string err;
  if (!reader.open(input, &err)) {
    r.status = 3;
    r.error = err;
    return false;
  }
  trace::Header header;
  header.set("creator", "gltape import (from apitrace trace format " + std::to_string(reader.version()) + ")");
  header.set("imported_from", input);
  // Header values are lines: a line break in a property would end one.
  auto property = [&](const char* key, const char* header_key) {
    auto it = reader.properties().find(key);
    if (it == reader.properties().end()) return;
    std::string v = it->second;
    for (char& ch : v)
      if (ch == '\n' || ch == '\r' || ch == '\0') ch = ' ';
    header.set(header_key, v);
  };
  property("process.name", "program");
  property("process.commandLine", "command_line");
  char when[32];
  std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  header.set("time", when);

  trace::TraceWriter writer;
  trace::WriterOptions options;
  options.background = false;
  if (!writer.open(output, header, options, &err)) {
    r.status = 2;
    r.error = output + ": " + err;
    return false;
  }
  Converter conv(writer, r);
  Call call;
  while (reader.next(call)) conv.call(call);
  if (!reader.ok()) {
    writer.close();
    ::unlink(output.c_str());
    r.status = 3;
    r.error = reader.error() + "; nothing written";
    return false;
  }
  conv.finish();
  if (reader.unfinished_calls())
    r.not_imported.push_back(std::to_string(reader.unfinished_calls()) +
                             " calls entered but never returned (the program ended inside them)");
  if (!writer.close(&err)) {
    r.status = 2;
    r.error = output + ": " + err;
    return false;
  }
  r.input_bytes = file_size(input);
  r.output_bytes = file_size(output);
  return true;
}

}  // namespace gltape::apitrace
