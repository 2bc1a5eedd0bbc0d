// Scanning a trace for the rounding steps of each frame's draws
// (include/gltape/conformance/frame_operations.h).
#include "gltape/conformance/frame_operations.h"

#include <map>
#include <string_view>

#include "gltape/trace_reader.h"

namespace gltape::conformance {

namespace {

constexpr uint32_t kBlend = 0x0BE2, kFog = 0x0B60, kTexture1D = 0x0DE0, kTexture2D = 0x0DE1, kTexture3D = 0x806F,
                   kTextureCube = 0x8513, kTextureRect = 0x84F5, kTexture0 = 0x84C0, kCompile = 0x1300;
constexpr size_t kUnits = 32;
constexpr int kMaxListDepth = 64;  // GL_MAX_LIST_NESTING is at least 64

uint32_t target_bit(uint64_t cap) {
  switch (cap) {
    case kTexture1D: return 1;
    case kTexture2D: return 2;
    case kTexture3D: return 4;
    case kTextureCube: return 8;
    case kTextureRect: return 16;
    default: return 0;
  }
}

bool is_draw(std::string_view n) {
  return n == "glBegin" || n.starts_with("glDraw") || n.starts_with("glMultiDraw") || n.starts_with("glRect") ||
         n == "glBitmap" || n == "glCopyPixels" || n.starts_with("glEvalMesh") || n.starts_with("glEvalPoint");
}

// What a call does to the tracked state, kept for display lists.
struct Event {
  enum Kind : uint8_t { Enable, Disable, ActiveTexture, UseProgram, Draw, CallList, Push, Pop } kind;
  uint64_t value = 0;
};

struct State {
  bool blend = false, fog = false, program = false;
  uint32_t units[kUnits] = {};
  uint32_t active = 0;
};

struct Tracker {
  State s;
  std::vector<State> stack;
  uint32_t frame_mask = 0;

  void draw() {
    if (s.blend) frame_mask |= kOpBlend;
    if (s.fog) frame_mask |= kOpFog;
    if (s.program) frame_mask |= kOpProgram;
    for (uint32_t u : s.units)
      if (u) {
        frame_mask |= kOpTexture;
        break;
      }
  }
  void set(uint64_t cap, bool on) {
    if (cap == kBlend) s.blend = on;
    else if (cap == kFog) s.fog = on;
    else if (uint32_t bit = target_bit(cap)) {
      uint32_t& u = s.units[s.active % kUnits];
      u = on ? (u | bit) : (u & ~bit);
    }
  }
};

class Scanner {
 public:
  std::map<uint64_t, Tracker> contexts;
  std::map<uint64_t, std::vector<Event>> lists;
  uint64_t current = 0;
  uint64_t list_base = 0;
  // The list being compiled (GL_COMPILE: not executed; GL_COMPILE_AND_EXECUTE: both).
  bool compiling = false, executing_too = false;
  uint64_t compiling_list = 0;

  Tracker& t() { return contexts[current]; }

  void apply(const Event& e, int depth) {
    Tracker& tr = t();
    switch (e.kind) {
      case Event::Enable: tr.set(e.value, true); break;
      case Event::Disable: tr.set(e.value, false); break;
      case Event::ActiveTexture: tr.s.active = static_cast<uint32_t>(e.value); break;
      case Event::UseProgram: tr.s.program = e.value != 0; break;
      case Event::Draw: tr.draw(); break;
      case Event::Push: tr.stack.push_back(tr.s); break;
      case Event::Pop:
        if (!tr.stack.empty()) {
          uint32_t active = tr.s.active;
          bool program = tr.s.program;  // GL_CURRENT_PROGRAM is not attribute state
          tr.s = tr.stack.back();
          tr.s.active = active;
          tr.s.program = program;
          tr.stack.pop_back();
        }
        break;
      case Event::CallList: call_list(e.value, depth + 1); break;
    }
  }
  void call_list(uint64_t id, int depth) {
    if (depth > kMaxListDepth) return;
    auto it = lists.find(id);
    if (it == lists.end()) return;
    for (const Event& e : it->second) apply(e, depth);
  }
  void event(const Event& e) {
    if (compiling) {
      lists[compiling_list].push_back(e);
      if (!executing_too) return;
    }
    apply(e, 0);
  }

  void call(const trace::Call& c) {
    std::string_view n = c.fn->name;
    auto arg = [&](uint32_t i) { return i < c.nargs && c.args[i].tag == trace::Value::Tag::Scalar ? c.args[i].u : 0; };
    if (n == "glNewList") {
      compiling = true;
      compiling_list = arg(0);
      executing_too = arg(1) != kCompile;
      lists[compiling_list].clear();
    } else if (n == "glEndList") {
      compiling = false;
    } else if (n == "glEnable") {
      event({Event::Enable, arg(0)});
    } else if (n == "glDisable") {
      event({Event::Disable, arg(0)});
    } else if (n == "glActiveTexture" || n == "glActiveTextureARB") {
      event({Event::ActiveTexture, arg(0) >= kTexture0 ? arg(0) - kTexture0 : 0});
    } else if (n == "glUseProgram" || n == "glUseProgramObjectARB") {
      event({Event::UseProgram, arg(0)});
    } else if (n == "glPushAttrib") {
      event({Event::Push, 0});
    } else if (n == "glPopAttrib") {
      event({Event::Pop, 0});
    } else if (n == "glCallList") {
      event({Event::CallList, arg(0)});
    } else if (n == "glListBase") {
      list_base = arg(0);  // (a display list can hold it too: not followed)
    } else if (n == "glCallLists") {
      call_lists(c);
    } else if (is_draw(n)) {
      event({Event::Draw, 0});
    }
  }

  void call_lists(const trace::Call& c) {
    if (c.nargs < 3 || c.args[2].tag != trace::Value::Tag::Data) {
      t().frame_mask |= kOpTexture | kOpBlend | kOpFog;  // lists not recorded: assume the worst
      return;
    }
    const uint8_t* d = c.args[2].data;
    size_t size = c.args[2].size;
    uint64_t count = c.args[0].u, type = c.args[1].u;
    size_t width = type == 0x1400 || type == 0x1401   ? 1
                   : type == 0x1402 || type == 0x1403 ? 2
                   : type == 0x1404 || type == 0x1405 ? 4
                                                      : 0;
    if (width == 0) {
      t().frame_mask |= kOpTexture | kOpBlend | kOpFog;
      return;
    }
    for (uint64_t i = 0; i < count && (i + 1) * width <= size; ++i) {
      uint64_t v = 0;
      for (size_t b = 0; b < width; ++b) v |= static_cast<uint64_t>(d[i * width + b]) << (8 * b);
      if (type == 0x1400) v = static_cast<uint64_t>(static_cast<int64_t>(static_cast<int8_t>(v)));
      else if (type == 0x1402) v = static_cast<uint64_t>(static_cast<int64_t>(static_cast<int16_t>(v)));
      else if (type == 0x1404) v = static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(v)));
      event({Event::CallList, list_base + v});
    }
  }
};

}  // namespace

bool scan_frame_operations(const std::string& path, std::vector<FrameOperations>* out, std::string* error) {
  out->clear();
  trace::TraceReader reader;
  if (!reader.open(path)) {
    *error = reader.error();
    return false;
  }
  Scanner sc;
  uint32_t pending = 0;  // operations of the frame in progress, over all contexts
  trace::Record rec;
  while (reader.next(rec)) {
    switch (rec.type) {
      case trace::RecordType::Call:
        if (rec.call.fn) sc.call(rec.call);
        break;
      case trace::RecordType::MakeCurrent:
        pending |= sc.t().frame_mask;
        sc.t().frame_mask = 0;
        sc.current = rec.ctx;
        break;
      case trace::RecordType::FrameEnd:
        pending |= sc.t().frame_mask;
        sc.t().frame_mask = 0;
        out->push_back(FrameOperations{pending});
        pending = 0;
        break;
      default: break;
    }
  }
  if (!reader.ok()) *error = reader.error();
  return true;
}

FrameOperations frame_operations_at(const std::vector<FrameOperations>& ops, uint64_t frame) {
  if (frame < ops.size()) return ops[frame];
  return FrameOperations{kOpTexture | kOpBlend | kOpFog | kOpProgram};
}

}  // namespace gltape::conformance
