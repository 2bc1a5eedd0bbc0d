#include "gl_state.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>

#include "gltape/api_model.h"

namespace gltape::viewer {
namespace {

// The entry points the state readers use, resolved from the backend.
struct GlQueries {
  void (*GetFloatv)(GLenum, GLfloat*) = nullptr;
  void (*GetIntegerv)(GLenum, GLint*) = nullptr;
  GLboolean (*IsEnabled)(GLenum) = nullptr;
  GLenum (*GetError)() = nullptr;
  void (*GetLightfv)(GLenum, GLenum, GLfloat*) = nullptr;
  void (*GetMaterialfv)(GLenum, GLenum, GLfloat*) = nullptr;
  void (*GetTexEnviv)(GLenum, GLenum, GLint*) = nullptr;
  void (*GetTexParameteriv)(GLenum, GLenum, GLint*) = nullptr;
  void (*GetTexLevelParameteriv)(GLenum, GLint, GLenum, GLint*) = nullptr;
  void (*GetTexImage)(GLenum, GLint, GLenum, GLenum, void*) = nullptr;
  void (*PixelStorei)(GLenum, GLint) = nullptr;
  void (*ActiveTexture)(GLenum) = nullptr;
  void (*BindBuffer)(GLenum, GLuint) = nullptr;

  explicit GlQueries(replay::Backend& be) {
    auto get = [&](auto& fn, const char* name, const char* alias = nullptr) {
      replay::ProcAddress p = be.get_proc_address(name);
      if (!p && alias) p = be.get_proc_address(alias);
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(p);
    };
    get(GetFloatv, "glGetFloatv");
    get(GetIntegerv, "glGetIntegerv");
    get(IsEnabled, "glIsEnabled");
    get(GetError, "glGetError");
    get(GetLightfv, "glGetLightfv");
    get(GetMaterialfv, "glGetMaterialfv");
    get(GetTexEnviv, "glGetTexEnviv");
    get(GetTexParameteriv, "glGetTexParameteriv");
    get(GetTexLevelParameteriv, "glGetTexLevelParameteriv");
    get(GetTexImage, "glGetTexImage");
    get(PixelStorei, "glPixelStorei");
    get(ActiveTexture, "glActiveTexture", "glActiveTextureARB");
    get(BindBuffer, "glBindBuffer", "glBindBufferARB");
  }
  bool usable() const { return GetFloatv && GetIntegerv && IsEnabled && GetError; }
  void drain_errors() const {
    for (int i = 0; i < 16 && GetError() != GL_NO_ERROR; ++i) {}
  }
};

std::string floats_text(const GLfloat* v, int n) {
  std::string s;
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s%g", i ? ", " : "", static_cast<double>(v[i]));
    s += buf;
  }
  return s;
}

// A 4x4 column-major matrix as four rows.
std::string matrix_text(const GLfloat* m) {
  std::string s;
  for (int r = 0; r < 4; ++r) {
    GLfloat row[4] = {m[r], m[4 + r], m[8 + r], m[12 + r]};
    s += (r ? " | " : "") + floats_text(row, 4);
  }
  return s;
}

std::string enum_text(GLint v, const char* group = "") {
  const char* name = api::enum_name(static_cast<uint32_t>(v), group);
  if (name && *name) return name;
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%X", static_cast<unsigned>(v));
  return buf;
}

enum class Shown { Floats, Ints, Enum, Bool, Matrix, Hex };

struct Query {
  const char* group;
  const char* name;
  GLenum pname;
  Shown shown;
  int count;
  const char* enum_group;  // gl.xml's group of its values (Enum), naming them among aliases
};

#define Q(group, pname, shown, count, enum_group) \
  { group, #pname, pname, Shown::shown, count, enum_group }
const Query kQueries[] = {
    Q("matrices", GL_MATRIX_MODE, Enum, 1, "MatrixMode"),
    Q("matrices", GL_MODELVIEW_MATRIX, Matrix, 16, ""),
    Q("matrices", GL_PROJECTION_MATRIX, Matrix, 16, ""),
    Q("matrices", GL_TEXTURE_MATRIX, Matrix, 16, ""),
    Q("matrices", GL_MODELVIEW_STACK_DEPTH, Ints, 1, ""),
    Q("matrices", GL_PROJECTION_STACK_DEPTH, Ints, 1, ""),
    Q("current", GL_CURRENT_COLOR, Floats, 4, ""),
    Q("current", GL_CURRENT_NORMAL, Floats, 3, ""),
    Q("current", GL_CURRENT_TEXTURE_COORDS, Floats, 4, ""),
    Q("current", GL_CURRENT_RASTER_POSITION, Floats, 4, ""),
    Q("viewport", GL_VIEWPORT, Ints, 4, ""),
    Q("viewport", GL_DEPTH_RANGE, Floats, 2, ""),
    Q("viewport", GL_SCISSOR_BOX, Ints, 4, ""),
    Q("blend", GL_BLEND_SRC, Enum, 1, "BlendingFactor"),
    Q("blend", GL_BLEND_DST, Enum, 1, "BlendingFactor"),
    Q("blend", GL_BLEND_EQUATION, Enum, 1, "BlendEquationModeEXT"),
    Q("blend", GL_BLEND_COLOR, Floats, 4, ""),
    Q("blend", GL_COLOR_WRITEMASK, Ints, 4, ""),
    Q("depth", GL_DEPTH_FUNC, Enum, 1, "DepthFunction"),
    Q("depth", GL_DEPTH_WRITEMASK, Ints, 1, ""),
    Q("depth", GL_DEPTH_CLEAR_VALUE, Floats, 1, ""),
    Q("stencil", GL_STENCIL_FUNC, Enum, 1, "StencilFunction"),
    Q("stencil", GL_STENCIL_REF, Ints, 1, ""),
    Q("stencil", GL_STENCIL_VALUE_MASK, Hex, 1, ""),
    Q("stencil", GL_STENCIL_WRITEMASK, Hex, 1, ""),
    Q("stencil", GL_STENCIL_FAIL, Enum, 1, "StencilOp"),
    Q("stencil", GL_STENCIL_PASS_DEPTH_FAIL, Enum, 1, "StencilOp"),
    Q("stencil", GL_STENCIL_PASS_DEPTH_PASS, Enum, 1, "StencilOp"),
    Q("stencil", GL_STENCIL_CLEAR_VALUE, Ints, 1, ""),
    Q("alpha", GL_ALPHA_TEST_FUNC, Enum, 1, "AlphaFunction"),
    Q("alpha", GL_ALPHA_TEST_REF, Floats, 1, ""),
    Q("rasterization", GL_SHADE_MODEL, Enum, 1, "ShadingModel"),
    Q("rasterization", GL_POLYGON_MODE, Enum, 2, "PolygonMode"),
    Q("rasterization", GL_CULL_FACE_MODE, Enum, 1, "CullFaceMode"),
    Q("rasterization", GL_FRONT_FACE, Enum, 1, "FrontFaceDirection"),
    Q("rasterization", GL_POINT_SIZE, Floats, 1, ""),
    Q("rasterization", GL_LINE_WIDTH, Floats, 1, ""),
    Q("rasterization", GL_POLYGON_OFFSET_FACTOR, Floats, 1, ""),
    Q("rasterization", GL_POLYGON_OFFSET_UNITS, Floats, 1, ""),
    Q("framebuffer", GL_DRAW_BUFFER, Enum, 1, "DrawBufferMode"),
    Q("framebuffer", GL_READ_BUFFER, Enum, 1, "ReadBufferMode"),
    Q("framebuffer", GL_COLOR_CLEAR_VALUE, Floats, 4, ""),
    Q("fog", GL_FOG_MODE, Enum, 1, "FogMode"),
    Q("fog", GL_FOG_DENSITY, Floats, 1, ""),
    Q("fog", GL_FOG_START, Floats, 1, ""),
    Q("fog", GL_FOG_END, Floats, 1, ""),
    Q("fog", GL_FOG_COLOR, Floats, 4, ""),
    Q("lighting", GL_LIGHT_MODEL_AMBIENT, Floats, 4, ""),
    Q("lighting", GL_LIGHT_MODEL_TWO_SIDE, Ints, 1, ""),
    Q("lighting", GL_COLOR_MATERIAL_FACE, Enum, 1, "MaterialFace"),
    Q("lighting", GL_COLOR_MATERIAL_PARAMETER, Enum, 1, "ColorMaterialParameter"),
};

#define E(cap) \
  { #cap, cap }
const struct {
  const char* name;
  GLenum cap;
} kEnables[] = {
    E(GL_ALPHA_TEST),
    E(GL_BLEND),
    E(GL_COLOR_LOGIC_OP),
    E(GL_COLOR_MATERIAL),
    E(GL_CULL_FACE),
    E(GL_DEPTH_TEST),
    E(GL_DITHER),
    E(GL_FOG),
    E(GL_LIGHTING),
    E(GL_LIGHT0),
    E(GL_LIGHT1),
    E(GL_LIGHT2),
    E(GL_LIGHT3),
    E(GL_LIGHT4),
    E(GL_LIGHT5),
    E(GL_LIGHT6),
    E(GL_LIGHT7),
    E(GL_LINE_SMOOTH),
    E(GL_LINE_STIPPLE),
    E(GL_NORMALIZE),
    E(GL_RESCALE_NORMAL),
    E(GL_POINT_SMOOTH),
    E(GL_POLYGON_SMOOTH),
    E(GL_POLYGON_STIPPLE),
    E(GL_POLYGON_OFFSET_FILL),
    E(GL_POLYGON_OFFSET_LINE),
    E(GL_POLYGON_OFFSET_POINT),
    E(GL_SCISSOR_TEST),
    E(GL_STENCIL_TEST),
    E(GL_TEXTURE_1D),
    E(GL_TEXTURE_2D),
    E(GL_TEXTURE_GEN_S),
    E(GL_TEXTURE_GEN_T),
    E(GL_TEXTURE_GEN_R),
    E(GL_TEXTURE_GEN_Q),
    E(GL_CLIP_PLANE0),
    E(GL_CLIP_PLANE1),
    E(GL_CLIP_PLANE2),
    E(GL_CLIP_PLANE3),
    E(GL_CLIP_PLANE4),
    E(GL_CLIP_PLANE5),
    E(GL_AUTO_NORMAL),
    E(GL_MAP1_VERTEX_3),
    E(GL_MAP2_VERTEX_3),
    E(GL_VERTEX_ARRAY),
    E(GL_NORMAL_ARRAY),
    E(GL_COLOR_ARRAY),
    E(GL_TEXTURE_COORD_ARRAY),
};
#undef E

std::string value_text(const GlQueries& gl, const Query& q) {
  GLfloat f[16] = {};
  GLint i[16] = {};
  switch (q.shown) {
    case Shown::Floats: gl.GetFloatv(q.pname, f); return floats_text(f, q.count);
    case Shown::Matrix: gl.GetFloatv(q.pname, f); return matrix_text(f);
    case Shown::Bool:
    case Shown::Ints:
    case Shown::Enum:
    case Shown::Hex: break;
  }
  gl.GetIntegerv(q.pname, i);
  std::string s;
  char buf[24];
  for (int k = 0; k < q.count; ++k) {
    if (k) s += ", ";
    if (q.shown == Shown::Enum) {
      s += enum_text(i[k], q.enum_group);
    } else if (q.shown == Shown::Hex) {
      std::snprintf(buf, sizeof buf, "0x%X", static_cast<unsigned>(i[k]));
      s += buf;
    } else {
      s += std::to_string(i[k]);
    }
  }
  return s;
}

int texture_units(const GlQueries& gl) {
  GLint units = 1;
  if (gl.ActiveTexture) gl.GetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  if (units < 1) units = 1;
  return units > 4 ? 4 : units;
}

}  // namespace

std::vector<StateItem> read_gl_state(replay::Backend& backend) {
  GlQueries gl(backend);
  std::vector<StateItem> out;
  if (!gl.usable()) return out;
  for (const Query& q : kQueries) out.push_back({q.group, q.name, value_text(gl, q)});
  for (const auto& e : kEnables) out.push_back({"enables", e.name, gl.IsEnabled(e.cap) ? "true" : "false"});

  if (gl.GetLightfv) {
    for (int l = 0; l < 8; ++l) {
      if (!gl.IsEnabled(GL_LIGHT0 + l)) continue;
      std::string group = "light " + std::to_string(l);
      const struct {
        const char* name;
        GLenum pname;
        int count;
      } params[] = {{"GL_AMBIENT", GL_AMBIENT, 4},
                    {"GL_DIFFUSE", GL_DIFFUSE, 4},
                    {"GL_SPECULAR", GL_SPECULAR, 4},
                    {"GL_POSITION", GL_POSITION, 4},
                    {"GL_SPOT_DIRECTION", GL_SPOT_DIRECTION, 3},
                    {"GL_SPOT_EXPONENT", GL_SPOT_EXPONENT, 1},
                    {"GL_SPOT_CUTOFF", GL_SPOT_CUTOFF, 1},
                    {"GL_CONSTANT_ATTENUATION", GL_CONSTANT_ATTENUATION, 1},
                    {"GL_LINEAR_ATTENUATION", GL_LINEAR_ATTENUATION, 1},
                    {"GL_QUADRATIC_ATTENUATION", GL_QUADRATIC_ATTENUATION, 1}};
      for (const auto& p : params) {
        GLfloat v[4] = {};
        gl.GetLightfv(GL_LIGHT0 + l, p.pname, v);
        out.push_back({group, p.name, floats_text(v, p.count)});
      }
    }
  }
  if (gl.GetMaterialfv) {
    for (GLenum face : {GL_FRONT, GL_BACK}) {
      std::string group = face == GL_FRONT ? "material (front)" : "material (back)";
      const struct {
        const char* name;
        GLenum pname;
        int count;
      } params[] = {{"GL_AMBIENT", GL_AMBIENT, 4},
                    {"GL_DIFFUSE", GL_DIFFUSE, 4},
                    {"GL_SPECULAR", GL_SPECULAR, 4},
                    {"GL_EMISSION", GL_EMISSION, 4},
                    {"GL_SHININESS", GL_SHININESS, 1}};
      for (const auto& p : params) {
        GLfloat v[4] = {};
        gl.GetMaterialfv(face, p.pname, v);
        out.push_back({group, p.name, floats_text(v, p.count)});
      }
    }
  }

  GLint active = GL_TEXTURE0;
  if (gl.ActiveTexture) gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  int units = texture_units(gl);
  for (int u = 0; u < units; ++u) {
    if (gl.ActiveTexture) gl.ActiveTexture(GL_TEXTURE0 + u);
    std::string group = "texture unit " + std::to_string(u);
    out.push_back({group, "GL_TEXTURE_1D", gl.IsEnabled(GL_TEXTURE_1D) ? "true" : "false"});
    out.push_back({group, "GL_TEXTURE_2D", gl.IsEnabled(GL_TEXTURE_2D) ? "true" : "false"});
    GLint bound = 0;
    gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    out.push_back({group, "GL_TEXTURE_BINDING_2D", std::to_string(bound)});
    if (gl.GetTexEnviv) {
      GLint mode = 0;
      gl.GetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
      out.push_back({group, "GL_TEXTURE_ENV_MODE", enum_text(mode, "TextureEnvMode")});
    }
    if (bound && gl.GetTexParameteriv && gl.GetTexLevelParameteriv) {
      GLint v = 0;
      const struct {
        const char* name;
        GLenum pname;
        const char* enum_group;
      } params[] = {{"GL_TEXTURE_MIN_FILTER", GL_TEXTURE_MIN_FILTER, "TextureMinFilter"},
                    {"GL_TEXTURE_MAG_FILTER", GL_TEXTURE_MAG_FILTER, "TextureMagFilter"},
                    {"GL_TEXTURE_WRAP_S", GL_TEXTURE_WRAP_S, "TextureWrapMode"},
                    {"GL_TEXTURE_WRAP_T", GL_TEXTURE_WRAP_T, "TextureWrapMode"}};
      for (const auto& p : params) {
        gl.GetTexParameteriv(GL_TEXTURE_2D, p.pname, &v);
        out.push_back({group, p.name, enum_text(v, p.enum_group)});
      }
      GLint w = 0, h = 0, format = 0;
      gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
      gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
      gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
      out.push_back(
          {group, "level 0", std::to_string(w) + "x" + std::to_string(h) + " " + enum_text(format, "InternalFormat")});
    }
  }
  if (gl.ActiveTexture) gl.ActiveTexture(static_cast<GLenum>(active));
  gl.drain_errors();
  return out;
}

std::vector<BoundTexture> read_bound_textures(replay::Backend& backend) {
  GlQueries gl(backend);
  std::vector<BoundTexture> out;
  if (!gl.usable() || !gl.GetTexImage || !gl.GetTexLevelParameteriv || !gl.PixelStorei) return out;
  // The pack state is the program's: set what glGetTexImage needs, restore it after.
  const GLenum pack_names[] = {GL_PACK_ALIGNMENT,  GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,   GL_PACK_SKIP_PIXELS,
                               GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST,  GL_PACK_SKIP_IMAGES, GL_PACK_IMAGE_HEIGHT};
  GLint pack[8] = {};
  for (int k = 0; k < 8; ++k) gl.GetIntegerv(pack_names[k], &pack[k]);
  GLint pack_buffer = 0;
  if (gl.BindBuffer) gl.GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack_buffer);
  for (int k = 0; k < 8; ++k) gl.PixelStorei(pack_names[k], pack_names[k] == GL_PACK_ALIGNMENT ? 1 : 0);
  if (pack_buffer) gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);

  GLint active = GL_TEXTURE0;
  if (gl.ActiveTexture) gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
  int units = texture_units(gl);
  for (int u = 0; u < units; ++u) {
    if (gl.ActiveTexture) gl.ActiveTexture(GL_TEXTURE0 + u);
    GLint bound = 0, w = 0, h = 0;
    gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    if (!bound) continue;
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192) continue;
    BoundTexture t;
    t.unit = static_cast<uint32_t>(u);
    t.name = static_cast<uint32_t>(bound);
    t.width = static_cast<uint32_t>(w);
    t.height = static_cast<uint32_t>(h);
    t.rgba.assign(size_t(w) * size_t(h) * 4, 0);
    gl.GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
    out.push_back(std::move(t));
  }
  if (gl.ActiveTexture) gl.ActiveTexture(static_cast<GLenum>(active));
  for (int k = 0; k < 8; ++k) gl.PixelStorei(pack_names[k], pack[k]);
  if (pack_buffer) gl.BindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(pack_buffer));
  gl.drain_errors();
  return out;
}

}  // namespace gltape::viewer
