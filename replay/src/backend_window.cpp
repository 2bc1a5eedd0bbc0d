// window: an on-screen GLFW window per trace context (for a person watching
// a replay; works under Xvfb). libglfw.so.3 is loaded at run time so gltape
// runs without it; GL entry points come from glfwGetProcAddress (GLFW's own
// handle on the system libGL). Real front and back buffers: the trace's
// GL_FRONT/GL_BACK pass through and a frame end swaps the window.
#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <dlfcn.h>

#include <chrono>
#include <thread>
#include <unordered_map>

#include "backends.h"
#include "gl_readback.h"

namespace gltape::replay {
namespace {

class WindowBackend final : public Backend {
 public:
  ~WindowBackend() override {
    if (!initialized_) return;
    make_context_current_(nullptr);
    for (auto& [id, c] : contexts_) destroy_window_(c.window);
    terminate_();
  }

  bool init(std::string* err) {
    lib_ = dlopen("libglfw.so.3", RTLD_NOW | RTLD_LOCAL);
    if (!lib_) {
      *err = std::string("window backend: cannot load libglfw.so.3 (Debian package libglfw3): ") + dlerror();
      return false;
    }
    bool ok = sym(&init_, "glfwInit") && sym(&terminate_, "glfwTerminate") && sym(&window_hint_, "glfwWindowHint") &&
              sym(&default_hints_, "glfwDefaultWindowHints") && sym(&create_window_, "glfwCreateWindow") &&
              sym(&destroy_window_, "glfwDestroyWindow") && sym(&make_context_current_, "glfwMakeContextCurrent") &&
              sym(&get_proc_, "glfwGetProcAddress") && sym(&swap_buffers_, "glfwSwapBuffers") &&
              sym(&swap_interval_, "glfwSwapInterval") && sym(&set_window_size_, "glfwSetWindowSize") &&
              sym(&get_framebuffer_size_, "glfwGetFramebufferSize") && sym(&poll_events_, "glfwPollEvents") &&
              sym(&show_window_, "glfwShowWindow") && sym(&get_error_, "glfwGetError");
    if (!ok) {
      *err = "window backend: libglfw.so.3 lacks GLFW 3.3 entry points";
      return false;
    }
    if (!init_()) {
      const char* d = nullptr;
      get_error_(&d);
      *err = std::string("window backend: glfwInit failed (no display? run under xvfb-run): ") + (d ? d : "");
      return false;
    }
    initialized_ = true;
    return true;
  }

  const char* name() const override { return "window"; }
  std::string description() const override { return with_options(description_.empty() ? "window" : description_); }

  bool create_context(uint64_t id, uint64_t share, const trace::FramebufferConfig& cfg, std::string* err) override {
    GLFWwindow* share_win = nullptr;
    if (share) {
      auto it = contexts_.find(share);
      if (it != contexts_.end()) share_win = it->second.window;
    }
    default_hints_();
    window_hint_(GLFW_VISIBLE, GLFW_FALSE);
    window_hint_(GLFW_RESIZABLE, GLFW_FALSE);
    window_hint_(GLFW_FOCUS_ON_SHOW, GLFW_FALSE);
    window_hint_(GLFW_CLIENT_API, GLFW_OPENGL_API);
    window_hint_(GLFW_RED_BITS, static_cast<int>(cfg.red ? cfg.red : 8));
    window_hint_(GLFW_GREEN_BITS, static_cast<int>(cfg.green ? cfg.green : 8));
    window_hint_(GLFW_BLUE_BITS, static_cast<int>(cfg.blue ? cfg.blue : 8));
    window_hint_(GLFW_ALPHA_BITS, static_cast<int>(cfg.alpha));
    window_hint_(GLFW_DEPTH_BITS, static_cast<int>(cfg.depth));
    window_hint_(GLFW_STENCIL_BITS, static_cast<int>(cfg.stencil));
    window_hint_(GLFW_ACCUM_RED_BITS, static_cast<int>(cfg.accum_red));
    window_hint_(GLFW_ACCUM_GREEN_BITS, static_cast<int>(cfg.accum_green));
    window_hint_(GLFW_ACCUM_BLUE_BITS, static_cast<int>(cfg.accum_blue));
    window_hint_(GLFW_ACCUM_ALPHA_BITS, static_cast<int>(cfg.accum_alpha));
    window_hint_(GLFW_DOUBLEBUFFER, cfg.double_buffered ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* w = create_window_(64, 64, "gltape replay", nullptr, share_win);
    if (!w) {
      const char* d = nullptr;
      get_error_(&d);
      *err = std::string("window backend: glfwCreateWindow failed: ") + (d ? d : "");
      return false;
    }
    Ctx& x = contexts_[id];
    x.window = w;
    x.double_buffered = cfg.double_buffered;
    x.depth = cfg.depth > 0;
    x.stencil = cfg.stencil > 0;
    return true;
  }

  void destroy_context(uint64_t id) override {
    auto it = contexts_.find(id);
    if (it == contexts_.end()) return;
    if (current_ == &it->second) {
      make_context_current_(nullptr);
      current_ = nullptr;
    }
    destroy_window_(it->second.window);
    contexts_.erase(it);
  }

  bool make_current(uint64_t id, uint32_t w, uint32_t h, std::string* err) override {
    if (id == 0) {
      make_context_current_(nullptr);
      current_ = nullptr;
      return true;
    }
    auto it = contexts_.find(id);
    if (it == contexts_.end()) {
      *err = "window backend: make-current of unknown context " + std::to_string(id);
      return false;
    }
    Ctx& x = it->second;
    if (w == 0) w = 1;
    if (h == 0) h = 1;
    bool first = !x.shown;
    if (first || x.width != w || x.height != h) {
      set_window_size_(x.window, static_cast<int>(w), static_cast<int>(h));
      if (first) show_window_(x.window);
      x.shown = true;
      // The window system applies the size asynchronously: wait (a little) for it.
      auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
      int fw = 0, fh = 0;
      do {
        poll_events_();
        get_framebuffer_size_(x.window, &fw, &fh);
        if (fw == static_cast<int>(w) && fh == static_cast<int>(h)) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      } while (std::chrono::steady_clock::now() < deadline);
      x.width = w;
      x.height = h;
    }
    make_context_current_(x.window);
    current_ = &x;
    if (!x.configured) {
      swap_interval_(0);
      if (!readback_ready_) {
        if (!readback_.init([](void* s, const char* n) { return static_cast<WindowBackend*>(s)->get_proc_address(n); },
                            this, err))
          return false;
        readback_ready_ = true;
        auto gs = reinterpret_cast<const GLubyte* (*)(GLenum)>(readback_.get_string);
        if (gs) {
          const char* r = reinterpret_cast<const char*>(gs(GL_RENDERER));
          const char* v = reinterpret_cast<const char*>(gs(GL_VERSION));
          description_ = std::string("window: ") + (r ? r : "?") + ", " + (v ? v : "?");
        }
      }
      // The viewport was set at the window's 64x64 creation size: as on a
      // window system, it starts as the drawable's size at the first make-current.
      reinterpret_cast<void (*)(GLint, GLint, GLsizei, GLsizei)>(readback_.viewport)(0, 0, static_cast<GLsizei>(w),
                                                                                     static_cast<GLsizei>(h));
      reinterpret_cast<void (*)(GLint, GLint, GLsizei, GLsizei)>(readback_.scissor)(0, 0, static_cast<GLsizei>(w),
                                                                                    static_cast<GLsizei>(h));
      x.configured = true;
    }
    return true;
  }

  void rebind() override {
    if (current_) make_context_current_(current_->window);
  }
  ProcAddress get_proc_address(const char* n) override { return get_proc_(n); }

  void swap_buffers() override {
    if (!current_) return;
    if (current_->double_buffered) {
      swap_buffers_(current_->window);
    } else if (readback_.finish) {
      reinterpret_cast<void (*)()>(readback_.finish)();
    }
    poll_events_();
  }

  bool read_buffers(Buffers* out, std::string* err) override {
    if (!current_) {
      *err = "window backend: no current context";
      return false;
    }
    return readback_.read(current_->width, current_->height, 0, current_->double_buffered ? GL_BACK : GL_FRONT,
                          current_->depth, current_->stencil, out, err);
  }

  BackendCaps caps() const override { return {true, true, false}; }  // GLFW resolves names in a context only

 private:
  template <typename Fp>
  bool sym(Fp* out, const char* n) {
    *out = reinterpret_cast<Fp>(dlsym(lib_, n));
    return *out != nullptr;
  }
  struct Ctx {
    GLFWwindow* window = nullptr;
    uint32_t width = 0, height = 0;
    bool shown = false, configured = false, double_buffered = true, depth = false, stencil = false;
  };
  void* lib_ = nullptr;
  bool initialized_ = false;
  int (*init_)() = nullptr;
  void (*terminate_)() = nullptr;
  void (*window_hint_)(int, int) = nullptr;
  void (*default_hints_)() = nullptr;
  GLFWwindow* (*create_window_)(int, int, const char*, GLFWmonitor*, GLFWwindow*) = nullptr;
  void (*destroy_window_)(GLFWwindow*) = nullptr;
  void (*make_context_current_)(GLFWwindow*) = nullptr;
  GLFWglproc (*get_proc_)(const char*) = nullptr;
  void (*swap_buffers_)(GLFWwindow*) = nullptr;
  void (*swap_interval_)(int) = nullptr;
  void (*set_window_size_)(GLFWwindow*, int, int) = nullptr;
  void (*get_framebuffer_size_)(GLFWwindow*, int*, int*) = nullptr;
  void (*poll_events_)() = nullptr;
  void (*show_window_)(GLFWwindow*) = nullptr;
  int (*get_error_)(const char**) = nullptr;
  std::unordered_map<uint64_t, Ctx> contexts_;
  Ctx* current_ = nullptr;
  GLReadback readback_;
  bool readback_ready_ = false;
  std::string description_;
};

}  // namespace

std::unique_ptr<Backend> make_window_backend(std::string* err) {
  auto b = std::make_unique<WindowBackend>();
  if (!b->init(err)) return nullptr;
  return b;
}

}  // namespace gltape::replay
