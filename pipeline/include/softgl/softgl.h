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

void *softgl_get_proc_address(const char *name);

/* Copies the back buffer (the caller's OSMesa buffer) to the internal front
 * buffer, as a swap would. The back buffer keeps its contents. */
void softgl_swap_buffers(OSMesaContext ctx);

/* Client memory the caller vouches for. softgl_client_memory(p, n) declares
 * [p, p + n) readable; from then on client vertex arrays must lie inside a
 * declared region (an element outside is skipped and the draw raises
 * GL_INVALID_OPERATION). softgl_client_memory(NULL, 0) forgets the regions
 * and trusts client memory again; (NULL, 1) forgets them and keeps checking.
 * For replaying untrusted traces; not thread-safe. */
void softgl_client_memory(const void *base, size_t bytes);

/* Internal front colour buffer (RGBA8, bottom-up, width*4 bytes per row). */
GLboolean softgl_get_front_buffer(OSMesaContext ctx, GLint *width, GLint *height,
                                  void **buffer);

/* Stencil buffer (uint8 per pixel, bottom-up, width bytes per row); FALSE if
 * the context has none. */
GLboolean softgl_get_stencil_buffer(OSMesaContext ctx, GLint *width, GLint *height,
                                    void **buffer);

#ifdef __cplusplus
}
#endif

#endif
