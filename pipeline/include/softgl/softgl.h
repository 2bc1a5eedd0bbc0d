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

#ifdef __cplusplus
}
#endif

#endif
