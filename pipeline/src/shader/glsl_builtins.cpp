#include "shader/glsl_builtins.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "texture/texture_sample.h"

namespace sgl::glsl {
namespace {

const char* const kNames[] = {
#define SGL_GLSL_BUILTIN(name) #name,
#include "shader/glsl_builtin_list.inc"
#undef SGL_GLSL_BUILTIN
};

bool gen_float(const Type& t) { return t.base == Base::kFloat && t.cols == 1 && !t.array; }
bool float_scalar(const Type& t) { return t == scalar_type(Base::kFloat); }
bool vec_of(const Type& t, Base b) { return t.base == b && t.rows > 1 && t.cols == 1 && !t.array; }

struct TextureFn {
  int id;
  GLenum sampler;
  int coord;  // coordinate components
  bool proj, lod;
};
const TextureFn kTextureFns[] = {
    {kFn_texture1D, GL_SAMPLER_1D, 1, false, false},
    {kFn_texture1DProj, GL_SAMPLER_1D, 2, true, false},  // also vec4
    {kFn_texture1DLod, GL_SAMPLER_1D, 1, false, true},
    {kFn_texture1DProjLod, GL_SAMPLER_1D, 2, true, true},
    {kFn_texture2D, GL_SAMPLER_2D, 2, false, false},
    {kFn_texture2DProj, GL_SAMPLER_2D, 3, true, false},  // also vec4
    {kFn_texture2DLod, GL_SAMPLER_2D, 2, false, true},
    {kFn_texture2DProjLod, GL_SAMPLER_2D, 3, true, true},
    {kFn_texture3D, GL_SAMPLER_3D, 3, false, false},
    {kFn_texture3DProj, GL_SAMPLER_3D, 4, true, false},
    {kFn_texture3DLod, GL_SAMPLER_3D, 3, false, true},
    {kFn_texture3DProjLod, GL_SAMPLER_3D, 4, true, true},
    {kFn_textureCube, GL_SAMPLER_CUBE, 3, false, false},
    {kFn_textureCubeLod, GL_SAMPLER_CUBE, 3, false, true},
    {kFn_shadow1D, GL_SAMPLER_1D_SHADOW, 3, false, false},
    {kFn_shadow2D, GL_SAMPLER_2D_SHADOW, 3, false, false},
    {kFn_shadow1DProj, GL_SAMPLER_1D_SHADOW, 4, true, false},
    {kFn_shadow2DProj, GL_SAMPLER_2D_SHADOW, 4, true, false},
    {kFn_shadow1DLod, GL_SAMPLER_1D_SHADOW, 3, false, true},
    {kFn_shadow2DLod, GL_SAMPLER_2D_SHADOW, 3, false, true},
    {kFn_shadow1DProjLod, GL_SAMPLER_1D_SHADOW, 4, true, true},
    {kFn_shadow2DProjLod, GL_SAMPLER_2D_SHADOW, 4, true, true},
};

const TextureFn* texture_fn(int id) {
  for (const TextureFn& f : kTextureFns)
    if (f.id == id) return &f;
  return nullptr;
}

// GLSL 1.30's texture functions (8.7), overloaded on the sampler type:
// where each takes its level of detail, offset and gradients.
struct SamplerFn {
  int id;
  bool proj;
  int lod_arg;     // the explicit level of detail (-1: none)
  int offset_arg;  // the constant texel offset (-1: none)
  int bias_arg;    // the optional bias, fragment shaders only (-1: none)
  bool grad;       // dPdx, dPdy at arguments 2 and 3
};
const SamplerFn kSamplerFns[] = {
    {kFn_texture, false, -1, -1, 2, false},
    {kFn_textureProj, true, -1, -1, 2, false},
    {kFn_textureLod, false, 2, -1, -1, false},
    {kFn_textureOffset, false, -1, 2, 3, false},
    {kFn_textureProjOffset, true, -1, 2, 3, false},
    {kFn_textureLodOffset, false, 2, 3, -1, false},
    {kFn_textureProjLodOffset, true, 2, 3, -1, false},
    {kFn_textureGrad, false, -1, -1, -1, true},
};

const SamplerFn* sampler_fn(int id) {
  for (const SamplerFn& f : kSamplerFns)
    if (f.id == id) return &f;
  return nullptr;
}

bool is_glsl130_function(int id) { return id >= kFn_texture && id <= kFn_textureSize; }

// A sampler type's coordinate components (the depth reference included),
// its spatial dimensions (offsets, gradients, texelFetch, textureSize).
int sampler_coords(GLenum s) { return s == GL_SAMPLER_1D ? 1 : s == GL_SAMPLER_2D ? 2 : 3; }
int sampler_dims(GLenum s) {
  switch (s) {
    case GL_SAMPLER_1D:
    case GL_SAMPLER_1D_SHADOW: return 1;
    case GL_SAMPLER_3D: return 3;
    default: return 2;  // 2D, 2D shadow, cube
  }
}
bool int_of(const Type& t, int n) { return t.base == Base::kInt && t.cols == 1 && !t.array && t.rows == n; }
bool float_of(const Type& t, int n) { return t.base == Base::kFloat && t.cols == 1 && !t.array && t.rows == n; }

bool sampler_fn_signature(int id, const std::vector<Type>& a, ShaderStage stage, Type* r) {
  const size_t n = a.size();
  if (n < 2 || a[0].base != Base::kSampler || a[0].array) return false;
  const GLenum smp = a[0].sampler;
  const bool cube = smp == GL_SAMPLER_CUBE;
  const int dims = sampler_dims(smp);
  if (id == kFn_textureSize) {
    if (n != 2 || !int_of(a[1], 1)) return false;
    *r = dims == 1 ? scalar_type(Base::kInt) : vector_type(Base::kInt, dims);
    return true;
  }
  if (id == kFn_texelFetch) {
    const bool fetchable = smp == GL_SAMPLER_1D || smp == GL_SAMPLER_2D || smp == GL_SAMPLER_3D;
    if (!fetchable || n != 3 || !int_of(a[1], dims) || !int_of(a[2], 1)) return false;
    *r = vector_type(Base::kFloat, 4);
    return true;
  }
  const SamplerFn* f = sampler_fn(id);
  if (!f) return false;
  if ((f->proj || f->offset_arg >= 0) && cube) return false;
  // the coordinates: P, or with proj P and q (1D: vec2 or vec4, 2D: vec3 or vec4, the rest vec4)
  const int want = sampler_coords(smp);
  const bool shadow = smp == GL_SAMPLER_1D_SHADOW || smp == GL_SAMPLER_2D_SHADOW;
  bool coord_ok =
      f->proj ? (float_of(a[1], 4) || (!shadow && want < 3 && float_of(a[1], want + 1))) : float_of(a[1], want);
  if (!coord_ok) return false;
  size_t fixed = 2;
  if (f->grad) {
    fixed = 4;
    if (n != 4 || !float_of(a[2], dims == 1 ? 1 : (cube ? 3 : dims)) || a[3] != a[2]) return false;
  }
  if (f->lod_arg >= 0) {
    fixed = std::max<size_t>(fixed, size_t(f->lod_arg) + 1);
    if (n <= size_t(f->lod_arg) || !float_scalar(a[size_t(f->lod_arg)])) return false;
  }
  if (f->offset_arg >= 0) {
    fixed = std::max<size_t>(fixed, size_t(f->offset_arg) + 1);
    if (n <= size_t(f->offset_arg) || !int_of(a[size_t(f->offset_arg)], dims)) return false;
  }
  const bool bias = f->bias_arg >= 0 && n == fixed + 1 && stage == ShaderStage::kFragment;
  if (n != fixed && !bias) return false;
  if (bias && !float_scalar(a[size_t(f->bias_arg)])) return false;
  *r = vector_type(Base::kFloat, 4);
  return true;
}

}  // namespace

int builtin_function_id(const std::string& name, int version) {
  for (int i = 0; i < kBuiltinFnCount; ++i)
    if (name == builtin_function_name(i)) return is_glsl130_function(i) && version < 130 ? -1 : i;
  return -1;
}

int builtin_offset_argument(int id) {
  const SamplerFn* f = sampler_fn(id);
  return f ? f->offset_arg : -1;
}

const char* builtin_function_name(int id) { return id == kFn_not_ ? "not" : kNames[id]; }

bool builtin_takes_float(int id) {
  switch (id) {
    case kFn_lessThan:
    case kFn_lessThanEqual:
    case kFn_greaterThan:
    case kFn_greaterThanEqual:
    case kFn_equal:
    case kFn_notEqual:
    case kFn_any:
    case kFn_all:
    case kFn_not_: return false;
    default: return !is_glsl130_function(id);  // 1.30: offsets, texel and level numbers stay int
  }
}

bool builtin_is_pure(int id) {
  return !texture_fn(id) && !is_glsl130_function(id) && id != kFn_dFdx && id != kFn_dFdy && id != kFn_fwidth &&
         id != kFn_noise1 && id != kFn_noise2 && id != kFn_noise3 && id != kFn_noise4;
}

bool builtin_signature(int id, const std::vector<Type>& a, ShaderStage stage, Type* r) {
  const size_t n = a.size();
  const Type f = scalar_type(Base::kFloat);
  if (is_glsl130_function(id)) return sampler_fn_signature(id, a, stage, r);
  if (const TextureFn* tf = texture_fn(id)) {
    if (tf->lod && stage != ShaderStage::kVertex) return false;  // Lod: vertex shaders only (GLSL 1.20 8.7)
    size_t want = tf->lod ? 3 : 2;
    bool bias = !tf->lod && n == 3 && stage == ShaderStage::kFragment;
    if (n != want && !bias) return false;
    if (a[0].base != Base::kSampler || a[0].sampler != tf->sampler || a[0].array) return false;
    int c = a[1].base == Base::kFloat && a[1].cols == 1 && !a[1].array ? a[1].rows : 0;
    bool ok = c == tf->coord || (tf->proj && c == 4 && (tf->sampler == GL_SAMPLER_1D || tf->sampler == GL_SAMPLER_2D));
    if (!ok) return false;
    if (n == 3 && !float_scalar(a[2])) return false;
    *r = vector_type(Base::kFloat, 4);
    return true;
  }
  auto same = [&](size_t k) {
    for (size_t i = 1; i < k; ++i)
      if (a[i] != a[0]) return false;
    return true;
  };
  switch (id) {
    case kFn_radians:
    case kFn_degrees:
    case kFn_sin:
    case kFn_cos:
    case kFn_tan:
    case kFn_asin:
    case kFn_acos:
    case kFn_exp:
    case kFn_log:
    case kFn_exp2:
    case kFn_log2:
    case kFn_sqrt:
    case kFn_inversesqrt:
    case kFn_abs:
    case kFn_sign:
    case kFn_floor:
    case kFn_ceil:
    case kFn_fract:
    case kFn_normalize:
      if (n != 1 || !gen_float(a[0])) return false;
      *r = a[0];
      return true;
    case kFn_dFdx:
    case kFn_dFdy:
    case kFn_fwidth:
      if (stage != ShaderStage::kFragment || n != 1 || !gen_float(a[0])) return false;
      *r = a[0];
      return true;
    case kFn_atan:
      if (n == 1 && gen_float(a[0])) {
        *r = a[0];
        return true;
      }
      [[fallthrough]];
    case kFn_pow:
      if (n != 2 || !gen_float(a[0]) || !same(2)) return false;
      *r = a[0];
      return true;
    case kFn_mod:
    case kFn_min:
    case kFn_max:
      if (n != 2 || !gen_float(a[0]) || !(a[1] == a[0] || float_scalar(a[1]))) return false;
      *r = a[0];
      return true;
    case kFn_clamp:
      if (n != 3 || !gen_float(a[0]) || !((a[1] == a[0] && a[2] == a[0]) || (float_scalar(a[1]) && float_scalar(a[2]))))
        return false;
      *r = a[0];
      return true;
    case kFn_mix:
      if (n != 3 || !gen_float(a[0]) || a[1] != a[0] || !(a[2] == a[0] || float_scalar(a[2]))) return false;
      *r = a[0];
      return true;
    case kFn_step:
      if (n != 2 || !gen_float(a[1]) || !(a[0] == a[1] || float_scalar(a[0]))) return false;
      *r = a[1];
      return true;
    case kFn_smoothstep:
      if (n != 3 || !gen_float(a[2]) || !((a[0] == a[2] && a[1] == a[2]) || (float_scalar(a[0]) && float_scalar(a[1]))))
        return false;
      *r = a[2];
      return true;
    case kFn_length:
      if (n != 1 || !gen_float(a[0])) return false;
      *r = f;
      return true;
    case kFn_distance:
    case kFn_dot:
      if (n != 2 || !gen_float(a[0]) || !same(2)) return false;
      *r = f;
      return true;
    case kFn_cross:
      if (n != 2 || a[0] != vector_type(Base::kFloat, 3) || !same(2)) return false;
      *r = a[0];
      return true;
    case kFn_faceforward:
      if (n != 3 || !gen_float(a[0]) || !same(3)) return false;
      *r = a[0];
      return true;
    case kFn_reflect:
      if (n != 2 || !gen_float(a[0]) || !same(2)) return false;
      *r = a[0];
      return true;
    case kFn_refract:
      if (n != 3 || !gen_float(a[0]) || a[1] != a[0] || !float_scalar(a[2])) return false;
      *r = a[0];
      return true;
    case kFn_matrixCompMult:
      if (n != 2 || !a[0].is_matrix() || !same(2)) return false;
      *r = a[0];
      return true;
    case kFn_outerProduct:
      if (n != 2 || !vec_of(a[0], Base::kFloat) || !vec_of(a[1], Base::kFloat)) return false;
      *r = matrix_type(a[1].rows, a[0].rows);
      return true;
    case kFn_transpose:
      if (n != 1 || !a[0].is_matrix()) return false;
      *r = matrix_type(a[0].rows, a[0].cols);
      return true;
    case kFn_lessThan:
    case kFn_lessThanEqual:
    case kFn_greaterThan:
    case kFn_greaterThanEqual:
      if (n != 2 || !(vec_of(a[0], Base::kFloat) || vec_of(a[0], Base::kInt)) || !same(2)) return false;
      *r = vector_type(Base::kBool, a[0].rows);
      return true;
    case kFn_equal:
    case kFn_notEqual:
      if (n != 2 || !a[0].is_vector() || !same(2)) return false;
      *r = vector_type(Base::kBool, a[0].rows);
      return true;
    case kFn_any:
    case kFn_all:
      if (n != 1 || !vec_of(a[0], Base::kBool)) return false;
      *r = scalar_type(Base::kBool);
      return true;
    case kFn_not_:
      if (n != 1 || !vec_of(a[0], Base::kBool)) return false;
      *r = a[0];
      return true;
    case kFn_noise1:
    case kFn_noise2:
    case kFn_noise3:
    case kFn_noise4:
      if (n != 1 || !gen_float(a[0])) return false;
      *r = id == kFn_noise1 ? f : vector_type(Base::kFloat, id - kFn_noise1 + 1);
      return true;
    default: return false;
  }
}

namespace {

float fn1(int id, float x) {
  switch (id) {
    case kFn_radians: return x * 0.017453292519943295f;
    case kFn_degrees: return x * 57.29577951308232f;
    case kFn_sin: return std::sin(x);
    case kFn_cos: return std::cos(x);
    case kFn_tan: return std::tan(x);
    case kFn_asin: return std::asin(x);
    case kFn_acos: return std::acos(x);
    case kFn_atan: return std::atan(x);
    case kFn_exp: return std::exp(x);
    case kFn_log: return std::log(x);
    case kFn_exp2: return std::exp2(x);
    case kFn_log2: return std::log2(x);
    case kFn_sqrt: return std::sqrt(x);
    case kFn_inversesqrt: return 1.0f / std::sqrt(x);
    case kFn_abs: return std::fabs(x);
    case kFn_sign: return x > 0.0f ? 1.0f : x < 0.0f ? -1.0f : 0.0f;
    case kFn_floor: return std::floor(x);
    case kFn_ceil: return std::ceil(x);
    case kFn_fract: return x - std::floor(x);
    default: return 0.0f;
  }
}

float dotn(const float* a, const float* b, int n) {
  float s = 0.0f;
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

int target_of(GLenum sampler) {
  switch (sampler) {
    case GL_SAMPLER_1D:
    case GL_SAMPLER_1D_SHADOW: return kTex1D;
    case GL_SAMPLER_2D:
    case GL_SAMPLER_2D_SHADOW: return kTex2D;
    case GL_SAMPLER_3D: return kTex3D;
    default: return kTexCube;
  }
}

// What one lookup asks: the sampler type, its coordinates (q last with
// proj), and where given the level of detail, the bias, texel offsets and
// gradients.
struct Lookup {
  GLenum sampler;
  const float* c;
  int cn;
  bool proj;
  const float* lod = nullptr;
  float bias = 0.0f;
  const float* offset = nullptr;  // as floats (values are stored so)
  const float* grad_x = nullptr;
  const float* grad_y = nullptr;
  int grad_n = 0;
};

// A texture lookup: coordinates divided by q, the level of detail from
// the neighbour runs' coordinates (Invocation's records), the gradients or
// the given lod.
void texture_lookup(const Lookup& L, const float* sampler_value, Invocation* inv, float* out) {
  const float* c = L.c;
  const int cn = L.cn;
  float s = c[0], t = cn > 1 ? c[1] : 0.0f, r = cn > 2 ? c[2] : 0.0f;
  if (L.proj) {
    float q = c[cn - 1];
    s /= q;
    t /= q;
    r /= q;
    if (L.sampler == GL_SAMPLER_1D_SHADOW || L.sampler == GL_SAMPLER_2D_SHADOW) r = c[2] / q;
  }
  if (L.sampler == GL_SAMPLER_1D_SHADOW) t = 0.0f;
  out[0] = out[1] = out[2] = 0.0f;
  out[3] = 1.0f;
  if (!inv) return;
  if (inv->probe) {
    if (inv->record) inv->record->insert(inv->record->end(), {s, t, r});
    return;
  }
  float deriv[6] = {0, 0, 0, 0, 0, 0};
  const size_t k = inv->cursor;
  inv->cursor += 3;
  if (L.grad_x) {
    for (int i = 0; i < L.grad_n && i < 3; ++i) {
      deriv[i] = L.grad_x[i];
      deriv[3 + i] = L.grad_y[i];
    }
  } else if (inv->dx && inv->dy && inv->dx->size() >= k + 3 && inv->dy->size() >= k + 3) {
    const float mine[3] = {s, t, r};
    for (int i = 0; i < 3; ++i) {
      deriv[i] = (*inv->dx)[k + size_t(i)] - mine[i];
      deriv[3 + i] = (*inv->dy)[k + size_t(i)] - mine[i];
    }
  }
  if (!inv->samplers) return;
  const int slot = inv->samplers->slot_of(int(sampler_value[0]));  // the sampler's value: an image unit
  if (slot < 0) return;
  const int target = target_of(L.sampler);
  const TextureObject* obj = inv->samplers->tex[slot][target];
  if (!obj) return;
  const TextureParams& sp = *inv->samplers->params[slot][target];
  float lambda;
  if (L.lod) {
    lambda = std::clamp(*L.lod, sp.min_lod, sp.max_lod);
  } else {
    float bias = inv->samplers->lod_bias[slot] + L.bias;
    lambda = texture_lod(*obj, sp, target, deriv, bias);
  }
  Vec4 v;
  if (L.offset) {
    const int off[3] = {int(L.offset[0]), sampler_dims(L.sampler) > 1 ? int(L.offset[1]) : 0,
                        sampler_dims(L.sampler) > 2 ? int(L.offset[2]) : 0};
    v = sample_texture_offset(*obj, sp, target, s, t, r, lambda, off);
  } else {
    v = sample_texture(*obj, sp, target, s, t, r, lambda);
  }
  std::memcpy(out, v.v, sizeof(float) * 4);
}

// The texture a sampler value reads for its type, or null.
const TextureObject* sampler_texture(GLenum sampler, const float* sampler_value, const Invocation* inv) {
  if (!inv || inv->probe || !inv->samplers) return nullptr;
  const int slot = inv->samplers->slot_of(int(sampler_value[0]));
  return slot < 0 ? nullptr : inv->samplers->tex[slot][target_of(sampler)];
}

// An int argument held as a float, as an int (clamped: float(2^31 - 1) is 2^31).
int int_arg(float v) { return std::isfinite(v) ? int(std::clamp(double(v), -2147483648.0, 2147483647.0)) : 0; }

void eval_sampler_fn(int id, const BuiltinArgs& a, Invocation* inv, float* out) {
  const GLenum smp = a.t[0].sampler;
  if (id == kFn_textureSize) {
    int size[3] = {0, 0, 0};
    if (const TextureObject* obj = sampler_texture(smp, a.v[0], inv))
      texture_level_size(*obj, int_arg(a.v[1][0]), size);
    for (int k = 0; k < sampler_dims(smp); ++k) out[k] = float(size[k]);
    return;
  }
  if (id == kFn_texelFetch) {
    out[0] = out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    const TextureObject* obj = sampler_texture(smp, a.v[0], inv);
    if (!obj) return;
    const int dims = sampler_dims(smp);
    const float* p = a.v[1];
    Vec4 v = fetch_texel(*obj, target_of(smp), int_arg(a.v[2][0]), int_arg(p[0]), dims > 1 ? int_arg(p[1]) : 0,
                         dims > 2 ? int_arg(p[2]) : 0);
    std::memcpy(out, v.v, sizeof(float) * 4);
    return;
  }
  const SamplerFn& f = *sampler_fn(id);
  Lookup L{smp, a.v[1], a.t[1].rows, f.proj};
  if (f.lod_arg >= 0) L.lod = a.v[f.lod_arg];
  if (f.offset_arg >= 0) L.offset = a.v[f.offset_arg];
  if (f.bias_arg >= 0 && a.n > f.bias_arg) L.bias = a.v[f.bias_arg][0];
  if (f.grad) {
    L.grad_x = a.v[2];
    L.grad_y = a.v[3];
    L.grad_n = a.t[2].rows;
  }
  texture_lookup(L, a.v[0], inv, out);
}

}  // namespace

void eval_builtin(int id, const BuiltinArgs& a, const Type& rt, Invocation* inv, float* out) {
  const int n = rt.size();
  const int an = a.t[0].size();
  auto arg = [&](int i, int k) { return a.t[i].size() == 1 ? a.v[i][0] : a.v[i][k]; };
  if (is_glsl130_function(id)) {
    eval_sampler_fn(id, a, inv, out);
    return;
  }
  if (const TextureFn* tf = texture_fn(id)) {
    Lookup L{tf->sampler, a.v[1], a.t[1].rows, tf->proj};
    if (tf->lod) L.lod = a.v[2];
    else if (a.n == 3) L.bias = a.v[2][0];
    texture_lookup(L, a.v[0], inv, out);
    return;
  }
  switch (id) {
    case kFn_radians:
    case kFn_degrees:
    case kFn_sin:
    case kFn_cos:
    case kFn_tan:
    case kFn_asin:
    case kFn_acos:
    case kFn_exp:
    case kFn_log:
    case kFn_exp2:
    case kFn_log2:
    case kFn_sqrt:
    case kFn_inversesqrt:
    case kFn_abs:
    case kFn_sign:
    case kFn_floor:
    case kFn_ceil:
    case kFn_fract:
      for (int k = 0; k < n; ++k) out[k] = fn1(id, a.v[0][k]);
      return;
    case kFn_atan:
      for (int k = 0; k < n; ++k) out[k] = a.n == 2 ? std::atan2(a.v[0][k], a.v[1][k]) : std::atan(a.v[0][k]);
      return;
    case kFn_pow:
      for (int k = 0; k < n; ++k) out[k] = std::pow(a.v[0][k], a.v[1][k]);
      return;
    case kFn_mod:
      for (int k = 0; k < n; ++k) {
        float y = arg(1, k);
        out[k] = a.v[0][k] - y * std::floor(a.v[0][k] / y);
      }
      return;
    case kFn_min:
      for (int k = 0; k < n; ++k) out[k] = arg(1, k) < a.v[0][k] ? arg(1, k) : a.v[0][k];
      return;
    case kFn_max:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] < arg(1, k) ? arg(1, k) : a.v[0][k];
      return;
    case kFn_clamp:
      for (int k = 0; k < n; ++k) {
        float x = a.v[0][k], lo = arg(1, k), hi = arg(2, k);
        x = x < lo ? lo : x;
        out[k] = hi < x ? hi : x;
      }
      return;
    case kFn_mix:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] * (1.0f - arg(2, k)) + a.v[1][k] * arg(2, k);
      return;
    case kFn_step:
      for (int k = 0; k < n; ++k) out[k] = a.v[1][k] < arg(0, k) ? 0.0f : 1.0f;
      return;
    case kFn_smoothstep:
      for (int k = 0; k < n; ++k) {
        float e0 = arg(0, k), e1 = arg(1, k);
        float t = std::clamp((a.v[2][k] - e0) / (e1 - e0), 0.0f, 1.0f);
        out[k] = t * t * (3.0f - 2.0f * t);
      }
      return;
    case kFn_length: out[0] = std::sqrt(dotn(a.v[0], a.v[0], an)); return;
    case kFn_distance: {
      float d[4];
      for (int k = 0; k < an; ++k) d[k] = a.v[0][k] - a.v[1][k];
      out[0] = std::sqrt(dotn(d, d, an));
      return;
    }
    case kFn_dot: out[0] = dotn(a.v[0], a.v[1], an); return;
    case kFn_cross: {
      const float *x = a.v[0], *y = a.v[1];
      float r[3] = {x[1] * y[2] - y[1] * x[2], x[2] * y[0] - y[2] * x[0], x[0] * y[1] - y[0] * x[1]};
      std::memcpy(out, r, sizeof r);
      return;
    }
    case kFn_normalize: {
      float inv_len = 1.0f / std::sqrt(dotn(a.v[0], a.v[0], an));
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] * inv_len;
      return;
    }
    case kFn_faceforward: {
      float d = dotn(a.v[2], a.v[1], an);
      for (int k = 0; k < n; ++k) out[k] = d < 0.0f ? a.v[0][k] : -a.v[0][k];
      return;
    }
    case kFn_reflect: {
      float d = dotn(a.v[1], a.v[0], an);
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] - 2.0f * d * a.v[1][k];
      return;
    }
    case kFn_refract: {
      const float* I = a.v[0];
      const float* N = a.v[1];
      float eta = a.v[2][0], d = dotn(N, I, an);
      float k2 = 1.0f - eta * eta * (1.0f - d * d);
      for (int k = 0; k < n; ++k) out[k] = k2 < 0.0f ? 0.0f : eta * I[k] - (eta * d + std::sqrt(k2)) * N[k];
      return;
    }
    case kFn_matrixCompMult:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] * a.v[1][k];
      return;
    case kFn_outerProduct:
      for (int c = 0; c < rt.cols; ++c)
        for (int r = 0; r < rt.rows; ++r) out[c * rt.rows + r] = a.v[0][r] * a.v[1][c];
      return;
    case kFn_transpose:
      for (int c = 0; c < rt.cols; ++c)
        for (int r = 0; r < rt.rows; ++r) out[c * rt.rows + r] = a.v[0][r * a.t[0].rows + c];
      return;
    case kFn_lessThan:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] < a.v[1][k];
      return;
    case kFn_lessThanEqual:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] <= a.v[1][k];
      return;
    case kFn_greaterThan:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] > a.v[1][k];
      return;
    case kFn_greaterThanEqual:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] >= a.v[1][k];
      return;
    case kFn_equal:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] == a.v[1][k];
      return;
    case kFn_notEqual:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] != a.v[1][k];
      return;
    case kFn_any: {
      bool r = false;
      for (int k = 0; k < an; ++k) r = r || a.v[0][k] != 0.0f;
      out[0] = r;
      return;
    }
    case kFn_all: {
      bool r = true;
      for (int k = 0; k < an; ++k) r = r && a.v[0][k] != 0.0f;
      out[0] = r;
      return;
    }
    case kFn_not_:
      for (int k = 0; k < n; ++k) out[k] = a.v[0][k] == 0.0f;
      return;
    case kFn_dFdx:
    case kFn_dFdy:
    case kFn_fwidth: {
      // the difference to the neighbour run's value (x+1 or y+1): a 2x2 quad's forward difference
      for (int k = 0; k < n; ++k) out[k] = 0.0f;
      if (!inv) return;
      if (inv->probe) {
        if (inv->record) inv->record->insert(inv->record->end(), a.v[0], a.v[0] + n);
        return;
      }
      const size_t c = inv->cursor;
      inv->cursor += size_t(n);
      for (int k = 0; k < n; ++k) {
        float dx = inv->dx && inv->dx->size() >= c + size_t(n) ? (*inv->dx)[c + size_t(k)] - a.v[0][k] : 0.0f;
        float dy = inv->dy && inv->dy->size() >= c + size_t(n) ? (*inv->dy)[c + size_t(k)] - a.v[0][k] : 0.0f;
        out[k] = id == kFn_dFdx ? dx : id == kFn_dFdy ? dy : std::fabs(dx) + std::fabs(dy);
      }
      return;
    }
    default:  // noise: 0, as Mesa
      for (int k = 0; k < n; ++k) out[k] = 0.0f;
      return;
  }
}

}  // namespace sgl::glsl
