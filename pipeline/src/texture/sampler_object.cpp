// ARB_sampler_objects: names, binding per unit, glSamplerParameter and its
// queries. A bound sampler's params replace the texture's sampling state on
// its unit (effective_texture, bind_samplers: the fragment state carries a
// pointer to the params its lookups read), so changing or deleting a
// sampler waits for queued triangles first. Errors follow Mesa: a name
// glGenSamplers did not return (or deleted) is GL_INVALID_OPERATION, a unit
// beyond GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS GL_INVALID_VALUE. The commands
// are not compiled into display lists (GL 3.3's, executed at once, as Mesa).
#include <algorithm>

#include "raster/raster_queue.h"
#include "texture/texture_object.h"

using namespace sgl;

namespace {

SamplerObject* find_sampler(Context* ctx, GLuint name) {
  if (name == 0) return nullptr;
  auto it = ctx->samplers.find(name);
  return it == ctx->samplers.end() ? nullptr : it->second.get();
}

void sampler_parameter(GLuint sampler, GLenum pname, const float* p, const GLint* ip, bool ints, bool pure) {
  SGL_GET_CTX();
  SamplerObject* s = find_sampler(ctx, sampler);
  if (!s) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!is_sampler_pname(pname)) SGL_ERROR(GL_INVALID_ENUM, );
  raster_flush(ctx);  // queued triangles may sample with it
  if (GLenum err = set_sampler_state(&s->params, pname, p, ip, ints, pure)) SGL_ERROR(err, );
}

template <typename T>
void get_sampler_parameter(GLuint sampler, GLenum pname, T* out, bool pure) {
  SGL_GET_CTX();
  const SamplerObject* s = find_sampler(ctx, sampler);
  if (!s) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!is_sampler_pname(pname)) SGL_ERROR(GL_INVALID_ENUM, );
  get_sampler_state(s->params, pname, out, pure, true);
}

}  // namespace

extern "C" {

void glGenSamplers(GLsizei n, GLuint* names) {
  SGL_GET_CTX();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  GLuint next = 1;
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->samplers.count(next)) ++next;
    auto s = std::make_unique<SamplerObject>();
    s->name = next;
    ctx->samplers[next] = std::move(s);  // an object at once (GL 3.3 3.8.2), unlike textures
    names[i] = next++;
  }
}

void glDeleteSamplers(GLsizei n, const GLuint* names) {
  SGL_GET_CTX();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  raster_flush(ctx);  // queued triangles may sample with these
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = names[i];
    if (name == 0 || !ctx->samplers.erase(name)) continue;
    // a bound sampler is unbound from every unit
    for (GLuint& b : ctx->sampler_binding)
      if (b == name) b = 0;
  }
}

GLboolean glIsSampler(GLuint sampler) {
  SGL_GET_CTX(GL_FALSE);
  return find_sampler(ctx, sampler) ? GL_TRUE : GL_FALSE;
}

void glBindSampler(GLuint unit, GLuint sampler) {
  SGL_GET_CTX();
  if (unit >= GLuint(kMaxTextureImageUnits)) SGL_ERROR(GL_INVALID_VALUE, );
  if (sampler != 0 && !find_sampler(ctx, sampler)) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->sampler_binding[unit] = sampler;
}

void glSamplerParameteri(GLuint sampler, GLenum pname, GLint param) {
  if (pname == GL_TEXTURE_BORDER_COLOR) {  // a vector parameter (Mesa: GL_INVALID_ENUM)
    SGL_GET_CTX();
    if (!find_sampler(ctx, sampler)) SGL_ERROR(GL_INVALID_OPERATION, );
    SGL_ERROR(GL_INVALID_ENUM, );
  }
  sampler_parameter(sampler, pname, nullptr, &param, true, false);
}

void glSamplerParameterf(GLuint sampler, GLenum pname, GLfloat param) {
  if (pname == GL_TEXTURE_BORDER_COLOR) {
    SGL_GET_CTX();
    if (!find_sampler(ctx, sampler)) SGL_ERROR(GL_INVALID_OPERATION, );
    SGL_ERROR(GL_INVALID_ENUM, );
  }
  sampler_parameter(sampler, pname, &param, nullptr, false, false);
}

void glSamplerParameteriv(GLuint sampler, GLenum pname, const GLint* param) {
  sampler_parameter(sampler, pname, nullptr, param, true, false);
}

void glSamplerParameterfv(GLuint sampler, GLenum pname, const GLfloat* param) {
  sampler_parameter(sampler, pname, param, nullptr, false, false);
}

void glSamplerParameterIiv(GLuint sampler, GLenum pname, const GLint* param) {
  sampler_parameter(sampler, pname, nullptr, param, true, true);
}

void glSamplerParameterIuiv(GLuint sampler, GLenum pname, const GLuint* param) {
  GLint ip[4] = {};
  const int n = pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
  for (int i = 0; i < n; ++i) ip[i] = GLint(std::min<GLuint>(param[i], 0x7fffffff));
  sampler_parameter(sampler, pname, nullptr, ip, true, true);
}

void glGetSamplerParameteriv(GLuint sampler, GLenum pname, GLint* params) {
  get_sampler_parameter(sampler, pname, params, false);
}

void glGetSamplerParameterfv(GLuint sampler, GLenum pname, GLfloat* params) {
  get_sampler_parameter(sampler, pname, params, false);
}

void glGetSamplerParameterIiv(GLuint sampler, GLenum pname, GLint* params) {
  get_sampler_parameter(sampler, pname, params, true);
}

void glGetSamplerParameterIuiv(GLuint sampler, GLenum pname, GLuint* params) {
  get_sampler_parameter(sampler, pname, params, true);
}

}  // extern "C"
