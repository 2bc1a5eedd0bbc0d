// Deferred, multi-threaded rasterization of the work that needs nothing but
// its own copy of the state: triangles (triangle.cpp; the fast path's
// spans and the general per-fragment path), clears and glAccum. The calling
// thread appends jobs to a ring; a lead worker runs them, in order, while it
// goes on with the next vertices. At a flush or a full ring the calling
// thread stops the lead at a job S and the jobs from S on are split among
// all threads by 8-row bands (raster_queue.cpp). Each pixel sees every job
// once, in job order, one thread at a time: the buffers are bit-identical
// whatever the thread count (with one thread a job runs at once, on the
// calling thread; so does a small job while the lead worker sleeps).
//
// Everything else that reads or writes the framebuffer (points, lines,
// bitmaps, glDrawPixels, pixel reads and copies, framebuffer object
// switches, OSMesa buffer access, glFinish/glFlush), and everything that
// changes a texture object a queued triangle may sample (texture_object.cpp),
// calls raster_flush() first, which waits until the workers are done. Threads: SOFTGL_THREADS
// (default: the machine's cores, at most 16).
#pragma once
#include <cstdint>

#include "raster/raster.h"

namespace sgl {

// What the fast path's span loops read of a vertex.
struct FastVertex {
  double z;
  float q, fogcoord;
};

// A fast-path triangle: everything its span loops read (with its setup).
struct FastTri {
  const TriangleSetup* s;  // v[] unset: the vertices are `v`
  FastVertex v[3];
  double inv_area;
  float a_color[4], db[4], dc[4];  // A's colour and B - A, C - A
  uint8_t flat_out[4];             // the flat colour as stored (no blending)
  float flat_c[4];                 // the flat colour clamped (blending)
  const ColorBufferState* cb;      // blending and alpha test state (copied when either is on)
  bool blend_over;                 // GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD (rgb and alpha)
  const FogState* fog;             // GL_FOG (the FOG span loops; copied then only)
  // GL_STENCIL_TEST (scalar spans): the face's state, its reference clamped
  bool stencil;
  StencilFace sface;
  uint8_t sref;
  uint8_t* stencil_buf;
  bool no_color;    // colour mask all off: depth and stencil only
  bool alpha_test;  // GL_ALPHA_TEST (scalar spans; the function and reference in *cb)
  bool z_inside;    // window z (with the offset) in (0, 1) at every covered pixel
  ColorBuffer buf;
  uint32_t* depth;
  int width;
};
using RowsFn = void (*)(const FastTri&, int x0, int y0, int x1, int y1);

// A triangle for the general per-fragment path (texturing, fog, stencil,
// alpha test, logic op, masks, stipple, smooth polygons): its fragment state
// and copies of all the context state its fragments read. Texture objects
// are read in place: they change only after a flush.
struct GeneralTri {
  const TriangleSetup* s;
  FragmentState fs;
  FragmentOps ops;  // points into this struct
  ColorBufferState cb;
  DepthState depth;
  StencilState stencil;
  FogState fog;
  TexEnvState env[kMaxTextureUnits];
  uint32_t stipple_rows[32];
  bool stipple, smooth;
  bool textured;  // rasterize_textured_rows takes it (textured_rows_eligible)
};
// Rasterizes the part of g's triangle inside [x0, x1) x [y0, y1).
void rasterize_general_rows(const GeneralTri& g, int x0, int y0, int x1, int y1);
// A general-path triangle with 2D textures and no level of detail, one
// RGBA8 buffer, no logic op, masks, stipple or antialiasing: the textured
// span loops (triangle_textured.cpp), the same bits as rasterize_general_rows.
bool textured_rows_eligible(const Context* ctx, const FragmentState& fs);
void rasterize_textured_rows(const GeneralTri& g, int x0, int y0, int x1, int y1);
// Whether such a triangle's spans go eight pixels at a time: every one
// does, on a CPU with AVX-512 (triangle_textured_avx512.cpp).
bool textured_rows_eight_lanes(const Context* ctx, const FragmentState& fs);
// Whether the textured rows go eight lanes at a time on this machine
// (AVX-512, as SOFTGL_SIMD allows): their gathers read a coded texel in one
// word (texture_image.cpp keeps texels as codes then).
bool textured_rows_gather_eight_lanes();
struct RasterJob;
// Fills j as a general-path job for s with copies of ctx's state.
void fill_general_job(Context* ctx, const FragmentState& fs, const TriangleSetup& s, RasterJob* j);

struct ClearJob {
  bool do_color, do_depth, do_stencil;
  bool all_channels;
  ColorBuffer buf[2];
  int nbuf;
  uint8_t color[4];
  bool mask[4];
  uint32_t* depth;
  uint32_t z;
  uint8_t* stencil;
  uint8_t sval, smask;
  int width;
};

// glAccum over a rectangle (accum.cpp).
struct AccumJob {
  GLenum op;
  float value;
  int16_t* accum;  // 4 per pixel, row length `width`
  int width;
  ColorBuffer src;     // GL_ACCUM / GL_LOAD
  ColorBuffer dst[2];  // GL_RETURN
  int ndst;
  bool mask[4];
};
void run_accum(const AccumJob& a, int x0, int y0, int x1, int y1);

// A job is written by the calling thread and read by a worker on another
// core: what a fast-path triangle needs comes first and together (about 9
// cache lines of the 2 KiB slot), so that few lines move between cores.
struct alignas(64) RasterJob {  // whole cache lines: no line shared by two jobs
  enum Kind { kFast, kGeneral, kClear, kAccum } kind;
  RowsFn fn;           // kFast: the span loops
  int x0, y0, x1, y1;  // pixels touched, max exclusive
  TriangleSetup setup;
  FastTri tri;
  ColorBufferState cb;
  FogState fog;
  RasterVertex v[3];  // kGeneral
  GeneralTri gen;
  ClearJob clear;
  AccumJob accum;
};

// A job slot to fill, then hand over with queue_submit. Pointers inside the
// job must point into the job itself.
RasterJob* queue_job(Context* ctx);
void queue_submit(Context* ctx);
// The same, with the job's box (x0, y0, x1, y1) from the caller's registers:
// reading it back from the job just written would wait for the job's stores,
// whose cache lines come from the worker that last read the slot.
void queue_submit(Context* ctx, int x0, int y0, int x1, int y1);
// A clear (accum false) or glAccum job over [x0, x1) x [y0, y1), to fill in.
inline RasterJob* queue_rect_job(Context* ctx, bool accum, int x0, int y0, int x1, int y1) {
  RasterJob* j = queue_job(ctx);
  j->kind = accum ? RasterJob::kAccum : RasterJob::kClear;
  j->x0 = x0;
  j->y0 = y0;
  j->x1 = x1;
  j->y1 = y1;
  return j;
}
// Waits until every submitted job has run.
void queue_flush(Context* ctx);
inline void raster_flush(Context* ctx) {
  if (ctx->queued_jobs) queue_flush(ctx);
}
// Rasterization threads (SOFTGL_THREADS, else the cores, 1..16).
int raster_threads();

}  // namespace sgl
