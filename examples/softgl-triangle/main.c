/* softgl-triangle: draws one red triangle on blue with libsoftgl's
 * OSMesa-compatible API, reads back the centre pixel and exits 0 only if it
 * is the triangle's colour. */
#include <softgl/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  enum { W = 64, H = 64 };
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  unsigned char* buf = malloc((size_t)W * H * 4);
  if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "softgl-triangle: cannot create an OSMesa context\n");
    return 1;
  }
  glViewport(0, 0, W, H);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.8f, -0.8f);
  glVertex2f(0.8f, -0.8f);
  glVertex2f(0.0f, 0.8f);
  glEnd();
  glFinish();

  unsigned char px[4] = {0, 0, 0, 0};
  glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  GLenum err = glGetError();
  const char* vendor = (const char*)glGetString(GL_VENDOR);
  printf("softgl-triangle: %s, centre pixel %u %u %u %u\n", vendor ? vendor : "?", px[0], px[1], px[2], px[3]);
  /* the buffer given to OSMesaMakeCurrent holds the same image */
  const unsigned char* b = buf + ((size_t)(H / 2) * W + W / 2) * 4;
  int ok = err == GL_NO_ERROR && px[0] == 255 && px[1] == 0 && px[2] == 0 && px[3] == 255 && b[0] == 255 && b[1] == 0 &&
           b[2] == 0;
  OSMesaDestroyContext(ctx);
  free(buf);
  if (!ok) fprintf(stderr, "softgl-triangle: expected 255 0 0 255 (glGetError 0x%x)\n", err);
  return ok ? 0 : 1;
}
