// State structs of the Context (main/context.h) that have no stage header of
// their own: the raster position (part of GL_CURRENT_BIT), pixel transfer and
// zoom (GL_PIXEL_MODE_BIT), evaluator maps and grids, the render mode
// (selection, feedback), buffer objects, occlusion queries and framebuffer
// objects.
#pragma once
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "framebuffer/framebuffer.h"
#include "main/object_map.h"
#include "main/vecmath.h"

namespace sgl {

constexpr int kRasterUnits = 8;         // == kMaxTextureUnits (static_assert in raster_pos.cpp)
constexpr int kMaxPixelMapTable = 256;  // GL_MAX_PIXEL_MAP_TABLE
constexpr int kMaxNameStackDepth = 64;  // GL_MAX_NAME_STACK_DEPTH
constexpr int kMaxEvalOrder = 30;       // GL_MAX_EVAL_ORDER

struct RasterPos {              // GL_CURRENT_BIT
  float win[4] = {0, 0, 0, 1};  // window x, y, z and clip w
  bool valid = true;
  float distance = 0.0f;
  Vec4 color{{1, 1, 1, 1}};
  Vec4 secondary{{0, 0, 0, 1}};
  float index = 1.0f;
  Vec4 texcoord[kRasterUnits] = {{{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}},
                                 {{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}}};
};

struct PixelTransferState {  // GL_PIXEL_MODE_BIT
  bool map_color = false, map_stencil = false;
  GLint index_shift = 0, index_offset = 0;
  float scale[4] = {1, 1, 1, 1}, bias[4] = {0, 0, 0, 0};  // R, G, B, A
  float depth_scale = 1.0f, depth_bias = 0.0f;
  float zoom_x = 1.0f, zoom_y = 1.0f;
  // GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A (0x0C70 + i); size 1, value 0 initially
  std::vector<float> maps[10] = {{0}, {0}, {0}, {0}, {0}, {0}, {0}, {0}, {0}, {0}};
};

// One evaluator map (GL 1.5 section 5.1). For 1D maps vorder is 1.
struct EvalMap {
  int k = 0;  // components per control point
  int uorder = 1, vorder = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  std::vector<float> points;  // uorder * vorder * k, u major within v? (see evaluators.cpp)
};

struct EvalGrid {  // GL_EVAL_BIT
  // Attribute-stack copies also snapshot the evaluator enables (MAPn_*,
  // AUTO_NORMAL), which GL_EVAL_BIT restores (evaluators.cpp).
  std::vector<std::pair<GLenum, bool>> pushed_enables;
  int un1 = 1;
  float u1_1 = 0, u2_1 = 1;
  int un2 = 1, vn2 = 1;
  float u1_2 = 0, u2_2 = 1, v1_2 = 0, v2_2 = 1;
};

struct SelectState {
  GLuint* buffer = nullptr;
  GLsizei size = 0;
  GLsizei count = 0;  // words written
  GLint hits = 0;
  bool hit = false;
  double min_z = 1.0, max_z = 0.0;
  bool overflow = false;
  std::vector<GLuint> names;
};

struct FeedbackState {
  GLfloat* buffer = nullptr;
  GLsizei size = 0;
  GLenum type = GL_2D;
  GLsizei count = 0;
  bool overflow = false;
};

struct BufferObject {
  std::vector<uint8_t> data;
  GLenum usage = GL_STATIC_DRAW;
  GLenum access = GL_READ_WRITE;
  bool mapped = false;
  // The mapped range (glMapBuffer: all of it) and glMapBufferRange's access
  // bits (GL_BUFFER_MAP_OFFSET, _LENGTH, GL_BUFFER_ACCESS_FLAGS).
  GLintptr map_offset = 0;
  GLsizeiptr map_length = 0;
  GLbitfield access_flags = 0;
};

struct QueryObject {
  GLuint result = 0;
  bool ever_active = false;
};

// EXT/ARB_framebuffer_object, EXT_framebuffer_blit, EXT_packed_depth_stencil
// (framebuffer/framebuffer_object.cpp).
constexpr int kMaxColorAttachments = 4;
constexpr int kMaxRenderbufferSize = 4096;
constexpr int kMaxSamples = 1;  // GL_MAX_SAMPLES: a 1-sample renderbuffer is drawn as a single-sampled one

struct Renderbuffer {
  GLenum internal_format = GL_RGBA;
  int width = 0, height = 0, samples = 0;
  PixelVector<uint8_t> color;    // RGBA8 when colour-renderable
  PixelVector<uint32_t> depth;   // 24-bit depth when a depth or depth-stencil format
  PixelVector<uint8_t> stencil;  // 8-bit stencil when a stencil or depth-stencil format
};

struct FboAttachment {
  GLenum type = GL_NONE;  // GL_NONE, GL_RENDERBUFFER_EXT or GL_TEXTURE
  GLuint name = 0;
  GLenum textarget = 0;
  GLint level = 0, zoffset = 0;
};

struct FramebufferObject {
  FboAttachment color[kMaxColorAttachments];
  FboAttachment depth, stencil;
  // Its draw and read buffers while it is not the bound draw (read)
  // framebuffer; while bound they are ColorState::draw_buffer
  // (PixelModeState::read_buffer), as the window's are.
  GLenum draw_buffer = GL_COLOR_ATTACHMENT0_EXT, read_buffer = GL_COLOR_ATTACHMENT0_EXT;
  // The stencil indices of a depth-stencil texture attached as the stencil
  // attachment (texture images keep depths only).
  PixelVector<uint8_t> texture_stencil;
};

struct RenderModeState {  // glRenderMode, glSelectBuffer, glFeedbackBuffer (select_feedback.cpp)
  GLenum mode = GL_RENDER;
  SelectState select;
  FeedbackState feedback;
};

struct EvaluatorState {  // glMap*, glMapGrid* (tnl/evaluators.cpp)
  EvalMap map1[9];       // GL_MAP1_COLOR_4 .. GL_MAP1_VERTEX_4 (0x0D90 + i)
  EvalMap map2[9];       // GL_MAP2_COLOR_4 .. GL_MAP2_VERTEX_4 (0x0DB0 + i)
  bool maps_initialized = false;
  EvalGrid grid;
};

struct BufferObjectState {  // ARB_vertex_buffer_object (buffer_objects.cpp)
  ObjectMap<BufferObject> objects;
  GLuint next_name = 1;
  GLuint array_buffer = 0, element_array_buffer = 0;
  // GL 2.1 / ARB_pixel_buffer_object: while bound, a pixel command's pointer
  // is an offset into the buffer (pixel/pixel_pack.h's unpack_source and
  // pack_destination); saved with GL_CLIENT_PIXEL_STORE_BIT.
  GLuint pixel_pack_buffer = 0, pixel_unpack_buffer = 0;
};

struct QueryState {  // ARB_occlusion_query (queries.cpp)
  ObjectMap<QueryObject> objects;
  GLuint next_name = 1;
  GLuint active = 0;
  uint64_t samples_passed = 0;  // counted in the fragment path while a query is active
};

struct FramebufferObjectState {  // framebuffer objects (framebuffer/framebuffer_object.cpp)
  ObjectMap<Renderbuffer> renderbuffers;
  ObjectMap<FramebufferObject> framebuffers;
  GLuint renderbuffer_binding = 0;
  GLuint framebuffer_binding = 0;       // GL_DRAW_FRAMEBUFFER (= GL_FRAMEBUFFER_BINDING)
  GLuint read_framebuffer_binding = 0;  // GL_READ_FRAMEBUFFER
  GLuint next_renderbuffer = 1, next_framebuffer = 1;
  // The window's draw and read buffers while a framebuffer object is bound
  // for drawing (reading).
  GLenum window_draw_buffer = GL_BACK, window_read_buffer = GL_BACK;
  // While a framebuffer object is installed, Context::fb is built from its
  // attachments (installed_name; colour attachment installed_color, -1 for
  // none) and the window's framebuffer waits in window_fb. The draw
  // framebuffer is installed, except inside a ReadFramebufferScope.
  Framebuffer window_fb;
  bool installed = false;
  GLuint installed_name = 0;
  int installed_color = 0;
  PixelVector<uint8_t> texture_color;  // RGBA8 image of a texture colour attachment (or scratch)
};

}  // namespace sgl
