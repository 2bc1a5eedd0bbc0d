// Size rules that need the shim's state or GL (the pure ones are shared with
// the replay: format/src/gl_sizes.cpp).
#include "sizes.h"
#include "gl_headers.h"  // last: X11 macros (Bool, None, Status) must not reach our headers

#include <algorithm>
#include <string>
#include <vector>

namespace gltape::capture {

size_t pname_count(uint32_t pname) {
  if (pname == GL_COMPRESSED_TEXTURE_FORMATS) {
    auto get = reinterpret_cast<void (*)(GLenum, GLint*)>(real_at(static_cast<size_t>(api::Fn::glGetIntegerv)));
    GLint n = 0;
    if (get && t_thread.ctx) get(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    return n > 0 ? static_cast<size_t>(n) : 0;
  }
  return glsizes::pname_count(pname);
}

size_t pixel_map_count(uint32_t map) {
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A || !t_thread.ctx) return 0;
  auto get = reinterpret_cast<void (*)(GLenum, GLint*)>(real_at(static_cast<size_t>(api::Fn::glGetIntegerv)));
  GLint n = 0;
  if (get) get(map - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &n);
  return n > 0 ? static_cast<size_t>(n) : 0;
}

size_t tex_image_bytes(uint32_t target, int32_t level, uint32_t format, uint32_t type) {
  if (!t_thread.ctx || level < 0 || level > 31) return 0;
  switch (target) {
    case GL_TEXTURE_1D:
    case GL_TEXTURE_2D:
    case GL_TEXTURE_3D:
    case GL_TEXTURE_RECTANGLE_ARB:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_X:
    case GL_TEXTURE_CUBE_MAP_NEGATIVE_X:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Y:
    case GL_TEXTURE_CUBE_MAP_NEGATIVE_Y:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Z:
    case GL_TEXTURE_CUBE_MAP_NEGATIVE_Z:
    case GL_TEXTURE_1D_ARRAY_EXT:
    case GL_TEXTURE_2D_ARRAY_EXT: break;
    default: return 0;  // an invalid target: the call raised GL_INVALID_ENUM and wrote nothing
  }
  const size_t fn = static_cast<size_t>(api::Fn::glGetTexLevelParameteriv);
  void* p = real_at(fn);
  if (!p) p = resolve_real(fn);
  auto level_param = reinterpret_cast<void (*)(GLenum, GLint, GLenum, GLint*)>(p);
  if (!level_param) return 0;
  GLint w = 0, h = 0, d = 0;
  level_param(target, level, GL_TEXTURE_WIDTH, &w);
  level_param(target, level, GL_TEXTURE_HEIGHT, &h);
  level_param(target, level, GL_TEXTURE_DEPTH, &d);
  if (w <= 0 || h <= 0) return 0;
  const bool three_d = target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY_EXT;
  return image_bytes(pack_state(), format, type, w, h, d > 0 ? d : 1, three_d);
}

size_t attribs_glx_bytes(const int* list, bool choose_visual) {
  if (!list) return 0;
  size_t i = 0;
  const size_t kMax = 1024;
  while (i < kMax && list[i] != 0) {
    int t = list[i];
    // glXChooseVisual's boolean attributes stand alone; all others take a value.
    bool alone = choose_visual && (t == GLX_USE_GL || t == GLX_RGBA || t == GLX_DOUBLEBUFFER || t == GLX_STEREO);
    i += alone ? 1 : 2;
  }
  return (std::min(i, kMax) + 1) * sizeof(int);
}

template <class T>
static size_t egl_list(const T* list) {
  if (!list) return 0;
  size_t i = 0;
  while (i < 1024 && list[i] != EGL_NONE) i += 2;
  return (std::min<size_t>(i, 1024) + 1) * sizeof(T);
}
size_t attribs_egl_bytes(const int32_t* list) { return egl_list(list); }
size_t attribs_egl_bytes(const intptr_t* list) { return egl_list(list); }

void put_pixels(trace::TraceWriter& w, const void* pixels, size_t bytes) {
  if (current().pixel_unpack_buffer) {
    put_address(w, pixels);
    return;
  }
  w.arg_array(pixels, bytes);
}

void put_indices(trace::TraceWriter& w, int64_t count, uint32_t type, const void* indices) {
  if (current().element_buffer) {
    w.arg_address(to_u64(indices));
    return;
  }
  w.arg_array(indices, indices ? count_bytes(count, type_size(type)) : 0);
}

void put_multi_indices(trace::TraceWriter& w, const int32_t* count, uint32_t type, const void* const* indices,
                       int64_t drawcount) {
  if (!indices || !count || drawcount <= 0) {
    w.arg_null();
    return;
  }
  std::vector<uint8_t> all;
  if (current().element_buffer) {
    for (int64_t i = 0; i < drawcount; ++i) {
      uint64_t v = to_u64(indices[i]);
      const auto* b = reinterpret_cast<const uint8_t*>(&v);
      all.insert(all.end(), b, b + 8);
    }
  } else {
    size_t ts = type_size(type);
    for (int64_t i = 0; i < drawcount; ++i) {
      size_t n = count_bytes(count[i], ts);
      if (!indices[i] || !n) continue;
      const auto* b = static_cast<const uint8_t*>(indices[i]);
      all.insert(all.end(), b, b + n);
    }
  }
  w.arg_array(all.data(), all.size());
}

void put_shader_source(trace::TraceWriter& w, int64_t count, const char* const* strings, const int32_t* length) {
  if (!strings || count <= 0) {
    w.arg_null();
    return;
  }
  std::string all;
  for (int64_t i = 0; i < count; ++i) {
    const char* s = strings[i];
    if (!s) continue;
    if (length && length[i] >= 0) all.append(s, static_cast<size_t>(length[i]));
    else all.append(s);
  }
  w.arg_array(all.data(), all.size());
}

}  // namespace gltape::capture
