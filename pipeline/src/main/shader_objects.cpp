// Shader and program objects, uniforms and generic vertex attributes: the
// GL 2.0/2.1 program API (GL 2.1 sections 2.7, 2.15, 6.1.14) with the
// errors of its reference pages. Shaders and programs share one name space.
// glCreate*, glCompileShader, glLinkProgram and the queries execute
// immediately; glUseProgram and glUniform* are compiled into display lists.
#include <cmath>
#include <cstring>

#include "main/buffer_objects.h"
#include "main/display_list.h"
#include "main/shader_state.h"
#include "raster/raster_queue.h"
#include "texture/texture_object.h"

namespace sgl {

ShaderState& shader_state(Context* ctx) {
  if (!ctx->shaders) ctx->shaders = std::make_shared<ShaderState>();
  return *ctx->shaders;
}

ProgramObject* active_program(Context* ctx) {
  if (!ctx->shaders || ctx->shaders->current == 0) return nullptr;
  auto it = ctx->shaders->programs.find(ctx->shaders->current);
  if (it == ctx->shaders->programs.end() || !it->second->exe) return nullptr;
  return it->second.get();
}

void refresh_program_flags(Context* ctx) {
  ProgramObject* p = active_program(ctx);
  ctx->program_flags.vertex = p && p->exe->stage[0];
  ctx->program_flags.fragment = p && p->exe->stage[1];
  ctx->program_flags.clip_distance = p && p->exe->stage[0] && p->exe->stage[0]->writes_clip_distance;
}

void bind_samplers(Context* ctx, glsl::SamplerBinding* out) {
  *out = glsl::SamplerBinding::none();
  const ProgramObject* p = active_program(ctx);
  if (!p) return;
  int slots = 0;
  for (const glsl::UniformInfo& info : p->exe->uniforms) {
    if (info.type.base != glsl::Base::kSampler) continue;
    for (int e = 0; e < info.array; ++e) {
      const int u = int(p->uniforms[size_t(info.offset + e)]);
      if (u < 0 || u >= kMaxTextureImageUnits || out->slot_of(u) >= 0 || slots == glsl::kMaxTextureCoords) continue;
      const int s = slots++;
      out->unit[s] = u;
      out->lod_bias[s] = u < kMaxTextureUnits ? ctx->texture.unit[u].env.lod_bias : 0.0f;
      const SamplerObject* smp = ctx->sampler_binding[u] ? bound_sampler(ctx, u) : nullptr;
      for (int t = 0; t <= kTexCube; ++t) {  // GLSL samplers: no rectangle ones
        TextureObject* obj = bound_texture(ctx, u, t);
        const TextureParams& sp = smp ? smp->params : obj->params;
        out->tex[s][t] = texture_complete_for(obj, sp) ? obj : nullptr;
        out->params[s][t] = &sp;
      }
    }
  }
}

namespace {

void put_mat4(float* dst, const Mat4& m) { std::memcpy(dst, m.m, sizeof m.m); }
Mat4 inverse_of(const Mat4& m) {
  Mat4 r;
  if (!mat_inverse(m, &r)) r = Mat4::identity();
  return r;
}
void put_vec(float* dst, const Vec4& v, int n = 4) { std::memcpy(dst, v.v, sizeof(float) * size_t(n)); }

// The value of built-in uniform `name` (GLSL 1.20 7.5) into dst.
void state_uniform(Context* ctx, const std::string& name, float* dst) {
  update_derived(ctx);
  const Mat4& mv = ctx->modelview.top();
  const Mat4& pr = ctx->projection.top();
  const Mat4 mvp = mat_mul(pr, mv);
  auto matrix_family = [&](const std::string& base, const Mat4& m) {
    if (name == base) put_mat4(dst, m);
    else if (name == base + "Inverse") put_mat4(dst, inverse_of(m));
    else if (name == base + "Transpose") put_mat4(dst, mat_transpose(m));
    else if (name == base + "InverseTranspose") put_mat4(dst, mat_transpose(inverse_of(m)));
    else return false;
    return true;
  };
  if (matrix_family("gl_ModelViewProjectionMatrix", mvp)) return;
  if (matrix_family("gl_ModelViewMatrix", mv)) return;
  if (matrix_family("gl_ProjectionMatrix", pr)) return;
  if (name.compare(0, 16, "gl_TextureMatrix") == 0) {
    std::string suffix = name.substr(16);
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      const Mat4& m = ctx->texture_matrix[u].top();
      Mat4 r = suffix == "Inverse"            ? inverse_of(m)
               : suffix == "Transpose"        ? mat_transpose(m)
               : suffix == "InverseTranspose" ? mat_transpose(inverse_of(m))
                                              : m;
      put_mat4(dst + 16 * u, r);
    }
    return;
  }
  if (name == "gl_NormalMatrix") {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) dst[c * 3 + r] = ctx->normal_matrix.at(r, c);
    return;
  }
  if (name == "gl_NormalScale") {
    dst[0] = ctx->rescale_factor;
    return;
  }
  if (name == "gl_DepthRange") {
    dst[0] = float(ctx->viewport.near_);
    dst[1] = float(ctx->viewport.far_);
    dst[2] = float(ctx->viewport.far_ - ctx->viewport.near_);
    return;
  }
  if (name == "gl_ClipPlane") {
    for (int i = 0; i < kMaxClipPlanes; ++i) put_vec(dst + 4 * i, ctx->transform.clip_plane[i]);
    return;
  }
  if (name == "gl_Point") {
    const PointState& p = ctx->point;
    const float v[7] = {p.size,
                        p.size_min,
                        p.size_max,
                        p.fade_threshold,
                        p.distance_attenuation[0],
                        p.distance_attenuation[1],
                        p.distance_attenuation[2]};
    std::memcpy(dst, v, sizeof v);
    return;
  }
  const LightingState& L = ctx->lighting;
  auto material = [&](const Material& m, float* d) {
    put_vec(d, m.emission);
    put_vec(d + 4, m.ambient);
    put_vec(d + 8, m.diffuse);
    put_vec(d + 12, m.specular);
    d[16] = m.shininess;
  };
  if (name == "gl_FrontMaterial" || name == "gl_BackMaterial") {
    material(L.material[name == "gl_BackMaterial"], dst);
    return;
  }
  if (name == "gl_LightSource") {
    for (int i = 0; i < kMaxLights; ++i) {
      const Light& l = L.light[i];
      float* d = dst + 31 * i;
      put_vec(d, l.ambient);
      put_vec(d + 4, l.diffuse);
      put_vec(d + 8, l.specular);
      put_vec(d + 12, l.position);
      // half vector: normalize(P/|P| + (0,0,1)) for a directional light (infinite viewer)
      Vec4 h = vec4(l.position[0], l.position[1], l.position[2], 0);
      float len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
      if (len > 0) h = vec4(h[0] / len, h[1] / len, h[2] / len + 1.0f, 0);
      len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
      if (len > 0) h = vec4(h[0] / len, h[1] / len, h[2] / len, 1);
      put_vec(d + 16, h);
      put_vec(d + 20, l.spot_direction, 3);
      d[23] = l.spot_exponent;
      d[24] = l.spot_cutoff;
      d[25] = std::cos(l.spot_cutoff * 3.14159265358979f / 180.0f);
      d[26] = l.attenuation[0];
      d[27] = l.attenuation[1];
      d[28] = l.attenuation[2];
      d[29] = d[30] = 0;  // struct padding: 31 floats per light (29 used)
    }
    return;
  }
  if (name == "gl_LightModel") {
    put_vec(dst, L.model_ambient);
    return;
  }
  if (name == "gl_FrontLightModelProduct" || name == "gl_BackLightModelProduct") {
    const Material& m = L.material[name == "gl_BackLightModelProduct"];
    for (int k = 0; k < 3; ++k) dst[k] = m.emission[k] + m.ambient[k] * L.model_ambient[k];
    dst[3] = m.diffuse[3];
    return;
  }
  if (name == "gl_FrontLightProduct" || name == "gl_BackLightProduct") {
    const Material& m = L.material[name == "gl_BackLightProduct"];
    for (int i = 0; i < kMaxLights; ++i)
      for (int k = 0; k < 4; ++k) {
        dst[12 * i + k] = m.ambient[k] * L.light[i].ambient[k];
        dst[12 * i + 4 + k] = m.diffuse[k] * L.light[i].diffuse[k];
        dst[12 * i + 8 + k] = m.specular[k] * L.light[i].specular[k];
      }
    return;
  }
  if (name == "gl_TextureEnvColor") {
    for (int u = 0; u < kMaxTextureUnits; ++u) put_vec(dst + 4 * u, ctx->texture.unit[u].env.color);
    return;
  }
  if (name == "gl_Fog") {
    const FogState& f = ctx->fog;
    put_vec(dst, f.color);
    dst[4] = f.density;
    dst[5] = f.start;
    dst[6] = f.end;
    dst[7] = f.end != f.start ? 1.0f / (f.end - f.start) : 0.0f;
    return;
  }
  if (name.compare(0, 10, "gl_EyePlan") == 0 || name.compare(0, 13, "gl_ObjectPlan") == 0) {
    bool eye = name[3] == 'E';
    int coord = name.back() - 'S';  // S T R Q
    if (coord == 'Q' - 'S') coord = 3;
    else if (coord == 'R' - 'S') coord = 2;
    else if (coord == 'T' - 'S') coord = 1;
    else coord = 0;
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      const TexGenState& g = ctx->texture.unit[u].gen;
      put_vec(dst + 4 * u, eye ? g.coord[coord].eye_plane : g.coord[coord].object_plane);
    }
    return;
  }
}

}  // namespace

void update_state_uniforms(Context* ctx, ProgramObject* p) {
  if (p->exe->state_uniforms.empty()) return;
  float tmp[512];
  for (const auto& [name, offset] : p->exe->state_uniforms) {
    int size = 0;
    for (const glsl::UniformInfo& u : p->exe->uniforms)
      if (u.builtin && u.name.compare(0, name.size(), name) == 0)
        size = std::max(size, u.offset - offset + u.type.size() * u.array);
    if (size <= 0 || size > 512) continue;
    std::memset(tmp, 0, sizeof tmp);
    state_uniform(ctx, name, tmp);
    float* dst = p->uniforms.data() + offset;
    if (std::memcmp(dst, tmp, sizeof(float) * size_t(size)) != 0) {
      raster_flush(ctx);  // queued fragments read the block in place
      std::memcpy(dst, tmp, sizeof(float) * size_t(size));
    }
  }
}

void prepare_vertex_program(Context* ctx) {
  if (!ctx->program_flags.vertex) return;
  if (ProgramObject* p = active_program(ctx)) update_state_uniforms(ctx, p);
}

void run_vertex_program(Context* ctx, Vertex* v) {
  ProgramObject* p = active_program(ctx);
  const glsl::StageExecutable& s = *p->exe->stage[0];
  thread_local std::vector<float> mem;
  mem.assign(size_t(s.memory_size) + 1, 0.0f);
  auto put = [&](int slot, const float* src, int n) {
    if (s.off[slot] >= 0) std::memcpy(mem.data() + s.off[slot], src, sizeof(float) * size_t(n));
  };
  const CurrentState& c = ctx->current;
  put(glsl::kVertexIn, v->obj.v, 4);
  put(glsl::kColorIn, c.color.v, 4);
  put(glsl::kSecondaryColorIn, c.secondary.v, 4);
  put(glsl::kNormalIn, c.normal.v, 3);
  const Vec4 unit_default = vec4(0, 0, 0, 1);
  for (int u = 0; u < 8; ++u)
    put(glsl::kMultiTexCoord0In + u, u < kMaxTextureUnits ? c.texcoord[u].v : unit_default.v, 4);
  put(glsl::kFogCoordIn, &c.fogcoord, 1);
  const ShaderState& st = *ctx->shaders;
  for (const glsl::AttribInfo& a : p->exe->attribs)
    for (int col = 0; col < a.type.cols; ++col) {
      const int loc = a.location + col;
      const float* src = loc == 0 ? v->obj.v : st.attrib[loc].current.v;
      std::memcpy(mem.data() + a.offset + col * a.type.rows, src, sizeof(float) * a.type.rows);
    }
  glsl::Invocation inv{};
  inv.exe = &s;
  inv.uniforms = p->uniforms.data();
  const glsl::SamplerBinding none = glsl::SamplerBinding::none();
  inv.samplers = &none;  // no vertex texture units (GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS 0)
  inv.memory = mem.data();
  glsl::run_invocation(&inv);
  auto get4 = [&](int slot, Vec4* out) {
    if (s.off[slot] >= 0) std::memcpy(out->v, mem.data() + s.off[slot], 16);
    else *out = vec4(0, 0, 0, 1);
  };
  get4(glsl::kPositionOut, &v->clip);
  // user clip planes test gl_ClipVertex (eye space), gl_Position where it is not written
  bool clip_vertex = false;
  for (const glsl::Variable* g : s.globals)
    clip_vertex = clip_vertex || (g->builtin && g->name == "gl_ClipVertex" && g->used);
  if (clip_vertex) get4(glsl::kClipVertexOut, &v->eye);
  else v->eye = v->clip;
  Vec4 col;
  get4(glsl::kFrontColorOut, &col);
  v->color[0] = vec4(clamp01(col[0]), clamp01(col[1]), clamp01(col[2]), clamp01(col[3]));
  get4(glsl::kFrontSecondaryOut, &col);
  v->secondary[0] = vec4(clamp01(col[0]), clamp01(col[1]), clamp01(col[2]), clamp01(col[3]));
  // GL_VERTEX_PROGRAM_TWO_SIDE: back-facing polygons take gl_BackColor and
  // gl_BackSecondaryColor (GL 2.0 2.15.4), else the front ones
  v->back_valid = ctx->vertex_program.two_side;
  if (v->back_valid) {
    get4(glsl::kBackColorOut, &col);
    v->color[1] = vec4(clamp01(col[0]), clamp01(col[1]), clamp01(col[2]), clamp01(col[3]));
    get4(glsl::kBackSecondaryOut, &col);
    v->secondary[1] = vec4(clamp01(col[0]), clamp01(col[1]), clamp01(col[2]), clamp01(col[3]));
  }
  if (ctx->vertex_program.point_size && s.off[glsl::kPointSizeOut] >= 0)
    v->point_size = mem[size_t(s.off[glsl::kPointSizeOut])];
  if (s.off[glsl::kTexCoordVar] >= 0)
    for (int u = 0; u < kMaxTextureUnits; ++u)
      std::memcpy(v->texcoord[u].v, mem.data() + s.off[glsl::kTexCoordVar] + 4 * u, 16);
  if (s.off[glsl::kFogFragCoordVar] >= 0) v->fogcoord = mem[size_t(s.off[glsl::kFogFragCoordVar])];
  if (s.writes_clip_distance)
    std::memcpy(v->clip_distance, mem.data() + s.off[glsl::kClipDistanceOut], sizeof v->clip_distance);
  // user varyings ride in the coordinates the fragment stage does not read (glsl.h, VaryingSlot)
  for (const glsl::VaryingSlot& y : s.varyings)
    for (int i = 0; i < y.size; ++i) {
      const int k = y.slot + i;
      v->texcoord[k / 4][k % 4] = mem[size_t(y.vs_offset + i)];
    }
}

}  // namespace sgl

using namespace sgl;

namespace {

ShaderObject* find_shader(Context* ctx, GLuint name) {
  auto& s = shader_state(ctx);
  auto it = s.shaders.find(name);
  if (it != s.shaders.end()) return it->second.get();
  // a program's name: GL_INVALID_OPERATION; no object: GL_INVALID_VALUE
  set_error(ctx, s.programs.count(name) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  return nullptr;
}

ProgramObject* find_program(Context* ctx, GLuint name) {
  auto& s = shader_state(ctx);
  auto it = s.programs.find(name);
  if (it != s.programs.end()) return it->second.get();
  set_error(ctx, s.shaders.count(name) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  return nullptr;
}

void release_shader(Context* ctx, ShaderObject* sh) {
  if (sh->delete_pending && sh->attachments == 0) shader_state(ctx).shaders.erase(sh->name);
}

void free_program_if_unused(Context* ctx, ProgramObject* p) {
  auto& s = shader_state(ctx);
  if (!p->delete_pending || s.current == p->name) return;
  raster_flush(ctx);
  for (GLuint n : p->attached) {
    auto it = s.shaders.find(n);
    if (it == s.shaders.end()) continue;
    --it->second->attachments;
    release_shader(ctx, it->second.get());
  }
  s.programs.erase(p->name);
}

void copy_log(const std::string& log, GLsizei max, GLsizei* length, GLchar* out) {
  GLsizei n = 0;
  if (out && max > 0) {
    n = std::min<GLsizei>(max - 1, GLsizei(log.size()));
    std::memcpy(out, log.data(), size_t(n));
    out[n] = 0;
  }
  if (length) *length = n;
}

// "name", "name[3]", "s.f", "s[1].f" -> location
GLint uniform_location(const ProgramObject& p, const std::string& name) {
  if (name.compare(0, 3, "gl_") == 0) return -1;
  std::string base = name;
  int element = 0;
  if (!name.empty() && name.back() == ']') {
    size_t lb = name.rfind('[');
    if (lb == std::string::npos) return -1;
    std::string num = name.substr(lb + 1, name.size() - lb - 2);
    if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) return -1;
    element = std::atoi(num.c_str());
    base = name.substr(0, lb);
  }
  for (size_t i = 0; i < p.locations.size(); ++i) {
    const UniformLocation& l = p.locations[i];
    const glsl::UniformInfo& u = p.exe->uniforms[size_t(l.uniform)];
    std::string un = u.name;
    if (u.array > 1 || (un.size() > 3 && un.compare(un.size() - 3, 3, "[0]") == 0)) un = un.substr(0, un.size() - 3);
    if (un == base && l.element == element && (element == 0 || u.array > 1 || name.back() == ']')) return GLint(i);
    if (un == name && l.element == 0) return GLint(i);
  }
  return -1;
}

enum class UniformKind { kFloat, kInt, kMatrix };

// glUniform*: count values of `comps` components (or matrices) at loc.
void set_uniform(GLint loc, GLsizei count, int comps, UniformKind kind, const float* fv, const GLint* iv, int mcols,
                 int mrows, bool transpose) {
  SGL_OUTSIDE_BEGIN();
  ProgramObject* p = active_program(ctx);
  if (!p) SGL_ERROR(GL_INVALID_OPERATION, );
  if (count < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (loc == -1) return;
  if (loc < 0 || size_t(loc) >= p->locations.size()) SGL_ERROR(GL_INVALID_OPERATION, );
  const UniformLocation& l = p->locations[size_t(loc)];
  const glsl::UniformInfo& u = p->exe->uniforms[size_t(l.uniform)];
  const glsl::Type& t = u.type;
  if (kind == UniformKind::kMatrix) {
    if (!t.is_matrix() || t.cols != mcols || t.rows != mrows) SGL_ERROR(GL_INVALID_OPERATION, );
  } else {
    if (t.is_matrix() || t.rows != comps) SGL_ERROR(GL_INVALID_OPERATION, );
    if (t.base == glsl::Base::kSampler) {
      if (kind != UniformKind::kInt || comps != 1) SGL_ERROR(GL_INVALID_OPERATION, );
    } else if (t.base == glsl::Base::kInt && kind != UniformKind::kInt) {
      SGL_ERROR(GL_INVALID_OPERATION, );
    } else if (t.base == glsl::Base::kFloat && kind != UniformKind::kFloat) {
      SGL_ERROR(GL_INVALID_OPERATION, );
    }
  }
  if (count > 1 && u.array == 1) SGL_ERROR(GL_INVALID_OPERATION, );
  int n = std::min<int>(count, u.array - l.element);
  const int es = t.size();
  if (t.base == glsl::Base::kSampler)
    for (int i = 0; i < n; ++i)
      if (iv[i] < 0 || iv[i] >= kMaxTextureImageUnits) SGL_ERROR(GL_INVALID_VALUE, );
  raster_flush(ctx);  // queued fragments read the block in place
  float* dst = p->uniforms.data() + u.offset + l.element * es;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < es; ++k) {
      float v;
      if (kind == UniformKind::kMatrix) {
        int c = k / mrows, r = k % mrows;
        v = transpose ? fv[i * es + r * mcols + c] : fv[i * es + k];
      } else if (kind == UniformKind::kInt) {
        v = float(iv[i * comps + k]);
      } else {
        v = fv[i * comps + k];
      }
      if (t.base == glsl::Base::kBool) v = v != 0.0f ? 1.0f : 0.0f;
      dst[i * es + k] = v;
    }
  }
}

void build_locations(ProgramObject* p) {
  p->locations.clear();
  for (size_t i = 0; i < p->exe->uniforms.size(); ++i) {
    const glsl::UniformInfo& u = p->exe->uniforms[i];
    if (u.builtin) continue;
    for (int e = 0; e < u.array; ++e) p->locations.push_back({int(i), e});
  }
}

GLint active_uniform_count(const ProgramObject& p) { return p.exe ? GLint(p.exe->uniforms.size()) : 0; }

GLint max_name_length(const std::vector<std::string>& names) {
  size_t m = 0;
  for (const std::string& n : names) m = std::max(m, n.size() + 1);
  return GLint(m);
}

}  // namespace

extern "C" {

GLuint glCreateShader(GLenum type) {
  SGL_OUTSIDE_BEGIN(0);
  if (type != GL_VERTEX_SHADER && type != GL_FRAGMENT_SHADER) SGL_ERROR(GL_INVALID_ENUM, 0);
  auto& s = shader_state(ctx);
  auto sh = std::make_unique<ShaderObject>();
  sh->name = s.next_name++;
  sh->type = type;
  GLuint n = sh->name;
  s.shaders[n] = std::move(sh);
  return n;
}

void glShaderSource(GLuint shader, GLsizei count, const GLchar* const* strings, const GLint* lengths) {
  SGL_OUTSIDE_BEGIN();
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  if (count < 0) SGL_ERROR(GL_INVALID_VALUE, );
  std::string src;
  for (GLsizei i = 0; i < count; ++i) {
    if (!strings || !strings[i]) continue;
    if (lengths && lengths[i] >= 0) src.append(strings[i], size_t(lengths[i]));
    else src += strings[i];
  }
  sh->source = src;
  sh->has_source = true;
}

void glCompileShader(GLuint shader) {
  SGL_OUTSIDE_BEGIN();
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  glsl::CompiledShader c = glsl::compile_glsl(
      sh->source, sh->type == GL_VERTEX_SHADER ? glsl::ShaderStage::kVertex : glsl::ShaderStage::kFragment);
  sh->compiled = c.ok;
  sh->log = c.log;
  if (c.ok) sh->compiled_source = sh->source;
}

void glDeleteShader(GLuint shader) {
  SGL_OUTSIDE_BEGIN();
  if (shader == 0) return;
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  sh->delete_pending = true;
  release_shader(ctx, sh);
}

GLboolean glIsShader(GLuint shader) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return ctx->shaders && ctx->shaders->shaders.count(shader) ? GL_TRUE : GL_FALSE;
}

void glGetShaderiv(GLuint shader, GLenum pname, GLint* params) {
  SGL_OUTSIDE_BEGIN();
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  switch (pname) {
    case GL_SHADER_TYPE: *params = GLint(sh->type); break;
    case GL_DELETE_STATUS: *params = sh->delete_pending; break;
    case GL_COMPILE_STATUS: *params = sh->compiled; break;
    case GL_INFO_LOG_LENGTH: *params = sh->log.empty() ? 0 : GLint(sh->log.size() + 1); break;
    case GL_SHADER_SOURCE_LENGTH: *params = sh->has_source ? GLint(sh->source.size() + 1) : 0; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGetShaderInfoLog(GLuint shader, GLsizei max, GLsizei* length, GLchar* log) {
  SGL_OUTSIDE_BEGIN();
  if (max < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  copy_log(sh->log, max, length, log);
}

void glGetShaderSource(GLuint shader, GLsizei max, GLsizei* length, GLchar* source) {
  SGL_OUTSIDE_BEGIN();
  if (max < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  copy_log(sh->source, max, length, source);
}

GLuint glCreateProgram(void) {
  SGL_OUTSIDE_BEGIN(0);
  auto& s = shader_state(ctx);
  auto p = std::make_unique<ProgramObject>();
  p->name = s.next_name++;
  GLuint n = p->name;
  s.programs[n] = std::move(p);
  return n;
}

void glAttachShader(GLuint program, GLuint shader) {
  SGL_OUTSIDE_BEGIN();
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  for (GLuint n : p->attached)
    if (n == shader) SGL_ERROR(GL_INVALID_OPERATION, );
  p->attached.push_back(shader);
  ++sh->attachments;
}

void glDetachShader(GLuint program, GLuint shader) {
  SGL_OUTSIDE_BEGIN();
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  ShaderObject* sh = find_shader(ctx, shader);
  if (!sh) return;
  auto it = std::find(p->attached.begin(), p->attached.end(), shader);
  if (it == p->attached.end()) SGL_ERROR(GL_INVALID_OPERATION, );
  p->attached.erase(it);
  --sh->attachments;
  release_shader(ctx, sh);
}

void glLinkProgram(GLuint program) {
  SGL_OUTSIDE_BEGIN();
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  auto& s = shader_state(ctx);
  std::vector<std::shared_ptr<glsl::Unit>> vs, fs;
  std::string log;
  bool ok = true;
  for (GLuint n : p->attached) {
    ShaderObject* sh = s.shaders[n].get();
    if (!sh->compiled) {
      log += "error: linking with an uncompiled shader\n";
      ok = false;
      continue;
    }
    glsl::ShaderStage st = sh->type == GL_VERTEX_SHADER ? glsl::ShaderStage::kVertex : glsl::ShaderStage::kFragment;
    glsl::CompiledShader c = glsl::compile_glsl(sh->compiled_source, st);
    if (!c.ok) {
      log += "error: linking with an uncompiled shader\n";
      ok = false;
      continue;
    }
    (st == glsl::ShaderStage::kVertex ? vs : fs).push_back(c.unit);
  }
  std::unique_ptr<glsl::Executable> exe;
  if (ok) exe = glsl::link_glsl(vs, fs, p->bindings, &log);
  raster_flush(ctx);  // queued fragments may run the old executable
  p->log = log;
  p->linked = exe != nullptr;
  p->validated = false;
  if (exe) {
    p->exe = std::move(exe);
    p->uniforms = p->exe->uniform_init;
    build_locations(p);
  } else if (s.current != p->name) {
    p->exe.reset();
    p->locations.clear();
  }
  // a failed link of the program in use keeps its executable (GL 2.1 2.15.3)
  refresh_program_flags(ctx);
}

void glValidateProgram(GLuint program) {
  SGL_OUTSIDE_BEGIN();
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  p->validated = p->linked;
  if (p->linked) {
    // samplers of different types on one unit fail validation (GL 2.1 2.15.4)
    std::map<int, GLenum> unit_type;
    for (const glsl::UniformInfo& u : p->exe->uniforms) {
      if (u.type.base != glsl::Base::kSampler) continue;
      for (int e = 0; e < u.array; ++e) {
        int unit = int(p->uniforms[size_t(u.offset + e)]);
        auto it = unit_type.find(unit);
        if (it != unit_type.end() && it->second != u.type.sampler) p->validated = false;
        unit_type[unit] = u.type.sampler;
      }
    }
  }
  p->log = p->validated ? "" : "error: program does not validate\n";
}

void glUseProgram(GLuint program) {
  SGL_DLIST(glUseProgram(program));
  SGL_OUTSIDE_BEGIN();
  auto& s = shader_state(ctx);
  ProgramObject* p = nullptr;
  if (program != 0) {
    p = find_program(ctx, program);
    if (!p) return;
    if (!p->linked) SGL_ERROR(GL_INVALID_OPERATION, );
  }
  if (s.current == program) return;
  raster_flush(ctx);
  GLuint old = s.current;
  s.current = program;
  refresh_program_flags(ctx);
  auto it = s.programs.find(old);
  if (it != s.programs.end()) free_program_if_unused(ctx, it->second.get());
}

void glDeleteProgram(GLuint program) {
  SGL_OUTSIDE_BEGIN();
  if (program == 0) return;
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  p->delete_pending = true;
  free_program_if_unused(ctx, p);
}

GLboolean glIsProgram(GLuint program) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return ctx->shaders && ctx->shaders->programs.count(program) ? GL_TRUE : GL_FALSE;
}

void glGetProgramiv(GLuint program, GLenum pname, GLint* params) {
  SGL_OUTSIDE_BEGIN();
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  std::vector<std::string> names;
  switch (pname) {
    case GL_DELETE_STATUS: *params = p->delete_pending; break;
    case GL_LINK_STATUS: *params = p->linked; break;
    case GL_VALIDATE_STATUS: *params = p->validated; break;
    case GL_INFO_LOG_LENGTH: *params = p->log.empty() ? 0 : GLint(p->log.size() + 1); break;
    case GL_ATTACHED_SHADERS: *params = GLint(p->attached.size()); break;
    case GL_ACTIVE_ATTRIBUTES: *params = p->exe ? GLint(p->exe->attribs.size()) : 0; break;
    case GL_ACTIVE_ATTRIBUTE_MAX_LENGTH:
      if (p->exe)
        for (const auto& a : p->exe->attribs) names.push_back(a.name);
      *params = max_name_length(names);
      break;
    case GL_ACTIVE_UNIFORMS: *params = active_uniform_count(*p); break;
    case GL_ACTIVE_UNIFORM_MAX_LENGTH:
      if (p->exe)
        for (const auto& u : p->exe->uniforms) names.push_back(u.name);
      *params = max_name_length(names);
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGetProgramInfoLog(GLuint program, GLsizei max, GLsizei* length, GLchar* log) {
  SGL_OUTSIDE_BEGIN();
  if (max < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  copy_log(p->log, max, length, log);
}

void glGetAttachedShaders(GLuint program, GLsizei max, GLsizei* count, GLuint* shaders) {
  SGL_OUTSIDE_BEGIN();
  if (max < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  GLsizei n = 0;
  for (GLuint s : p->attached)
    if (n < max) shaders[n++] = s;
  if (count) *count = n;
}

GLint glGetUniformLocation(GLuint program, const GLchar* name) {
  SGL_OUTSIDE_BEGIN(-1);
  ProgramObject* p = find_program(ctx, program);
  if (!p) return -1;
  if (!p->linked) SGL_ERROR(GL_INVALID_OPERATION, -1);
  return name ? uniform_location(*p, name) : -1;
}

void glGetActiveUniform(GLuint program, GLuint index, GLsizei max, GLsizei* length, GLint* size, GLenum* type,
                        GLchar* name) {
  SGL_OUTSIDE_BEGIN();
  if (max < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  if (!p->exe || index >= p->exe->uniforms.size()) SGL_ERROR(GL_INVALID_VALUE, );
  const glsl::UniformInfo& u = p->exe->uniforms[index];
  copy_log(u.name, max, length, name);
  if (size) *size = u.array;
  if (type) *type = glsl::type_gl_enum(u.type);
}

void glGetActiveAttrib(GLuint program, GLuint index, GLsizei max, GLsizei* length, GLint* size, GLenum* type,
                       GLchar* name) {
  SGL_OUTSIDE_BEGIN();
  if (max < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  if (!p->exe || index >= p->exe->attribs.size()) SGL_ERROR(GL_INVALID_VALUE, );
  const glsl::AttribInfo& a = p->exe->attribs[index];
  copy_log(a.name, max, length, name);
  if (size) *size = 1;
  if (type) *type = glsl::type_gl_enum(a.type);
}

GLint glGetAttribLocation(GLuint program, const GLchar* name) {
  SGL_OUTSIDE_BEGIN(-1);
  ProgramObject* p = find_program(ctx, program);
  if (!p) return -1;
  if (!p->linked) SGL_ERROR(GL_INVALID_OPERATION, -1);
  if (!name || std::strncmp(name, "gl_", 3) == 0) return -1;
  for (const glsl::AttribInfo& a : p->exe->attribs)
    if (a.name == name) return a.location;
  return -1;
}

void glBindAttribLocation(GLuint program, GLuint index, const GLchar* name) {
  SGL_OUTSIDE_BEGIN();
  if (index >= GLuint(glsl::kMaxVertexAttribs)) SGL_ERROR(GL_INVALID_VALUE, );
  ProgramObject* p = find_program(ctx, program);
  if (!p) return;
  if (!name) return;
  if (std::strncmp(name, "gl_", 3) == 0) SGL_ERROR(GL_INVALID_OPERATION, );
  for (auto& b : p->bindings)
    if (b.name == name) {
      b.location = int(index);
      return;
    }
  p->bindings.push_back({name, int(index)});
}

// ---- uniforms ---------------------------------------------------------------

#define SGL_UNIFORM_F(N, ...)                                                                      \
  void glUniform##N##f(GLint loc, __VA_ARGS__) {                                                   \
    const GLfloat v[] = {SGL_UNIFORM_ARGS_##N};                                                    \
    SGL_DLIST(glUniform##N##fv(loc, 1, v));                                                        \
    set_uniform(loc, 1, N, UniformKind::kFloat, v, nullptr, 0, 0, false);                          \
  }                                                                                                \
  void glUniform##N##fv(GLint loc, GLsizei count, const GLfloat* v) {                              \
    SGL_DLIST_COPY(GLfloat, v, count > 0 ? count * N : 0, glUniform##N##fv(loc, count, dl_data_)); \
    set_uniform(loc, count, N, UniformKind::kFloat, v, nullptr, 0, 0, false);                      \
  }
#define SGL_UNIFORM_I(N, ...)                                                                    \
  void glUniform##N##i(GLint loc, __VA_ARGS__) {                                                 \
    const GLint v[] = {SGL_UNIFORM_ARGS_##N};                                                    \
    SGL_DLIST(glUniform##N##iv(loc, 1, v));                                                      \
    set_uniform(loc, 1, N, UniformKind::kInt, nullptr, v, 0, 0, false);                          \
  }                                                                                              \
  void glUniform##N##iv(GLint loc, GLsizei count, const GLint* v) {                              \
    SGL_DLIST_COPY(GLint, v, count > 0 ? count * N : 0, glUniform##N##iv(loc, count, dl_data_)); \
    set_uniform(loc, count, N, UniformKind::kInt, nullptr, v, 0, 0, false);                      \
  }
#define SGL_UNIFORM_ARGS_1 v0
#define SGL_UNIFORM_ARGS_2 v0, v1
#define SGL_UNIFORM_ARGS_3 v0, v1, v2
#define SGL_UNIFORM_ARGS_4 v0, v1, v2, v3
SGL_UNIFORM_F(1, GLfloat v0)
SGL_UNIFORM_F(2, GLfloat v0, GLfloat v1)
SGL_UNIFORM_F(3, GLfloat v0, GLfloat v1, GLfloat v2)
SGL_UNIFORM_F(4, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3)
SGL_UNIFORM_I(1, GLint v0)
SGL_UNIFORM_I(2, GLint v0, GLint v1)
SGL_UNIFORM_I(3, GLint v0, GLint v1, GLint v2)
SGL_UNIFORM_I(4, GLint v0, GLint v1, GLint v2, GLint v3)

#define SGL_UNIFORM_MATRIX(NAME, C, R)                                                              \
  void glUniformMatrix##NAME##fv(GLint loc, GLsizei count, GLboolean transpose, const GLfloat* v) { \
    SGL_DLIST_COPY(GLfloat, v, count > 0 ? count * C * R : 0,                                       \
                   glUniformMatrix##NAME##fv(loc, count, transpose, dl_data_));                     \
    set_uniform(loc, count, 0, UniformKind::kMatrix, v, nullptr, C, R, transpose != GL_FALSE);      \
  }
SGL_UNIFORM_MATRIX(2, 2, 2)
SGL_UNIFORM_MATRIX(3, 3, 3)
SGL_UNIFORM_MATRIX(4, 4, 4)
SGL_UNIFORM_MATRIX(2x3, 2, 3)
SGL_UNIFORM_MATRIX(3x2, 3, 2)
SGL_UNIFORM_MATRIX(2x4, 2, 4)
SGL_UNIFORM_MATRIX(4x2, 4, 2)
SGL_UNIFORM_MATRIX(3x4, 3, 4)
SGL_UNIFORM_MATRIX(4x3, 4, 3)

static bool uniform_for_get(Context* ctx, GLuint program, GLint loc, const float** data,
                            const glsl::UniformInfo** info) {
  ProgramObject* p = find_program(ctx, program);
  if (!p) return false;
  if (!p->linked) {
    set_error(ctx, GL_INVALID_OPERATION);
    return false;
  }
  if (loc < 0 || size_t(loc) >= p->locations.size()) {
    set_error(ctx, GL_INVALID_OPERATION);
    return false;
  }
  const UniformLocation& l = p->locations[size_t(loc)];
  *info = &p->exe->uniforms[size_t(l.uniform)];
  *data = p->uniforms.data() + (*info)->offset + l.element * (*info)->type.size();
  return true;
}

void glGetUniformfv(GLuint program, GLint loc, GLfloat* params) {
  SGL_OUTSIDE_BEGIN();
  const float* d;
  const glsl::UniformInfo* u;
  if (!uniform_for_get(ctx, program, loc, &d, &u)) return;
  for (int k = 0; k < u->type.size(); ++k) params[k] = d[k];
}

void glGetUniformiv(GLuint program, GLint loc, GLint* params) {
  SGL_OUTSIDE_BEGIN();
  const float* d;
  const glsl::UniformInfo* u;
  if (!uniform_for_get(ctx, program, loc, &d, &u)) return;
  for (int k = 0; k < u->type.size(); ++k) params[k] = GLint(d[k]);
}

// ---- generic vertex attributes ------------------------------------------------

static void set_attrib(GLuint index, float x, float y, float z, float w) {
  SGL_GET_CTX();
  if (index >= GLuint(glsl::kMaxVertexAttribs)) SGL_ERROR(GL_INVALID_VALUE, );
  if (index == 0) {  // generic attribute 0 is the vertex (GL 2.1 2.7)
    glVertex4f(x, y, z, w);
    return;
  }
  if (dlist_active(ctx)) {
    dlist_record(ctx, [=]() { set_attrib(index, x, y, z, w); });
    return;
  }
  shader_state(ctx).attrib[index].current = vec4(x, y, z, w);
}

void glVertexAttrib1f(GLuint i, GLfloat x) { set_attrib(i, x, 0, 0, 1); }
void glVertexAttrib2f(GLuint i, GLfloat x, GLfloat y) { set_attrib(i, x, y, 0, 1); }
void glVertexAttrib3f(GLuint i, GLfloat x, GLfloat y, GLfloat z) { set_attrib(i, x, y, z, 1); }
void glVertexAttrib4f(GLuint i, GLfloat x, GLfloat y, GLfloat z, GLfloat w) { set_attrib(i, x, y, z, w); }
void glVertexAttrib1d(GLuint i, GLdouble x) { set_attrib(i, float(x), 0, 0, 1); }
void glVertexAttrib2d(GLuint i, GLdouble x, GLdouble y) { set_attrib(i, float(x), float(y), 0, 1); }
void glVertexAttrib3d(GLuint i, GLdouble x, GLdouble y, GLdouble z) { set_attrib(i, float(x), float(y), float(z), 1); }
void glVertexAttrib4d(GLuint i, GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  set_attrib(i, float(x), float(y), float(z), float(w));
}
void glVertexAttrib1s(GLuint i, GLshort x) { set_attrib(i, x, 0, 0, 1); }
void glVertexAttrib2s(GLuint i, GLshort x, GLshort y) { set_attrib(i, x, y, 0, 1); }
void glVertexAttrib3s(GLuint i, GLshort x, GLshort y, GLshort z) { set_attrib(i, x, y, z, 1); }
void glVertexAttrib4s(GLuint i, GLshort x, GLshort y, GLshort z, GLshort w) { set_attrib(i, x, y, z, w); }
void glVertexAttrib1fv(GLuint i, const GLfloat* v) { set_attrib(i, v[0], 0, 0, 1); }
void glVertexAttrib2fv(GLuint i, const GLfloat* v) { set_attrib(i, v[0], v[1], 0, 1); }
void glVertexAttrib3fv(GLuint i, const GLfloat* v) { set_attrib(i, v[0], v[1], v[2], 1); }
void glVertexAttrib4fv(GLuint i, const GLfloat* v) { set_attrib(i, v[0], v[1], v[2], v[3]); }
void glVertexAttrib1dv(GLuint i, const GLdouble* v) { set_attrib(i, float(v[0]), 0, 0, 1); }
void glVertexAttrib2dv(GLuint i, const GLdouble* v) { set_attrib(i, float(v[0]), float(v[1]), 0, 1); }
void glVertexAttrib3dv(GLuint i, const GLdouble* v) { set_attrib(i, float(v[0]), float(v[1]), float(v[2]), 1); }
void glVertexAttrib4dv(GLuint i, const GLdouble* v) {
  set_attrib(i, float(v[0]), float(v[1]), float(v[2]), float(v[3]));
}
void glVertexAttrib1sv(GLuint i, const GLshort* v) { set_attrib(i, v[0], 0, 0, 1); }
void glVertexAttrib2sv(GLuint i, const GLshort* v) { set_attrib(i, v[0], v[1], 0, 1); }
void glVertexAttrib3sv(GLuint i, const GLshort* v) { set_attrib(i, v[0], v[1], v[2], 1); }
void glVertexAttrib4sv(GLuint i, const GLshort* v) { set_attrib(i, v[0], v[1], v[2], v[3]); }
void glVertexAttrib4bv(GLuint i, const GLbyte* v) { set_attrib(i, v[0], v[1], v[2], v[3]); }
void glVertexAttrib4iv(GLuint i, const GLint* v) { set_attrib(i, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
void glVertexAttrib4ubv(GLuint i, const GLubyte* v) { set_attrib(i, v[0], v[1], v[2], v[3]); }
void glVertexAttrib4usv(GLuint i, const GLushort* v) { set_attrib(i, v[0], v[1], v[2], v[3]); }
void glVertexAttrib4uiv(GLuint i, const GLuint* v) {
  set_attrib(i, float(v[0]), float(v[1]), float(v[2]), float(v[3]));
}
// normalized forms (GL 2.1 table 2.9)
static float nb(GLbyte c) { return (2.0f * c + 1.0f) / 255.0f; }
static float ns(GLshort c) { return (2.0f * c + 1.0f) / 65535.0f; }
static float ni(GLint c) { return float((2.0 * c + 1.0) / 4294967295.0); }
void glVertexAttrib4Nbv(GLuint i, const GLbyte* v) { set_attrib(i, nb(v[0]), nb(v[1]), nb(v[2]), nb(v[3])); }
void glVertexAttrib4Nsv(GLuint i, const GLshort* v) { set_attrib(i, ns(v[0]), ns(v[1]), ns(v[2]), ns(v[3])); }
void glVertexAttrib4Niv(GLuint i, const GLint* v) { set_attrib(i, ni(v[0]), ni(v[1]), ni(v[2]), ni(v[3])); }
void glVertexAttrib4Nub(GLuint i, GLubyte x, GLubyte y, GLubyte z, GLubyte w) {
  set_attrib(i, x / 255.0f, y / 255.0f, z / 255.0f, w / 255.0f);
}
void glVertexAttrib4Nubv(GLuint i, const GLubyte* v) {
  set_attrib(i, v[0] / 255.0f, v[1] / 255.0f, v[2] / 255.0f, v[3] / 255.0f);
}
void glVertexAttrib4Nusv(GLuint i, const GLushort* v) {
  set_attrib(i, v[0] / 65535.0f, v[1] / 65535.0f, v[2] / 65535.0f, v[3] / 65535.0f);
}
void glVertexAttrib4Nuiv(GLuint i, const GLuint* v) {
  set_attrib(i, float(v[0] / 4294967295.0), float(v[1] / 4294967295.0), float(v[2] / 4294967295.0),
             float(v[3] / 4294967295.0));
}

void glVertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                           const void* pointer) {
  SGL_OUTSIDE_BEGIN();
  if (index >= GLuint(glsl::kMaxVertexAttribs)) SGL_ERROR(GL_INVALID_VALUE, );
  if ((size < 1 || size > 4) && size != GL_BGRA) SGL_ERROR(GL_INVALID_VALUE, );
  if (stride < 0) SGL_ERROR(GL_INVALID_VALUE, );
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
    case GL_DOUBLE: break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  // ARB_vertex_array_bgra: GL_BGRA takes normalized unsigned bytes only
  if (size == GL_BGRA && (type != GL_UNSIGNED_BYTE || !normalized)) SGL_ERROR(GL_INVALID_OPERATION, );
  GenericAttrib& a = shader_state(ctx).attrib[index];
  a.array.bgra = size == GL_BGRA;
  a.array.size = a.array.bgra ? 4 : size;
  a.array.type = type;
  a.array.stride = stride;
  a.array.pointer = pointer;
  a.normalized = normalized != GL_FALSE;
  bind_array_pointer(ctx, &a.array, pointer);  // an offset into the bound GL_ARRAY_BUFFER
}

void glEnableVertexAttribArray(GLuint index) {
  SGL_OUTSIDE_BEGIN();
  if (index >= GLuint(glsl::kMaxVertexAttribs)) SGL_ERROR(GL_INVALID_VALUE, );
  shader_state(ctx).attrib[index].array.enabled = true;
}

void glDisableVertexAttribArray(GLuint index) {
  SGL_OUTSIDE_BEGIN();
  if (index >= GLuint(glsl::kMaxVertexAttribs)) SGL_ERROR(GL_INVALID_VALUE, );
  shader_state(ctx).attrib[index].array.enabled = false;
}

static bool vertex_attrib_query(Context* ctx, GLuint index, GLenum pname, double* out) {
  if (index >= GLuint(glsl::kMaxVertexAttribs)) {
    set_error(ctx, GL_INVALID_VALUE);
    return false;
  }
  const GenericAttrib& a = shader_state(ctx).attrib[index];
  switch (pname) {
    case GL_VERTEX_ATTRIB_ARRAY_ENABLED: out[0] = a.array.enabled; return true;
    case GL_VERTEX_ATTRIB_ARRAY_SIZE: out[0] = a.array.bgra ? GL_BGRA : a.array.size; return true;
    case GL_VERTEX_ATTRIB_ARRAY_STRIDE: out[0] = a.array.stride; return true;
    case GL_VERTEX_ATTRIB_ARRAY_TYPE: out[0] = a.array.type; return true;
    case GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: out[0] = a.normalized; return true;
    case GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: out[0] = a.array.buffer; return true;
    case GL_CURRENT_VERTEX_ATTRIB:
      if (index == 0) {
        set_error(ctx, GL_INVALID_OPERATION);
        return false;
      }
      for (int k = 0; k < 4; ++k) out[k] = a.current[k];
      return true;
    default: set_error(ctx, GL_INVALID_ENUM); return false;
  }
}

void glGetVertexAttribdv(GLuint index, GLenum pname, GLdouble* params) {
  SGL_OUTSIDE_BEGIN();
  double v[4];
  if (!vertex_attrib_query(ctx, index, pname, v)) return;
  for (int k = 0; k < (pname == GL_CURRENT_VERTEX_ATTRIB ? 4 : 1); ++k) params[k] = v[k];
}
void glGetVertexAttribfv(GLuint index, GLenum pname, GLfloat* params) {
  SGL_OUTSIDE_BEGIN();
  double v[4];
  if (!vertex_attrib_query(ctx, index, pname, v)) return;
  for (int k = 0; k < (pname == GL_CURRENT_VERTEX_ATTRIB ? 4 : 1); ++k) params[k] = GLfloat(v[k]);
}
void glGetVertexAttribiv(GLuint index, GLenum pname, GLint* params) {
  SGL_OUTSIDE_BEGIN();
  double v[4];
  if (!vertex_attrib_query(ctx, index, pname, v)) return;
  for (int k = 0; k < (pname == GL_CURRENT_VERTEX_ATTRIB ? 4 : 1); ++k) params[k] = GLint(std::lround(v[k]));
}
void glGetVertexAttribPointerv(GLuint index, GLenum pname, void** pointer) {
  SGL_OUTSIDE_BEGIN();
  if (index >= GLuint(glsl::kMaxVertexAttribs)) SGL_ERROR(GL_INVALID_VALUE, );
  if (pname != GL_VERTEX_ATTRIB_ARRAY_POINTER) SGL_ERROR(GL_INVALID_ENUM, );
  const ArrayState& a = shader_state(ctx).attrib[index].array;
  *pointer = const_cast<void*>(a.buffer ? a.offset : a.pointer);
}

void glDrawBuffers(GLsizei n, const GLenum* bufs) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0 || n > 1) SGL_ERROR(GL_INVALID_VALUE, );  // GL_MAX_DRAW_BUFFERS is 1
  if (n == 1) glDrawBuffer(bufs[0]);
}

}  // extern "C"
