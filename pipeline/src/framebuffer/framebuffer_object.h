// Framebuffer objects as the rest of the pipeline sees them: the draw
// framebuffer is Context::fb; a command that reads pixels (glReadPixels,
// glCopyPixels, glCopyTexImage*, glBlitFramebuffer) reads Context::fb inside
// a ReadFramebufferScope, which makes it the read framebuffer for as long as
// the scope lives when GL_READ_FRAMEBUFFER (or its read buffer) differs from
// the draw side.
#pragma once
#include "main/context.h"

namespace sgl {

class ReadFramebufferScope {
 public:
  explicit ReadFramebufferScope(Context* ctx);
  ~ReadFramebufferScope();
  ReadFramebufferScope(const ReadFramebufferScope&) = delete;
  ReadFramebufferScope& operator=(const ReadFramebufferScope&) = delete;

 private:
  Context* ctx_;
  bool swapped_ = false;
};

// False, with GL_INVALID_FRAMEBUFFER_OPERATION, when the bound draw (read)
// framebuffer object is not complete; the window is always complete.
bool draw_framebuffer_complete(Context* ctx);
bool read_framebuffer_complete(Context* ctx);

// Moves what the bound draw framebuffer object holds back into its
// textures and renderbuffers (park), and installs it again (restore):
// commands that read or write those images themselves (glCopyImageSubData)
// run between the two.
void park_framebuffer_object(Context* ctx);
void restore_framebuffer_object(Context* ctx);

// glDrawBuffer/glReadBuffer's check of a buffer name against the bound draw
// (read) framebuffer: GL_NO_ERROR or the error to raise.
GLenum check_framebuffer_object_buffer(Context* ctx, GLenum buf, bool for_read);

// After glDrawBuffer changed the bound draw framebuffer object's draw
// buffer: installs the colour attachment it names.
void framebuffer_draw_buffer_changed(Context* ctx);

}  // namespace sgl
