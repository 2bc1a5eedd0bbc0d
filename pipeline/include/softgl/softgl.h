/*
 * softgl/softgl.h - libsoftgl extras beside the OSMesa API.
 *
 *     void (*vertex3f)(float, float, float) =
 *         (void (*)(float, float, float))softgl_get_proc_address("glVertex3f");
 *
 * softgl_get_proc_address returns the function for every gl* entry point
 * libsoftgl implements and NULL for any other name (never a stub).
 */
#ifndef SOFTGL_SOFTGL_H
#define SOFTGL_SOFTGL_H

#include <softgl/osmesa.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

void* softgl_get_proc_address(const char* name);

/* An OSMesaCreateContextAttribs attribute: the alpha bits of the window
 * framebuffer (default 8; 0 = none, any other value = 8), as a visual
 * "rgba 8/8/8/0". (Mesa's OSMESA_* attributes are 0x30-0x37; this value is
 * outside their range.) Without alpha bits the caller's buffer is still RGBA8,
 * 4 bytes a pixel, and so is the internal front buffer: the
 * context renders into them as usual, but their alpha bytes are undefined
 * ("don't care") and every read of the window framebuffer sees alpha 1.0,
 * as GL specifies for a buffer without alpha: glReadPixels and glCopyPixels,
 * glCopyTexImage* and glCopyTexSubImage*, glAccum(GL_LOAD/GL_ACCUM), and
 * the destination alpha of blending (GL_DST_ALPHA is 1, GL_ONE_MINUS_DST_ALPHA
 * 0, GL_SRC_ALPHA_SATURATE min(As, 0) = 0). glGetIntegerv(GL_ALPHA_BITS)
 * answers 0 while the window framebuffer is bound. Framebuffer objects keep
 * their alpha. Who reads the memory itself (OSMesaGetColorBuffer,
 * softgl_get_front_buffer, the buffer given to OSMesaMakeCurrent) should
 * take alpha as 255.
 *
 *     const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, SOFTGL_ALPHA_BITS, 0,
 *                            OSMESA_DEPTH_BITS, 24, 0};
 *     OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
 */
#define SOFTGL_ALPHA_BITS 0x53474101

/* Copies the back buffer (the caller's OSMesa buffer) to the internal front
 * buffer, as a swap would. The back buffer keeps its contents. */
void softgl_swap_buffers(OSMesaContext ctx);

/* Client memory the caller vouches for. softgl_client_memory(p, n) declares
 * [p, p + n) readable; from then on client vertex arrays must lie inside a
 * declared region (an element outside is skipped and the draw raises
 * GL_INVALID_OPERATION). softgl_client_memory(NULL, 0) forgets the regions
 * and trusts client memory again; (NULL, 1) forgets them and keeps checking.
 * For replaying untrusted traces; not thread-safe. */
void softgl_client_memory(const void* base, size_t bytes);

/* Internal front colour buffer (RGBA8, bottom-up, width*4 bytes per row;
 * alpha bytes undefined without alpha bits, see SOFTGL_ALPHA_BITS). Of the
 * window framebuffer, also while a framebuffer object is bound. */
GLboolean softgl_get_front_buffer(OSMesaContext ctx, GLint* width, GLint* height, void** buffer);

/* Stencil buffer (uint8 per pixel, bottom-up, width bytes per row); FALSE if
 * the context has none. */
GLboolean softgl_get_stencil_buffer(OSMesaContext ctx, GLint* width, GLint* height, void** buffer);

/* Pixel history: the fragments the context generates at one pixel.
 *
 *     softgl_watch_pixel(ctx, 10, 20);
 *     ... draw ...
 *     softgl_fragment f[64];
 *     GLint n = softgl_take_fragments(ctx, f, 64);   // the fragments since the last take
 *
 * softgl_watch_pixel(ctx, x, y) watches window pixel (x, y) of the window
 * framebuffer (x < 0 stops watching); from then on every fragment a
 * triangle, line, point, glBitmap or glDrawPixels/glCopyPixels generates
 * there while the window framebuffer is bound is recorded with what each
 * per-fragment operation did to it, in the order of GL 2.1 section 4.1.
 * Triangles are recorded by evaluating the fragment at that pixel with the
 * general per-fragment path just before the triangle is drawn, so the
 * drawing itself (and every other pixel) is exactly what it is unwatched;
 * watching only flushes queued work before a triangle that covers the
 * pixel's bounding box. A fragment whose coverage is zero is not generated,
 * so is not recorded; a triangle fragment outside the scissor rectangle is
 * (scissor FAILED). softgl_take_fragments moves at most max records,
 * oldest first, into out and returns how many it moved (0: none left); the
 * newest 65536 are kept between two takes. Each record's `primitive` counts
 * the primitives begun since the watch started or the last take that found
 * none left. Not thread-safe (as the context). */
enum {
  SOFTGL_FRAGMENT_TRIANGLE = 1,
  SOFTGL_FRAGMENT_LINE = 2,
  SOFTGL_FRAGMENT_POINT = 3,
  SOFTGL_FRAGMENT_BITMAP = 4,
  SOFTGL_FRAGMENT_PIXELS = 5 /* glDrawPixels, glCopyPixels */
};
enum {                          /* what one per-fragment operation did */
       SOFTGL_STAGE_OFF = 0,    /* disabled (or no such buffer) */
       SOFTGL_STAGE_PASSED = 1, /* a test that passed, or an operation applied */
       SOFTGL_STAGE_FAILED = 2, /* a test that killed the fragment */
       SOFTGL_STAGE_NOT_REACHED = 3
};
typedef struct softgl_fragment {
  GLenum kind;      /* SOFTGL_FRAGMENT_* */
  GLuint primitive; /* the primitive's number among those drawn since the last take (0 first) */
  GLboolean back_facing;
  GLboolean discarded; /* a fragment shader discarded it */
  GLfloat color[4];    /* primary colour as interpolated, before texturing */
  GLfloat secondary[4];
  GLfloat texcoord[4][4]; /* per unit, s t r q as interpolated */
  GLuint textured_units;  /* bit u: unit u's texture applied */
  GLfloat coverage;       /* antialiasing coverage (1: full) */
  GLfloat shaded[4];      /* after texturing, colour sum, fog and coverage: what the tests below get */
  GLdouble z;             /* window z, polygon offset applied */
  GLint scissor;          /* SOFTGL_STAGE_* */
  GLint alpha_test;
  GLenum alpha_func;
  GLfloat alpha_ref;
  GLint stencil_test;
  GLenum stencil_func;
  GLuint stencil_ref;    /* reference AND value mask */
  GLuint stencil_stored; /* stored value AND value mask */
  GLuint stencil_before, stencil_after;
  GLint depth_test;
  GLenum depth_func;
  GLuint depth_fragment; /* 24-bit fixed point: the fragment's */
  GLuint depth_stored;   /* and the stored value it was compared with */
  GLuint depth_after;
  GLint blend; /* blending (SOFTGL_STAGE_PASSED when applied) */
  GLint logic_op;
  GLubyte color_before[4], color_after[4]; /* the first draw buffer's pixel */
} softgl_fragment;
void softgl_watch_pixel(OSMesaContext ctx, GLint x, GLint y);
GLint softgl_take_fragments(OSMesaContext ctx, softgl_fragment* out, GLint max);

/* Context snapshots: a copy of the whole context, to go back to later.
 *
 *     softgl_snapshot* s = softgl_context_snapshot(ctx);  // NULL: not now (below)
 *     ... draw, change state, textures, lists ...
 *     softgl_context_restore(ctx, s);   // the context as it was, bit for bit
 *     softgl_context_restore(ctx, s);   // as often as wanted: s does not change
 *     softgl_snapshot_free(s);
 *
 * A snapshot holds all GL state (every attribute group, the matrix,
 * attribute and client attribute stacks, raster position, the error flag,
 * selection and feedback state, evaluators), the texture, sampler, buffer,
 * query, renderbuffer, framebuffer, shader and program objects with their
 * images and contents, the display lists, and the window framebuffer's
 * contents: the colour of the caller's buffer, the front buffer, depth,
 * stencil and accumulation. Queued rendering is finished first. Pointers
 * into client memory (client vertex arrays, glSelectBuffer and
 * glFeedbackBuffer) are kept as values: the memory is the caller's. The
 * pixel watch (softgl_watch_pixel) is not part of a snapshot: a restore
 * keeps the context's own. Later changes to the context never reach a
 * snapshot, and texels kept in snapshots do not count against the texture
 * budget (SOFTGL_MAX_TEXTURE_MB).
 *
 * softgl_context_snapshot returns NULL when it cannot be taken now: no
 * context, the context was never made current, or it is inside
 * glBegin/glEnd, compiling a display list or has a buffer object mapped.
 * softgl_context_restore may restore into any context made with the same
 * attributes (the snapshot's own, or a new one) that is bound to a buffer of
 * the snapshot's size (OSMesaMakeCurrent); it returns GL_FALSE, leaving the
 * context unchanged, otherwise. softgl_snapshot_bytes: the memory a
 * snapshot holds. */
typedef struct softgl_snapshot softgl_snapshot;
softgl_snapshot* softgl_context_snapshot(OSMesaContext ctx);
GLboolean softgl_context_restore(OSMesaContext ctx, const softgl_snapshot* snapshot);
void softgl_snapshot_free(softgl_snapshot* snapshot);
size_t softgl_snapshot_bytes(const softgl_snapshot* snapshot);

#ifdef __cplusplus
}
#endif

#endif
