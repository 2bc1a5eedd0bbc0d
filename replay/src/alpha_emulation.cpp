#include "alpha_emulation.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>

namespace gltape::replay {
namespace {

thread_local AlphaLessEmulation* t_active = nullptr;

template <typename Fp>
Fp as(ProcAddress p) {
  return reinterpret_cast<Fp>(p);
}

bool is_window_color_attachment(uint32_t a) {
  switch (a) {
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK: return true;
    default: return false;
  }
}

}  // namespace

void AlphaLessEmulation::init(Resolve resolve, void* self, bool alpha_less) {
  alpha_less_ = alpha_less;
  auto get = [&](const char* n) { return resolve(self, n); };
  color_mask_ = get("glColorMask");
  bind_fb_ = get("glBindFramebuffer");
  bind_fb_ext_ = get("glBindFramebufferEXT");
  blit_fb_ = get("glBlitFramebuffer");
  blit_fb_ext_ = get("glBlitFramebufferEXT");
  push_attrib_ = get("glPushAttrib");
  pop_attrib_ = get("glPopAttrib");
  get_integerv_ = get("glGetIntegerv");
  get_floatv_ = get("glGetFloatv");
  get_doublev_ = get("glGetDoublev");
  get_booleanv_ = get("glGetBooleanv");
  get_fb_att_ = get("glGetFramebufferAttachmentParameteriv");
  get_fb_att_ext_ = get("glGetFramebufferAttachmentParameterivEXT");
  clear_color_ = get("glClearColor");
  clear_ = get("glClear");
  enable_ = get("glEnable");
  disable_ = get("glDisable");
  is_enabled_ = get("glIsEnabled");
  if (!color_mask_ || !get_booleanv_ || !get_integerv_ || !get_floatv_ || !clear_color_ || !clear_ || !enable_ ||
      !disable_ || !is_enabled_)
    alpha_less_ = false;  // not a GL 1.0 implementation: nothing to emulate with
}

void AlphaLessEmulation::make_active(AlphaLessEmulation* e) { t_active = e && e->alpha_less_ ? e : nullptr; }

ProcAddress AlphaLessEmulation::wrap(const char* name, ProcAddress real) const {
  if (!alpha_less_ || !real) return real;
  struct Entry {
    const char* name;
    ProcAddress wrapper;
  };
  static const Entry kWrappers[] = {
      {"glColorMask", reinterpret_cast<ProcAddress>(&color_mask)},
      {"glBindFramebuffer", reinterpret_cast<ProcAddress>(&bind_framebuffer)},
      {"glBindFramebufferEXT", reinterpret_cast<ProcAddress>(&bind_framebuffer_ext)},
      {"glBlitFramebuffer", reinterpret_cast<ProcAddress>(&blit_framebuffer)},
      {"glBlitFramebufferEXT", reinterpret_cast<ProcAddress>(&blit_framebuffer_ext)},
      {"glPushAttrib", reinterpret_cast<ProcAddress>(&push_attrib)},
      {"glPopAttrib", reinterpret_cast<ProcAddress>(&pop_attrib)},
      {"glGetIntegerv", reinterpret_cast<ProcAddress>(&get_integerv)},
      {"glGetFloatv", reinterpret_cast<ProcAddress>(&get_floatv)},
      {"glGetDoublev", reinterpret_cast<ProcAddress>(&get_doublev)},
      {"glGetBooleanv", reinterpret_cast<ProcAddress>(&get_booleanv)},
      {"glGetFramebufferAttachmentParameteriv", reinterpret_cast<ProcAddress>(&get_fb_attachment_parameteriv)},
      {"glGetFramebufferAttachmentParameterivEXT", reinterpret_cast<ProcAddress>(&get_fb_attachment_parameteriv_ext)},
  };
  for (const Entry& e : kWrappers)
    if (std::strcmp(e.name, name) == 0) return e.wrapper;
  return real;
}

void AlphaLessEmulation::apply_mask() {
  GLboolean m[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  as<void (*)(GLenum, GLboolean*)>(get_booleanv_)(GL_COLOR_WRITEMASK, m);
  as<void (*)(GLboolean, GLboolean, GLboolean, GLboolean)>(color_mask_)(
      m[0], m[1], m[2], window_bound() ? GL_FALSE : static_cast<GLboolean>(program_alpha_));
}

void AlphaLessEmulation::alpha_to_one() {
  if (!alpha_less_) return;
  GLfloat clear[4] = {0, 0, 0, 0};
  GLboolean mask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE};
  as<void (*)(GLenum, GLfloat*)>(get_floatv_)(GL_COLOR_CLEAR_VALUE, clear);
  as<void (*)(GLenum, GLboolean*)>(get_booleanv_)(GL_COLOR_WRITEMASK, mask);
  const bool scissor = as<GLboolean (*)(GLenum)>(is_enabled_)(GL_SCISSOR_TEST);
  GLint draw_fb = 0, draw_buffer = GL_FRONT;
  ProcAddress bind = bind_fb_ ? bind_fb_ : bind_fb_ext_;
  if (bind) as<void (*)(GLenum, GLint*)>(get_integerv_)(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
  if (draw_fb) as<void (*)(GLenum, GLuint)>(bind)(GL_DRAW_FRAMEBUFFER, 0);
  as<void (*)(GLenum, GLint*)>(get_integerv_)(GL_DRAW_BUFFER, &draw_buffer);
  if (scissor) as<void (*)(GLenum)>(disable_)(GL_SCISSOR_TEST);
  as<void (*)(GLboolean, GLboolean, GLboolean, GLboolean)>(color_mask_)(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  as<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>(clear_color_)(0, 0, 0, 1);
  // The one colour buffer of an off-screen drawable is whatever GL_DRAW_BUFFER
  // names (GL_NONE clears nothing: the program asked for no colour writes).
  if (draw_buffer != GL_NONE) as<void (*)(GLbitfield)>(clear_)(GL_COLOR_BUFFER_BIT);
  as<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>(clear_color_)(clear[0], clear[1], clear[2], clear[3]);
  as<void (*)(GLboolean, GLboolean, GLboolean, GLboolean)>(color_mask_)(mask[0], mask[1], mask[2], mask[3]);
  if (scissor) as<void (*)(GLenum)>(enable_)(GL_SCISSOR_TEST);
  if (draw_fb) as<void (*)(GLenum, GLuint)>(bind)(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
  draw_fb_ = static_cast<uint32_t>(draw_fb);
  apply_mask();
}

void AlphaLessEmulation::color_mask(uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  AlphaLessEmulation* e = t_active;
  if (!e) return;
  e->program_alpha_ = a != 0;
  as<void (*)(GLboolean, GLboolean, GLboolean, GLboolean)>(e->color_mask_)(
      r, g, b, e->window_bound() ? GL_FALSE : static_cast<GLboolean>(a));
}

static void bind_framebuffer_with(ProcAddress real, uint32_t target, uint32_t fb, uint32_t* draw, uint32_t* read) {
  as<void (*)(GLenum, GLuint)>(real)(target, fb);
  if (target == GL_FRAMEBUFFER || target == GL_DRAW_FRAMEBUFFER) *draw = fb;
  if (target == GL_FRAMEBUFFER || target == GL_READ_FRAMEBUFFER) *read = fb;
}

void AlphaLessEmulation::bind_framebuffer(uint32_t target, uint32_t fb) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->bind_fb_) return;
  const uint32_t before = e->draw_fb_;
  bind_framebuffer_with(e->bind_fb_, target, fb, &e->draw_fb_, &e->read_fb_);
  if ((before == 0) != (e->draw_fb_ == 0)) e->apply_mask();
}

void AlphaLessEmulation::bind_framebuffer_ext(uint32_t target, uint32_t fb) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->bind_fb_ext_) return;
  const uint32_t before = e->draw_fb_;
  bind_framebuffer_with(e->bind_fb_ext_, target, fb, &e->draw_fb_, &e->read_fb_);
  if ((before == 0) != (e->draw_fb_ == 0)) e->apply_mask();
}

using BlitFn = void (*)(GLint, GLint, GLint, GLint, GLint, GLint, GLint, GLint, GLbitfield, GLenum);

void AlphaLessEmulation::blit_framebuffer(int32_t sx0, int32_t sy0, int32_t sx1, int32_t sy1, int32_t dx0, int32_t dy0,
                                          int32_t dx1, int32_t dy1, uint32_t mask, uint32_t filter) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->blit_fb_) return;
  as<BlitFn>(e->blit_fb_)(sx0, sy0, sx1, sy1, dx0, dy0, dx1, dy1, mask, filter);
  if ((mask & GL_COLOR_BUFFER_BIT) && e->window_bound()) e->alpha_to_one();
}

void AlphaLessEmulation::blit_framebuffer_ext(int32_t sx0, int32_t sy0, int32_t sx1, int32_t sy1, int32_t dx0,
                                              int32_t dy0, int32_t dx1, int32_t dy1, uint32_t mask, uint32_t filter) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->blit_fb_ext_) return;
  as<BlitFn>(e->blit_fb_ext_)(sx0, sy0, sx1, sy1, dx0, dy0, dx1, dy1, mask, filter);
  if ((mask & GL_COLOR_BUFFER_BIT) && e->window_bound()) e->alpha_to_one();
}

void AlphaLessEmulation::push_attrib(uint32_t mask) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->push_attrib_) return;
  as<void (*)(GLbitfield)>(e->push_attrib_)(mask);
  GLint depth = 0;
  as<void (*)(GLenum, GLint*)>(e->get_integerv_)(GL_ATTRIB_STACK_DEPTH, &depth);
  // Only a push that GL took (no GL_STACK_OVERFLOW) has a pop to match.
  if (static_cast<size_t>(depth) > e->attrib_stack_.size())
    e->attrib_stack_.push_back((mask & GL_COLOR_BUFFER_BIT) ? (e->program_alpha_ ? 2 : 1) : 0);
}

void AlphaLessEmulation::pop_attrib() {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->pop_attrib_) return;
  as<void (*)()>(e->pop_attrib_)();
  GLint depth = 0;
  as<void (*)(GLenum, GLint*)>(e->get_integerv_)(GL_ATTRIB_STACK_DEPTH, &depth);
  if (static_cast<size_t>(depth) < e->attrib_stack_.size()) {
    uint8_t saved = e->attrib_stack_.back();
    e->attrib_stack_.pop_back();
    if (saved) {
      e->program_alpha_ = saved == 2;
      e->apply_mask();  // the pushed mask was the emulated one: right for the window, not for an FBO
    }
  }
}

// Answers about the window framebuffer's alpha are the recorded config's.
void AlphaLessEmulation::get_integerv(uint32_t pname, int32_t* v) {
  AlphaLessEmulation* e = t_active;
  if (!e) return;
  as<void (*)(GLenum, GLint*)>(e->get_integerv_)(pname, v);
  if (pname == GL_ALPHA_BITS && e->window_bound()) v[0] = 0;
  if (pname == GL_COLOR_WRITEMASK) v[3] = e->program_alpha_;
}
void AlphaLessEmulation::get_floatv(uint32_t pname, float* v) {
  AlphaLessEmulation* e = t_active;
  if (!e) return;
  as<void (*)(GLenum, GLfloat*)>(e->get_floatv_)(pname, v);
  if (pname == GL_ALPHA_BITS && e->window_bound()) v[0] = 0;
  if (pname == GL_COLOR_WRITEMASK) v[3] = e->program_alpha_ ? 1.0f : 0.0f;
}
void AlphaLessEmulation::get_doublev(uint32_t pname, double* v) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->get_doublev_) return;
  as<void (*)(GLenum, GLdouble*)>(e->get_doublev_)(pname, v);
  if (pname == GL_ALPHA_BITS && e->window_bound()) v[0] = 0;
  if (pname == GL_COLOR_WRITEMASK) v[3] = e->program_alpha_ ? 1.0 : 0.0;
}
void AlphaLessEmulation::get_booleanv(uint32_t pname, uint8_t* v) {
  AlphaLessEmulation* e = t_active;
  if (!e) return;
  as<void (*)(GLenum, GLboolean*)>(e->get_booleanv_)(pname, v);
  if (pname == GL_ALPHA_BITS && e->window_bound()) v[0] = GL_FALSE;
  if (pname == GL_COLOR_WRITEMASK) v[3] = e->program_alpha_;
}

static void fb_attachment(ProcAddress real, uint32_t target, uint32_t attachment, uint32_t pname, int32_t* v,
                          bool window) {
  as<void (*)(GLenum, GLenum, GLenum, GLint*)>(real)(target, attachment, pname, v);
  if (window && pname == GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE && is_window_color_attachment(attachment)) v[0] = 0;
}

void AlphaLessEmulation::get_fb_attachment_parameteriv(uint32_t target, uint32_t attachment, uint32_t pname,
                                                       int32_t* v) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->get_fb_att_) return;
  const bool window = target == GL_READ_FRAMEBUFFER ? e->read_fb_ == 0 : e->draw_fb_ == 0;
  fb_attachment(e->get_fb_att_, target, attachment, pname, v, window);
}

void AlphaLessEmulation::get_fb_attachment_parameteriv_ext(uint32_t target, uint32_t attachment, uint32_t pname,
                                                           int32_t* v) {
  AlphaLessEmulation* e = t_active;
  if (!e || !e->get_fb_att_ext_) return;
  const bool window = target == GL_READ_FRAMEBUFFER ? e->read_fb_ == 0 : e->draw_fb_ == 0;
  fb_attachment(e->get_fb_att_ext_, target, attachment, pname, v, window);
}

}  // namespace gltape::replay
