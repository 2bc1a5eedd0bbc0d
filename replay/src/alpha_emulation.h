// A window framebuffer without alpha bits, emulated on a GL whose default
// framebuffer has them.
//
// A trace records the program's visual; very often it is `rgba 8/8/8/0`: the
// original driver reads alpha back as 1.0, blends with GL_DST_ALPHA = 1.0 and
// answers GL_ALPHA_BITS 0. Mesa's OSMesa cannot give such a buffer (its
// OSMESA_RGB buffers clear but draw no triangles in Mesa 22.3), so the
// osmesa backend emulates one exactly:
//
//   - the drawable's alpha is set to 1.0 when it is created or resized;
//   - while the default framebuffer is bound, the alpha write mask is off
//     (the program's glColorMask alpha is remembered, and given to GL again
//     while one of its framebuffer objects is bound): so alpha stays 1.0
//     through clears, draws, glDrawPixels, glCopyPixels, glAccum(GL_RETURN);
//   - glBlitFramebuffer ignores the write masks, so a colour blit into the
//     default framebuffer is followed by setting its alpha to 1.0 again;
//   - glGet* of GL_ALPHA_BITS answers 0 and GL_COLOR_WRITEMASK the program's
//     alpha mask; glGetFramebufferAttachmentParameteriv of the default
//     framebuffer's GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE answers 0.
//
// Usage (per backend context):
//   AlphaLessEmulation emu;                 // one per context
//   emu.init(resolve, self, alpha_less);    // real entry points of that GL
//   ProcAddress p = emu.wrap(name, real);   // what get_proc_address hands out
//   AlphaLessEmulation::make_active(&emu);  // at every make-current
//   emu.alpha_to_one();                     // after the drawable is (re)made
//
// Limits (replay/README.md): a display list compiled while the emulation is
// on records the alpha mask off; a glColorMask in a list executed while a
// framebuffer object is bound therefore writes no alpha there.
#pragma once

#include <cstdint>
#include <vector>

#include "gltape/backend.h"

namespace gltape::replay {

class AlphaLessEmulation {
 public:
  using Resolve = ProcAddress (*)(void* self, const char* name);
  void init(Resolve resolve, void* self, bool alpha_less);
  bool active() const { return alpha_less_; }
  // The wrapper for `name` when the emulation needs one, else `real`.
  ProcAddress wrap(const char* name, ProcAddress real) const;
  // The emulation whose context is current on this thread (nullptr: none).
  static void make_active(AlphaLessEmulation* e);
  // Sets the default framebuffer's alpha to 1.0, leaving the GL state as it was.
  void alpha_to_one();

  // The wrappers (static: they are handed to the Replayer as entry points).
  static void color_mask(uint8_t r, uint8_t g, uint8_t b, uint8_t a);
  static void bind_framebuffer(uint32_t target, uint32_t fb);
  static void bind_framebuffer_ext(uint32_t target, uint32_t fb);
  static void blit_framebuffer(int32_t sx0, int32_t sy0, int32_t sx1, int32_t sy1, int32_t dx0, int32_t dy0,
                               int32_t dx1, int32_t dy1, uint32_t mask, uint32_t filter);
  static void blit_framebuffer_ext(int32_t sx0, int32_t sy0, int32_t sx1, int32_t sy1, int32_t dx0, int32_t dy0,
                                   int32_t dx1, int32_t dy1, uint32_t mask, uint32_t filter);
  static void push_attrib(uint32_t mask);
  static void pop_attrib();
  static void get_integerv(uint32_t pname, int32_t* v);
  static void get_floatv(uint32_t pname, float* v);
  static void get_doublev(uint32_t pname, double* v);
  static void get_booleanv(uint32_t pname, uint8_t* v);
  static void get_fb_attachment_parameteriv(uint32_t target, uint32_t attachment, uint32_t pname, int32_t* v);
  static void get_fb_attachment_parameteriv_ext(uint32_t target, uint32_t attachment, uint32_t pname, int32_t* v);

 private:
  void apply_mask();
  bool window_bound() const { return draw_fb_ == 0; }
  bool alpha_less_ = false;
  bool program_alpha_ = true;  // the alpha write mask the program asked for
  uint32_t draw_fb_ = 0, read_fb_ = 0;
  std::vector<uint8_t> attrib_stack_;  // per glPushAttrib: 0 no colour bit, 1/2 alpha off/on
  ProcAddress color_mask_ = nullptr, bind_fb_ = nullptr, bind_fb_ext_ = nullptr, push_attrib_ = nullptr,
              pop_attrib_ = nullptr, get_integerv_ = nullptr, get_floatv_ = nullptr, get_doublev_ = nullptr,
              get_booleanv_ = nullptr, get_fb_att_ = nullptr, get_fb_att_ext_ = nullptr, clear_color_ = nullptr,
              clear_ = nullptr, enable_ = nullptr, disable_ = nullptr, is_enabled_ = nullptr, draw_buffer_ = nullptr,
              blit_fb_ = nullptr, blit_fb_ext_ = nullptr;
};

}  // namespace gltape::replay
