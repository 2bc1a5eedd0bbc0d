// Occlusion queries (GL 1.5 section 4.1.7): while a GL_SAMPLES_PASSED query
// is active, raster/fragment_ops.cpp counts every fragment that passes the depth test
// (or the stencil test when depth testing is off) in ctx->queries.samples_passed;
// glEndQuery stores the count. Results are always available at once.
#include "main/context.h"

using namespace sgl;

static QueryObject* find_query(Context* ctx, GLuint id) {
  auto it = ctx->queries.objects.find(id);
  return it == ctx->queries.objects.end() ? nullptr : it->second.get();
}

extern "C" {

void glGenQueries(GLsizei n, GLuint* ids) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!objects_fit(ctx->queries.objects.size(), n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->queries.objects.count(ctx->queries.next_name)) ++ctx->queries.next_name;
    ids[i] = ctx->queries.next_name;
    ctx->queries.objects[ids[i]] = nullptr;  // reserved; the object is created by glBeginQuery
    ++ctx->queries.next_name;
  }
}

void glDeleteQueries(GLsizei n, const GLuint* ids) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei i = 0; i < n; ++i) {
    if (ids[i] == 0) continue;
    if (ids[i] == ctx->queries.active) ctx->queries.active = 0;
    ctx->queries.objects.erase(ids[i]);
  }
}

GLboolean glIsQuery(GLuint id) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return find_query(ctx, id) ? GL_TRUE : GL_FALSE;
}

void glBeginQuery(GLenum target, GLuint id) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_SAMPLES_PASSED) SGL_ERROR(GL_INVALID_ENUM, );
  if (id == 0 || ctx->queries.active != 0) SGL_ERROR(GL_INVALID_OPERATION, );
  auto& slot = ctx->queries.objects[id];
  if (!slot) slot = std::make_unique<QueryObject>();
  slot->ever_active = true;
  ctx->queries.active = id;
  ctx->queries.samples_passed = 0;
}

void glEndQuery(GLenum target) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_SAMPLES_PASSED) SGL_ERROR(GL_INVALID_ENUM, );
  if (ctx->queries.active == 0) SGL_ERROR(GL_INVALID_OPERATION, );
  QueryObject* q = find_query(ctx, ctx->queries.active);
  if (q) q->result = static_cast<GLuint>(ctx->queries.samples_passed);
  ctx->queries.active = 0;
}

void glGetQueryiv(GLenum target, GLenum pname, GLint* v) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_SAMPLES_PASSED) SGL_ERROR(GL_INVALID_ENUM, );
  switch (pname) {
    case GL_CURRENT_QUERY: *v = static_cast<GLint>(ctx->queries.active); break;
    case GL_QUERY_COUNTER_BITS: *v = 32; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* v) {
  SGL_OUTSIDE_BEGIN();
  QueryObject* q = find_query(ctx, id);
  if (!q || id == ctx->queries.active) SGL_ERROR(GL_INVALID_OPERATION, );
  switch (pname) {
    case GL_QUERY_RESULT: *v = q->result; break;
    case GL_QUERY_RESULT_AVAILABLE: *v = GL_TRUE; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGetQueryObjectiv(GLuint id, GLenum pname, GLint* v) {
  GLuint u = 0;
  SGL_GET_CTX();
  GLenum before = ctx->error;
  glGetQueryObjectuiv(id, pname, &u);
  if (ctx->error == before) *v = static_cast<GLint>(u > 0x7FFFFFFFu ? 0x7FFFFFFFu : u);
}

}  // extern "C"
