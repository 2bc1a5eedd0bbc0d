// What the generated thunks (replay_dispatch.cpp, from gen/gen_dispatch.py) and
// the hand-written special cases (special_calls.cpp) see of the replayer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <cstring>
#include <vector>

#include "gltape/api_model.h"
#include "gltape/gl_sizes.h"
#include "gltape/backend.h"
#include "gltape/trace_reader.h"

namespace gltape::replay {

inline constexpr size_t kFnCount = static_cast<size_t>(api::Fn::Count);

// Program: GL 2.0's shaders and programs (one name space in GL).
// AsmProgram: ARB_vertex_program/ARB_fragment_program objects (glGenProgramsARB),
// apart from GLSL's programs and shaders.
enum class NameSpace : uint8_t {
  Texture,
  List,
  Buffer,
  Query,
  Framebuffer,
  Renderbuffer,
  Program,
  Sampler,
  AsmProgram,
  Count
};
const char* namespace_name(NameSpace ns);

// Trace name -> backend name. Names never generated through the trace map to
// themselves (GL 1.x lets a program bind any unused texture or list name).
class NameMap {
 public:
  uint32_t get(uint32_t t) const {
    if (t < dense_.size()) {
      uint32_t b = dense_[t];
      return b ? b : t;
    }
    if (sparse_.empty()) return t;
    auto it = sparse_.find(t);
    return it == sparse_.end() ? t : it->second;
  }
  void set(uint32_t t, uint32_t b);
  void erase(uint32_t t);

 private:
  static constexpr uint32_t kDenseLimit = 1u << 20;
  std::vector<uint32_t> dense_;
  std::unordered_map<uint32_t, uint32_t> sparse_;
};

// Objects shared by contexts that share lists (one per share root).
struct ShareGroup {
  NameMap maps[static_cast<size_t>(NameSpace::Count)];
  // Uniform locations: (trace program << 32 | trace location) -> the
  // backend's location, from glGetUniformLocation; unlisted ones map to
  // themselves. Generic attribute indices: trace -> backend, from
  // glGetAttribLocation (glBindAttribLocation's are the same on both sides).
  std::unordered_map<uint64_t, int32_t> uniforms;
  std::unordered_map<uint32_t, uint32_t> attribs;
};

class Dispatch;
using Thunk = void (*)(Dispatch&, const trace::Call&);

enum class ThunkKind : uint8_t {
  Generic,      // generated
  Special,      // hand-written (special_calls.cpp)
  Query,        // no effect on rendering (glGet*, glIs*): dispatched only by --verify, which compares the answers
  Skip,         // no effect on rendering, nothing to compare (glGetString): not dispatched
  NotGL,        // GLX/EGL: replaced by the Context/MakeCurrent/FrameEnd records
  Unsupported,  // the generator could not unpack it: reported
};

struct ThunkEntry {
  Thunk fn;
  ThunkKind kind;
};

extern const ThunkEntry kThunkTable[];
extern const size_t kThunkCount;

// Hooks of the replayer that the thunks call (implemented in replayer.cpp).
class DispatchHooks {
 public:
  virtual ~DispatchHooks() = default;
  virtual void unrecorded(const trace::Call& c, uint32_t param) = 0;
  virtual void report(const trace::Call& c, const char* what) = 0;
  virtual void read_pixels(const trace::Call& c) = 0;
  // glGetTexImage of a level of width x height texels (one image): dispatched
  // and its texels compared with the recorded ones; false when its format
  // and type are not compared (the caller dispatches it).
  virtual bool get_tex_image(const trace::Call& c, int width, int height) = 0;
  virtual void feedback_buffer(const trace::Call& c, bool select) = 0;
  // glArrayElement between glBegin and glEnd with client arrays recorded for
  // it: replayed as the immediate-mode calls it stands for (array_element.h);
  // false when no client array was recorded (the caller calls glArrayElement).
  virtual bool array_element_in_begin(const trace::Call& c) = 0;
};

// Largest output buffer (or name array) one call may ask the replay for: a
// count in a hostile trace cannot make it allocate without bound.
constexpr size_t kMaxCallBytes = size_t(256) << 20;
// Drawable width/height and number of contexts a replay accepts.
constexpr uint32_t kMaxDrawable = 16384;
constexpr size_t kMaxContexts = 64;
struct LimitExceeded {
  std::string what;
};

// Per-call state of the dispatch; the Replayer fills procs and thunks per context.
class Dispatch {
 public:
  ProcAddress procs[kFnCount] = {};
  Thunk thunks[kFnCount] = {};
  ShareGroup* names = nullptr;
  DispatchHooks* hooks = nullptr;
  Backend* backend = nullptr;
  uint32_t default_framebuffer = 0;

  // State the special cases track.
  uint32_t list_base = 0;                   // the trace's glListBase
  uint32_t client_active_texture = 0x84C0;  // GL_TEXTURE0
  int begin_depth = 0;                      // inside glBegin/glEnd
  bool compiling_list = false;              // between glNewList and glEndList
  uint32_t current_program = 0;             // the trace's glUseProgram (uniform locations map through it)
  // The GL error the GL spec requires of the call being replayed in the state
  // the replay tracks (glEnd outside glBegin: GL_INVALID_OPERATION), else 0.
  unsigned expected_error = 0;

  // Buffers the replay has mapped (glMapBuffer, glMapBufferRange), by
  // target: where the recorded writes of the mapping go (the range's offset
  // in the buffer, the backend's pointer to its first byte and its length).
  struct BufferMapping {
    uint32_t target;
    int64_t offset;
    uint8_t* pointer;
    int64_t length;
  };
  std::vector<BufferMapping> mappings;
  BufferMapping* mapping(uint32_t target) {
    for (BufferMapping& m : mappings)
      if (m.target == target) return &m;
    return nullptr;
  }

  // Pending glGen* outputs: the Output record of the call names the trace's names.
  struct PendingGen {
    NameSpace ns;
    uint32_t param;
    const uint32_t* backend_names;
    size_t n;
  };
  PendingGen pending_gen{};
  bool has_pending_gen = false;
  // What the last dispatched call returned (integral returns only; --verify).
  int64_t returned = 0;

  // --- helpers of the generated code ---
  static size_t count(int64_t n) { return n > 0 ? static_cast<size_t>(n) : 0; }
  // Input array of a call. Inline data sits at any byte offset of the
  // decoded chunk; GL reads it as floats, doubles or ints, so misaligned
  // data is copied to aligned scratch first (valid until 16 more copies).
  const void* in(const trace::Value& v) {
    switch (v.tag) {
      case trace::Value::Tag::Data:
        if (reinterpret_cast<uintptr_t>(v.data) % alignof(double) != 0 && v.size > 0) {
          std::vector<uint64_t>& buf = in_[in_next_++ % kInScratch];
          buf.resize((v.size + 7) / 8);
          std::memcpy(buf.data(), v.data, v.size);
          return buf.data();
        }
        return v.data;
      case trace::Value::Tag::String: return v.data;
      case trace::Value::Tag::Address: return reinterpret_cast<const void*>(static_cast<uintptr_t>(v.u));
      default: return nullptr;
    }
  }
  // Scratch memory for output parameters (at least `bytes`, zeroed, 64 KiB minimum).
  void* out(uint32_t param, size_t bytes);
  // What the last call wrote to output parameter `param` (out() memory), and its size.
  const uint8_t* out_data(uint32_t param, size_t* bytes) const {
    const auto& v = out_[param < kMaxOutParams ? param : 0];
    *bytes = v.size() * 8;
    return reinterpret_cast<const uint8_t*>(v.data());
  }
  uint32_t name(NameSpace ns, uint64_t t) const {
    if (t == 0) return ns == NameSpace::Framebuffer ? default_framebuffer : 0;
    return names->maps[static_cast<size_t>(ns)].get(static_cast<uint32_t>(t));
  }
  const uint32_t* map_names(NameSpace ns, const trace::Value& v, size_t n);
  // A uniform location of the trace's `program` (0: the current one), as the backend knows it.
  int32_t uniform_location(uint64_t program, int64_t location) const {
    if (location < 0) return static_cast<int32_t>(location);
    const uint64_t p = program ? program : current_program;
    auto it = names->uniforms.find(p << 32 | static_cast<uint32_t>(location));
    return it == names->uniforms.end() ? static_cast<int32_t>(location) : it->second;
  }
  uint32_t attrib_index(uint64_t index) const {
    auto it = names->attribs.find(static_cast<uint32_t>(index));
    return it == names->attribs.end() ? static_cast<uint32_t>(index) : it->second;
  }
  void deleted(NameSpace ns, const trace::Value& v, size_t n);
  void generated(NameSpace ns, uint32_t param, const uint32_t* backend_names, size_t n) {
    pending_gen = {ns, param, backend_names, n};
    has_pending_gen = true;
  }
  void unrecorded(const trace::Call& c, uint32_t param) { hooks->unrecorded(c, param); }
  // Whether recorded indices hold `count` indices of `type` (an address,
  // an offset into a buffer, is checked by the implementation).
  static bool indices_fit(const trace::Value& v, size_t count, unsigned type) {
    if (v.tag != trace::Value::Tag::Data) return true;
    const size_t isz = type == 0x1401 ? 1 : (type == 0x1403 ? 2 : 4);  // GL_UNSIGNED_BYTE / _SHORT / _INT
    return count <= v.size / isz;
  }
  // The backend's unpack pixel store (for the size of pixel data).
  glsizes::PixelStore unpack() const;
  // Whether a buffer object is bound where `binding` (a GL_*_BUFFER_BINDING) says.
  bool buffer_bound(unsigned binding) const;

 private:
  static constexpr size_t kMaxOutParams = trace::kMaxParams;
  std::vector<uint64_t> out_[kMaxOutParams];
  static constexpr unsigned kInScratch = 16;
  std::vector<uint64_t> in_[kInScratch];
  unsigned in_next_ = 0;
  std::vector<uint32_t> mapped_;
};

// Hand-written thunks, named special_<function> (the generator refers to them).
#define GLTAPE_SPECIAL(name) void special_##name(Dispatch& d, const trace::Call& c);
GLTAPE_SPECIAL(glGenLists)
GLTAPE_SPECIAL(glDeleteLists)
GLTAPE_SPECIAL(glCallLists)
GLTAPE_SPECIAL(glListBase)
GLTAPE_SPECIAL(glNewList)
GLTAPE_SPECIAL(glEndList)
GLTAPE_SPECIAL(glReadPixels)
GLTAPE_SPECIAL(glDrawBuffer)
GLTAPE_SPECIAL(glReadBuffer)
GLTAPE_SPECIAL(glFeedbackBuffer)
GLTAPE_SPECIAL(glSelectBuffer)
GLTAPE_SPECIAL(glMultiDrawElements)
GLTAPE_SPECIAL(glMultiDrawElementsEXT)
GLTAPE_SPECIAL(glClientActiveTexture)
GLTAPE_SPECIAL(glClientActiveTextureARB)
GLTAPE_SPECIAL(glMultiModeDrawArraysIBM)
GLTAPE_SPECIAL(glMultiModeDrawElementsIBM)
GLTAPE_SPECIAL(glBegin)
GLTAPE_SPECIAL(glArrayElement)
GLTAPE_SPECIAL(glArrayElementEXT)
GLTAPE_SPECIAL(glEnd)
GLTAPE_SPECIAL(glMapBuffer)
GLTAPE_SPECIAL(glMapBufferARB)
GLTAPE_SPECIAL(glMapBufferRange)
GLTAPE_SPECIAL(glFlushMappedBufferRange)
GLTAPE_SPECIAL(glGetTexImage)
GLTAPE_SPECIAL(glShaderSource)
GLTAPE_SPECIAL(glUseProgram)
GLTAPE_SPECIAL(glGetUniformLocation)
GLTAPE_SPECIAL(glGetAttribLocation)
#undef GLTAPE_SPECIAL

}  // namespace gltape::replay
