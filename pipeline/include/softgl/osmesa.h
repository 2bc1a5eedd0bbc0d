/*
 * softgl/osmesa.h - OSMesa-compatible off-screen context API of libsoftgl.
 *
 * Same names, types and values as Mesa's <GL/osmesa.h>, so an OSMesa program
 * builds against libsoftgl unchanged:
 *
 *     OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
 *     unsigned char *buf = malloc(w * h * 4);
 *     OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, w, h);
 *     ... gl calls ...
 *     glFinish();            // buf now holds the image, bottom row first
 *     OSMesaDestroyContext(c);
 *
 * Buffers: the caller's buffer is the context's BACK colour buffer (what a
 * swap would show). The context is double-buffered (GL_DOUBLEBUFFER is TRUE,
 * GL_DRAW_BUFFER and GL_READ_BUFFER start as GL_BACK); GL_FRONT is an
 * internal buffer of the same size. softgl_swap_buffers() in softgl/softgl.h
 * copies back to front. Only OSMESA_RGBA with GL_UNSIGNED_BYTE is supported.
 */
#ifndef SOFTGL_OSMESA_H
#define SOFTGL_OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* colour formats */
#define OSMESA_COLOR_INDEX GL_COLOR_INDEX
#define OSMESA_RGBA GL_RGBA
#define OSMESA_BGRA 0x1
#define OSMESA_ARGB 0x2
#define OSMESA_RGB GL_RGB
#define OSMESA_BGR 0x4
#define OSMESA_RGB_565 0x5

/* OSMesaPixelStore */
#define OSMESA_ROW_LENGTH 0x10
#define OSMESA_Y_UP 0x11

/* OSMesaGetIntegerv */
#define OSMESA_WIDTH 0x20
#define OSMESA_HEIGHT 0x21
#define OSMESA_FORMAT 0x22
#define OSMESA_TYPE 0x23
#define OSMESA_MAX_WIDTH 0x24
#define OSMESA_MAX_HEIGHT 0x25

/* OSMesaCreateContextAttribs */
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_COMPAT_PROFILE 0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

typedef struct osmesa_context* OSMesaContext;
typedef void (*OSMESAproc)(void);

/* format must be OSMESA_RGBA (or GL_RGBA). sharelist is accepted and ignored
 * (nothing is shareable yet). */
OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext sharelist);
/* depthBits > 0 gives a 24-bit depth buffer, stencilBits > 0 an 8-bit
 * stencil buffer, accumBits > 0 a 16-bit signed per channel accum buffer. */
OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                     OSMesaContext sharelist);
/* attribList: zero-terminated pairs of OSMESA_FORMAT, OSMESA_DEPTH_BITS,
 * OSMESA_STENCIL_BITS, OSMESA_ACCUM_BITS, OSMESA_PROFILE (compat only),
 * OSMESA_CONTEXT_MAJOR/MINOR_VERSION (at most 1.5), and libsoftgl's
 * SOFTGL_ALPHA_BITS (<softgl/softgl.h>: a window framebuffer without alpha
 * bits; the buffer stays RGBA8). Any other attribute: NULL. */
OSMesaContext OSMesaCreateContextAttribs(const int* attribList, OSMesaContext sharelist);
void OSMesaDestroyContext(OSMesaContext ctx);
/* type must be GL_UNSIGNED_BYTE; buffer holds width*height RGBA8 pixels (or
 * ROW_LENGTH*height). Binding a new size reallocates the internal front,
 * depth, stencil and accum buffers (their contents become zero). The
 * viewport and scissor box are set to the buffer size on the first bind only.
 * ctx NULL releases the thread's current context. Current context is per
 * thread. */
GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height);
OSMesaContext OSMesaGetCurrentContext(void);
/* OSMESA_ROW_LENGTH (pixels, 0 = width), OSMESA_Y_UP (1 = row 0 is the
 * bottom, the default; 0 = row 0 is the top) for the current context. */
void OSMesaPixelStore(GLint pname, GLint value);
void OSMesaGetIntegerv(GLint pname, GLint* value);
/* Depth buffer: uint32 per pixel, value = window z * (2^24 - 1) in the low 24
 * bits, rows bottom-up, width pixels per row; bytesPerValue = 4. */
GLboolean OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* bytesPerValue, void** buffer);
/* The caller's buffer (format OSMESA_RGBA). Without alpha bits
 * (SOFTGL_ALPHA_BITS 0) its alpha bytes are undefined. */
GLboolean OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* format, void** buffer);
/* gl* entry points implemented by libsoftgl and the OSMesa* functions;
 * NULL for anything else. */
OSMESAproc OSMesaGetProcAddress(const char* funcName);

#ifdef __cplusplus
}
#endif

#endif
