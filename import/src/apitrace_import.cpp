// apitrace trace -> gltape trace (see gltape/apitrace_import.h and import/README.md).
#include "gltape/apitrace_import.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <ctime>
#include <map>
#include <tuple>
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

// EGL attributes a requested config is read from (egl.xml).
constexpr int64_t kEglBufferSize = 0x3020, kEglAlphaSize = 0x3021, kEglBlueSize = 0x3022, kEglGreenSize = 0x3023,
                  kEglRedSize = 0x3024, kEglDepthSize = 0x3025, kEglStencilSize = 0x3026, kEglSamples = 0x3031,
                  kEglSampleBuffers = 0x3032, kEglNone = 0x3038, kEglDontCare = -1;
// EGL platforms whose configs are the X server's visuals (EGL_PLATFORM_X11_KHR, _XCB_EXT).
constexpr uint64_t kEglPlatformX11 = 0x31D5, kEglPlatformXcb = 0x31DC;

// An EGL config as the request sorts it: its sizes and its place in the list.
struct EglConfig {
  trace::FramebufferConfig fb;
  uint32_t buffer_size = 0, id = 0;
};

// The configs Mesa's EGL lists for desktop GL (Mesa 22, llvmpipe): each
// colour format with depth/stencil 0/0, 16/0, 24/0, 24/8, 32/0, unsampled and
// 4 samples. X11 displays have the visuals' RGB888 and ARGB8888; the others
// (surfaceless, device, ...) also RGB565, RGB101010 and ARGB2101010.
std::vector<EglConfig> mesa_egl_configs(bool x11) {
  struct Colour {
    uint32_t r, g, b, a;
  };
  static const uint32_t kDepthStencil[5][2] = {{0, 0}, {16, 0}, {24, 0}, {24, 8}, {32, 0}};
  std::vector<EglConfig> out;
  auto add = [&](const Colour& c, const uint32_t* ds, uint32_t samples) {
    EglConfig e;
    e.fb.red = c.r, e.fb.green = c.g, e.fb.blue = c.b, e.fb.alpha = c.a;
    e.fb.depth = ds[0], e.fb.stencil = ds[1], e.fb.samples = samples;
    e.fb.double_buffered = true;  // as the capture records an EGL context: its surfaces decide
    e.buffer_size = c.r + c.g + c.b + c.a;
    e.id = static_cast<uint32_t>(out.size()) + 1;
    out.push_back(e);
  };
  std::vector<Colour> opaque = {{8, 8, 8, 0}}, with_alpha = {{8, 8, 8, 8}};
  if (!x11) opaque = {{5, 6, 5, 0}, {8, 8, 8, 0}, {10, 10, 10, 0}}, with_alpha = {{10, 10, 10, 2}, {8, 8, 8, 8}};
  for (const Colour& c : opaque)
    for (uint32_t samples : {0u, 4u})
      for (const auto& ds : kDepthStencil) add(c, ds, samples);
  for (uint32_t samples : {0u, 4u})
    for (const auto& ds : kDepthStencil)
      for (const Colour& c : with_alpha) add(c, ds, samples);
  return out;
}

// eglChooseConfig's answer to an attribute list, best first (EGL 1.5 3.4.1:
// the sizes asked are minimums; sorted by the larger sum of the colour sizes
// asked for, then the smaller buffer size, sample buffers, samples, depth,
// stencil, then the list's order).
std::vector<EglConfig> egl_choose(const Value& attribs, bool x11) {
  int64_t want[6] = {0, 0, 0, 0, 0, 0};  // red green blue alpha depth stencil
  int64_t buffer_size = 0, samples = 0, sample_buffers = 0;
  const auto& e = attribs.elems;
  for (size_t i = 0; i + 1 < e.size(); i += 2) {
    int64_t a = e[i].as_int(), v = e[i + 1].as_int();
    if (a == kEglNone) break;
    if (a == kEglRedSize) want[0] = v;
    else if (a == kEglGreenSize) want[1] = v;
    else if (a == kEglBlueSize) want[2] = v;
    else if (a == kEglAlphaSize) want[3] = v;
    else if (a == kEglDepthSize) want[4] = v;
    else if (a == kEglStencilSize) want[5] = v;
    else if (a == kEglBufferSize) buffer_size = v;
    else if (a == kEglSamples) samples = v;
    else if (a == kEglSampleBuffers) sample_buffers = v;
  }
  auto at_least = [](uint32_t have, int64_t asked) { return asked == kEglDontCare || int64_t{have} >= asked; };
  std::vector<EglConfig> out;
  for (const EglConfig& c : mesa_egl_configs(x11)) {
    const uint32_t have[6] = {c.fb.red, c.fb.green, c.fb.blue, c.fb.alpha, c.fb.depth, c.fb.stencil};
    bool ok = at_least(c.buffer_size, buffer_size) && at_least(c.fb.samples, samples) &&
              at_least(c.fb.samples ? 1 : 0, sample_buffers);
    for (int k = 0; k < 6 && ok; ++k) ok = at_least(have[k], want[k]);
    if (ok) out.push_back(c);
  }
  auto colour_bits = [&](const EglConfig& c) {
    const uint32_t have[4] = {c.fb.red, c.fb.green, c.fb.blue, c.fb.alpha};
    uint32_t sum = 0;
    for (int k = 0; k < 4; ++k)
      if (want[k] != 0 && want[k] != kEglDontCare) sum += have[k];
    return sum;
  };
  std::stable_sort(out.begin(), out.end(), [&](const EglConfig& a, const EglConfig& b) {
    auto key = [&](const EglConfig& c) {
      return std::make_tuple(~colour_bits(c), c.buffer_size, c.fb.samples ? 1u : 0u, c.fb.samples, c.fb.depth,
                             c.fb.stencil, c.id);
    };
    return key(a) < key(b);
  });
  return out;
}

// glInterleavedArrays formats GL_V2F..GL_T4F_C4F_N3F_V4F (GL 1.5 table 2.5):
// texcoord size, colour size and type, normal?, vertex size, the byte
// offsets of colour, normal, vertex, and the bytes of one element.
struct InterleavedFormat {
  uint32_t t, c, ctype;
  bool n;
  uint32_t v, pc, pn, pv, bytes;
};
constexpr uint32_t kGlV2f = 0x2A20;
const InterleavedFormat kInterleaved[] = {
    {0, 0, 0, false, 2, 0, 0, 0, 8},          // GL_V2F
    {0, 0, 0, false, 3, 0, 0, 0, 12},         // GL_V3F
    {0, 4, 0x1401, false, 2, 0, 0, 4, 12},    // GL_C4UB_V2F
    {0, 4, 0x1401, false, 3, 0, 0, 4, 16},    // GL_C4UB_V3F
    {0, 3, 0x1406, false, 3, 0, 0, 12, 24},   // GL_C3F_V3F
    {0, 0, 0, true, 3, 0, 0, 12, 24},         // GL_N3F_V3F
    {0, 4, 0x1406, true, 3, 0, 16, 28, 40},   // GL_C4F_N3F_V3F
    {2, 0, 0, false, 3, 0, 0, 8, 20},         // GL_T2F_V3F
    {4, 0, 0, false, 4, 0, 0, 16, 32},        // GL_T4F_V4F
    {2, 4, 0x1401, false, 3, 8, 0, 12, 24},   // GL_T2F_C4UB_V3F
    {2, 3, 0x1406, false, 3, 8, 0, 20, 32},   // GL_T2F_C3F_V3F
    {2, 0, 0, true, 3, 0, 8, 20, 32},         // GL_T2F_N3F_V3F
    {2, 4, 0x1406, true, 3, 8, 24, 36, 48},   // GL_T2F_C4F_N3F_V3F
    {4, 4, 0x1406, true, 4, 16, 32, 44, 60},  // GL_T4F_C4F_N3F_V4F
};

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

// A buffer range mapped for writing, and what apitrace's memcpy records say
// the program left in it: (offset in the range, bytes), in the order written.
struct Mapping {
  uint64_t ctx = 0, target = 0, pointer = 0;
  uint64_t length = 0;  // 0: not known (a glMapBuffer of a buffer whose size the trace does not say)
  bool writes = false, flush_explicit = false;
  std::vector<std::pair<uint64_t, std::string>> pieces;

  // How many bytes from `off` on the pieces hold without a gap (at most len).
  uint64_t covered(uint64_t off, uint64_t len) const {
    std::vector<std::pair<uint64_t, uint64_t>> spans;  // [start, end) of each piece
    for (const auto& [o, b] : pieces) spans.emplace_back(o, o + b.size());
    std::sort(spans.begin(), spans.end());
    uint64_t end = off;
    for (const auto& [a, b] : spans)
      if (a <= end && b > end) end = b;
    return std::min(end - off, len);
  }
  // Bytes off..off+len (all covered), later writes over earlier ones.
  std::string bytes(uint64_t off, uint64_t len) const {
    std::string out(len, '\0');
    for (const auto& [o, b] : pieces) {
      uint64_t lo = std::max(o, off), hi = std::min(o + b.size(), off + len);
      if (lo < hi) std::memcpy(out.data() + (lo - off), b.data() + (lo - o), hi - lo);
    }
    return out;
  }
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
  void real_call(const Call& c, const api::Function& fn, const std::string& name);
  void mapped_write(const Call& c);
  void mapping_events(const Call& c, const std::string& name);
  Mapping* find_mapping(uint64_t target);
  bool interleaved_arrays();
  void egl_events(const Call& c, const std::string& name);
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
  // Mapped buffers: the bound buffer of each (context, target), each buffer's size, the mappings.
  std::map<std::pair<uint64_t, uint64_t>, uint64_t> bound_buffers_;
  std::unordered_map<uint64_t, uint64_t> buffer_sizes_;
  std::vector<Mapping> mappings_;
  // glInterleavedArrays of client memory, as apitrace records it: made-up
  // glEnable/DisableClientState calls, then at each draw the arrays' pointer calls.
  struct {
    bool active = false, t = false, c = false, n = false;
    uint32_t unit = 0;
  } interleaved_;
  // EGL: each display's platform, and each config handle's config.
  std::unordered_map<uint64_t, bool> egl_x11_;
  std::unordered_map<uint64_t, trace::FramebufferConfig> egl_configs_;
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

// After a glInterleavedArrays of client memory, the draw's vertex, normal,
// colour and texcoord arrays (apitrace's separate pointer calls, each a blob
// from its own first byte) as the one interleaved array the capture records
// (slot Interleaved, size = the format, type 0): the format their sizes and
// types are, the bytes put back at their offsets in the element. False
// (the arrays stay separate) when they are not one format's, or their
// blobs are not of one memory.
bool Converter::interleaved_arrays() {
  if (!interleaved_.active) return false;
  const int tex = static_cast<int>(ClientArraySlot::TexCoord0) + static_cast<int>(interleaved_.unit);
  const PendingArray *v = nullptr, *c = nullptr, *n = nullptr, *t = nullptr;
  for (const PendingArray& a : arrays_) {
    if (a.slot == static_cast<int>(ClientArraySlot::Vertex)) v = &a;
    else if (a.slot == static_cast<int>(ClientArraySlot::Color)) c = &a;
    else if (a.slot == static_cast<int>(ClientArraySlot::Normal)) n = &a;
    else if (a.slot == tex) t = &a;
  }
  if (!v || !!c != interleaved_.c || !!n != interleaved_.n || !!t != interleaved_.t) return false;
  const InterleavedFormat* f = nullptr;
  uint32_t format = 0;
  for (uint32_t i = 0; i < std::size(kInterleaved); ++i) {
    const InterleavedFormat& k = kInterleaved[i];
    if (k.v != v->size || v->type != 0x1406 || (k.t != 0) != !!t || (k.c != 0) != !!c || k.n != !!n) continue;
    if (t && (t->size != k.t || t->type != 0x1406)) continue;
    if (c && (c->size != k.c || c->type != k.ctype)) continue;
    if (n && n->type != 0x1406) continue;
    f = &k, format = kGlV2f + i;
    break;
  }
  if (!f) return false;
  for (const PendingArray* a : {v, c, n, t})
    if (a && a->stride != v->stride) return false;
  PendingArray il;
  il.slot = static_cast<int>(ClientArraySlot::Interleaved);
  il.size = format;
  il.type = 0;
  il.stride = v->stride;
  il.element_bytes = f->bytes;
  // The blobs are copies of one memory from different first bytes: where
  // they overlap they hold the same bytes (else they are not one array).
  bool same_memory = true;
  auto put = [&](const PendingArray* a, uint32_t offset) {
    if (!a) return;
    size_t placed = il.bytes.size();
    if (offset < placed) {
      size_t overlap = std::min(placed - offset, a->bytes.size());
      same_memory = same_memory && std::memcmp(il.bytes.data() + offset, a->bytes.data(), overlap) == 0;
    }
    if (placed < offset + a->bytes.size()) il.bytes.resize(offset + a->bytes.size());
    std::memcpy(il.bytes.data() + offset, a->bytes.data(), a->bytes.size());
  };
  put(t, 0), put(c, f->pc), put(n, f->pn), put(v, f->pv);
  if (!same_memory) return false;
  std::vector<PendingArray> rest;
  rest.push_back(std::move(il));
  for (PendingArray& a : arrays_)
    if (&a != v && &a != c && &a != n && &a != t) rest.push_back(std::move(a));
  arrays_ = std::move(rest);
  return true;
}

// The held arrays as client array records of the elements `draw` reads (as
// the capture shim records them: first = the lowest index); all of each
// when the range is not known.
void Converter::emit_client_arrays(const Call* draw) {
  if (arrays_.empty()) return;
  interleaved_arrays();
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
  if (name == "memcpy") {
    mapped_write(c);
    return;
  }
  const api::Function* fn = api::find_function(name);
  if (fn && (name == "glEnableClientState" || name == "glDisableClientState")) {
    // Made up for a glInterleavedArrays of client memory (apitrace does not
    // record that call): the arrays it enables and disables, the vertex
    // array's last. Real calls here; the draws' arrays become one
    // interleaved record (interleaved_arrays()).
    bool on = name == "glEnableClientState";
    uint64_t cap = c.args.empty() ? 0 : c.args[0].as_uint();
    if (cap == 0x8078) interleaved_.t = on;  // GL_TEXTURE_COORD_ARRAY
    if (cap == 0x8076) interleaved_.c = on;  // GL_COLOR_ARRAY
    if (cap == 0x8075) interleaved_.n = on;  // GL_NORMAL_ARRAY
    if (cap == 0x8074) {                     // GL_VERTEX_ARRAY
      interleaved_.active = on;
      interleaved_.unit = client_unit_;
    }
    emit_pending_make_current();
    real_call(c, *fn, name);
    return;
  }
  tally(fake_skipped_, name, c.number);
}

Mapping* Converter::find_mapping(uint64_t target) {
  for (Mapping& m : mappings_)
    if (m.ctx == current_ctx_ && m.target == target) return &m;
  return nullptr;
}

// apitrace's memcpy(dest, src, n): the bytes a program left in a mapped
// buffer, recorded before the glUnmapBuffer (the whole range mapped) or the
// glFlushMappedBufferRange (the range flushed) that makes them the buffer's.
void Converter::mapped_write(const Call& c) {
  constexpr uint64_t kMaxRange = uint64_t{1} << 40;  // a range of a mapping of unknown length
  uint64_t dest = c.args.size() > 0 ? c.args[0].as_uint() : 0;
  const Value* src = c.args.size() > 1 ? &c.args[1] : nullptr;
  if (!src || src->type != Value::Type::Blob) {
    tally(mapped_writes_, "a memcpy without its bytes", c.number);
    return;
  }
  uint64_t n = std::min<uint64_t>(c.args.size() > 2 ? c.args[2].as_uint() : 0, src->bytes.size());
  Mapping* found = nullptr;
  for (Mapping& m : mappings_) {
    if (!m.writes || dest < m.pointer) continue;
    uint64_t off = dest - m.pointer, limit = m.length ? m.length : kMaxRange;
    if (off > limit || n > limit - off) continue;
    if (!found || m.ctx == current_ctx_) found = &m;
  }
  if (!found) {
    tally(mapped_writes_, "a memcpy to an address no mapping for writing covers", c.number);
    return;
  }
  found->pieces.emplace_back(dest - found->pointer, src->bytes.substr(0, n));
}

// Buffer bindings, sizes and mappings; the bytes written through a mapping
// as the capture records them: output 1 of glUnmapBuffer (the mapped range
// from its start), output 3 of glFlushMappedBufferRange (the flushed bytes).
void Converter::mapping_events(const Call& c, const std::string& name) {
  auto arg = [&](size_t i) -> uint64_t { return i < c.args.size() ? c.args[i].as_uint() : 0; };
  std::string base =
      name.size() > 3 && name.compare(name.size() - 3, 3, "ARB") == 0 ? name.substr(0, name.size() - 3) : name;
  if (base == "glBindBuffer") {
    bound_buffers_[{current_ctx_, arg(0)}] = arg(1);
  } else if (base == "glBufferData") {
    auto it = bound_buffers_.find({current_ctx_, arg(0)});
    if (it != bound_buffers_.end() && it->second) buffer_sizes_[it->second] = arg(1);
  } else if (base == "glMapBuffer" || base == "glMapBufferRange") {
    uint64_t pointer = c.has_ret ? c.ret.as_uint() : 0;
    if (!pointer) return;
    Mapping m;
    m.ctx = current_ctx_, m.target = arg(0), m.pointer = pointer;
    if (base == "glMapBuffer") {
      m.writes = arg(1) != 0x88B8;  // GL_READ_ONLY
      auto it = bound_buffers_.find({current_ctx_, arg(0)});
      if (it != bound_buffers_.end()) {
        auto size = buffer_sizes_.find(it->second);
        if (size != buffer_sizes_.end()) m.length = size->second;
      }
    } else {
      m.length = arg(2);
      m.writes = (arg(3) & 0x2) != 0;           // GL_MAP_WRITE_BIT
      m.flush_explicit = (arg(3) & 0x10) != 0;  // GL_MAP_FLUSH_EXPLICIT_BIT
    }
    if (Mapping* old = find_mapping(m.target)) *old = std::move(m);
    else mappings_.push_back(std::move(m));
  } else if (name == "glFlushMappedBufferRange") {
    Mapping* m = find_mapping(arg(0));
    if (!m || !m->writes || !m->flush_explicit) return;
    uint64_t off = arg(1), len = arg(2);
    if (m->length && (off > m->length || len > m->length - off)) return;  // a GL error: nothing flushed
    if (len && m->covered(off, len) == len) {
      std::string b = m->bytes(off, len);
      w_.output(3, b.data(), b.size());
    } else if (len) {
      tally(mapped_writes_, "glFlushMappedBufferRange ranges with no memcpy of their bytes", c.number);
    }
    // apitrace writes the flushed bytes just before each flush: the next flush has its own.
    m->pieces.clear();
  } else if (base == "glUnmapBuffer") {
    Mapping* m = find_mapping(arg(0));
    if (!m) return;
    if (m->writes && !m->flush_explicit) {
      uint64_t len = m->length;
      if (!len)
        for (const auto& [o, b] : m->pieces) len = std::max<uint64_t>(len, o + b.size());
      uint64_t have = m->covered(0, len);
      if (have) {
        std::string b = m->bytes(0, have);
        w_.output(1, b.data(), b.size());
      }
      if (have < len)
        tally(mapped_writes_, "glUnmapBuffer of a mapping whose bytes apitrace did not all record", c.number);
    }
    mappings_.erase(mappings_.begin() + (m - mappings_.data()));
  }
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
    trace::FramebufferConfig config = last_requested_;
    if (name == "eglCreateContext") {
      auto it = egl_configs_.find(arg(1));
      config = it != egl_configs_.end() ? it->second : trace::FramebufferConfig{};
    }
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

// The config of each EGLConfig handle: what eglChooseConfig gives the
// request on Mesa (egl_choose, the handles in the order it returned them),
// then what eglGetConfigAttrib said of it.
void Converter::egl_events(const Call& c, const std::string& name) {
  auto arg = [&](size_t i) -> const Value& {
    static const Value kNull;
    return i < c.args.size() ? c.args[i] : kNull;
  };
  uint64_t ret = c.has_ret ? c.ret.as_uint() : 0;
  if (name == "eglGetDisplay") {
    if (ret) egl_x11_[ret] = true;
  } else if (name == "eglGetPlatformDisplay" || name == "eglGetPlatformDisplayEXT") {
    if (ret) egl_x11_[ret] = arg(0).as_uint() == kEglPlatformX11 || arg(0).as_uint() == kEglPlatformXcb;
  } else if (name == "eglChooseConfig") {
    if (!ret) return;
    auto display = egl_x11_.find(arg(0).as_uint());
    std::vector<EglConfig> chosen = egl_choose(arg(1), display == egl_x11_.end() || display->second);
    const Value& out = arg(2);
    if (out.type == Value::Type::Array) {
      for (size_t i = 0; i < out.elems.size() && i < chosen.size(); ++i)
        egl_configs_[out.elems[i].as_uint()] = chosen[i].fb;
    } else if (out.type == Value::Type::Opaque && !chosen.empty()) {
      egl_configs_[out.u] = chosen[0].fb;
    }
  } else if (name == "eglGetConfigAttrib") {
    const Value& v = arg(3);
    if (!ret || v.is_null()) return;
    auto it = egl_configs_.find(arg(1).as_uint());
    if (it == egl_configs_.end()) return;  // a config the trace did not choose: not known whole
    int64_t a = arg(2).as_int();
    uint32_t value = static_cast<uint32_t>(v.as_uint());
    trace::FramebufferConfig& fb = it->second;
    if (a == kEglRedSize) fb.red = value;
    else if (a == kEglGreenSize) fb.green = value;
    else if (a == kEglBlueSize) fb.blue = value;
    else if (a == kEglAlphaSize) fb.alpha = value;
    else if (a == kEglDepthSize) fb.depth = value;
    else if (a == kEglStencilSize) fb.stencil = value;
    else if (a == kEglSamples) fb.samples = value;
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
    mapped_write(c);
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
  // The program's own array calls end glInterleavedArrays' arrays: the
  // capture records the separate arrays after them.
  if ((name.find("Pointer") != std::string::npos && name.rfind("glGet", 0) != 0) ||
      name.find("ClientState") != std::string::npos || name == "glInterleavedArrays" || name == "glPopClientAttrib")
    interleaved_.active = false;
  real_call(c, *fn, name);
}

void Converter::real_call(const Call& c, const api::Function& fn, const std::string& name) {
  auto [it, added] = threads_.emplace(c.thread, static_cast<uint32_t>(threads_.size()));
  if (it->second != last_thread_) {
    last_thread_ = it->second;
    w_.thread(last_thread_);
  }
  emit_client_arrays(&c);
  encode_call(c, fn);
  if (name.rfind("egl", 0) == 0) egl_events(c, name);
  events_after(c, name);
  mapping_events(c, name);
}

void Converter::finish() {
  emit_pending_make_current();
  emit_client_arrays(nullptr);
  for (auto& [name, t] : unknown_)
    r_.not_imported.push_back(printable(name) + ": " + std::to_string(t.count) +
                              " calls left out (not in gltape's API model), first at call " + std::to_string(t.first));
  for (auto& [name, t] : mapped_writes_)
    r_.not_imported.push_back("mapped-buffer writes: " + name + ": " + std::to_string(t.count) + ", first at call " +
                              std::to_string(t.first));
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
