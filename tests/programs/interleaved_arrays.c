/*
 * interleaved_arrays.c - prog-interleaved-arrays: glInterleavedArrays of
 * client memory (raw GLX, 128x96), for the import tests: a trace of it must
 * carry the arrays each draw reads.
 *
 * Each frame draws, moved a little per frame:
 *   GL_C3F_V3F (stride 0), glDrawArrays of elements 0-2;
 *   GL_T2F_C4UB_V3F with a 28-byte stride (4 bytes of padding), textured
 *     (2x2 texture, GL_MODULATE), glDrawArrays of elements 2-5 of 6 (a quad);
 *   GL_C4UB_V2F, glDrawElements of indices 5, 6, 7 of 8 elements;
 *   GL_N3F_V3F lit (GL_LIGHT0, colour material off);
 *   GL_T2F_V3F on texture unit 1 (glClientActiveTexture(GL_TEXTURE1)),
 *     the texture enabled on unit 1 only;
 *   GL_C3F_V3F, then the program's glDisableClientState(GL_COLOR_ARRAY)
 *     and a glColor3f: the vertex array alone.
 * Each frame ends with glXSwapBuffers.
 *
 *     prog-interleaved-arrays [--frames N]   (default 3)
 */
#define GL_GLEXT_PROTOTYPES 1
#include "glx_window.h"
#include "prog_args.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h>

struct T2fC4ubV3fPadded {
  GLfloat t[2];
  GLubyte c[4];
  GLfloat v[3];
  GLubyte pad[4];
};

struct C4ubV2f {
  GLubyte c[4];
  GLfloat v[2];
};

int main(int argc, char** argv) {
  int frames = 3;
  for (int i = 1; i < argc; i++)
    if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1)) return prog_usage(argv[0], "[--frames N]");

  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "prog-interleaved-arrays: cannot open X display\n");
    return 1;
  }
  GlxWindow w;
  if (!glx_window_open(display, 128, 96, "prog-interleaved-arrays", &w)) return 1;
  glXMakeCurrent(display, w.window, w.context);

  static const GLubyte texels[2 * 2 * 4] = {255, 255, 255, 255, 40, 40, 200, 255, 40, 200, 40, 255, 255, 255, 255, 255};
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glActiveTexture(GL_TEXTURE0);
  static const GLfloat light_position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);

  for (int frame = 0; frame < frames; frame++) {
    float d = 0.03f * (float)frame;
    glViewport(0, 0, w.width, w.height);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    GLfloat c3f_v3f[3][6] = {
        {1, 0, 0, -0.95f + d, 0.35f, 0}, {0, 1, 0, -0.45f + d, 0.35f, 0}, {0, 0, 1, -0.7f + d, 0.9f, 0}};
    glInterleavedArrays(GL_C3F_V3F, 0, c3f_v3f);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    struct T2fC4ubV3fPadded quad[6];
    memset(quad, 0x5a, sizeof quad); /* the padding and elements 0-1 are never read */
    static const GLfloat corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; i++) {
      struct T2fC4ubV3fPadded* q = &quad[2 + i];
      q->t[0] = corner[i][0], q->t[1] = corner[i][1];
      q->c[0] = 255, q->c[1] = (GLubyte)(128 + 40 * i), q->c[2] = 64, q->c[3] = 255;
      q->v[0] = -0.3f + 0.5f * corner[i][0] + d, q->v[1] = 0.35f + 0.5f * corner[i][1], q->v[2] = 0;
    }
    glEnable(GL_TEXTURE_2D);
    glInterleavedArrays(GL_T2F_C4UB_V3F, sizeof quad[0], quad);
    glDrawArrays(GL_QUADS, 2, 4);
    glDisable(GL_TEXTURE_2D);

    struct C4ubV2f tri[8];
    memset(tri, 0, sizeof tri);
    for (int i = 5; i < 8; i++) {
      tri[i].c[0] = (GLubyte)(60 * (i - 4)), tri[i].c[1] = 200, tri[i].c[2] = (GLubyte)(255 - 60 * (i - 4));
      tri[i].c[3] = 255;
    }
    tri[5].v[0] = 0.35f + d, tri[5].v[1] = 0.35f;
    tri[6].v[0] = 0.95f, tri[6].v[1] = 0.35f + d;
    tri[7].v[0] = 0.65f, tri[7].v[1] = 0.9f;
    static const GLubyte indices[3] = {5, 6, 7};
    glInterleavedArrays(GL_C4UB_V2F, 0, tri);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);

    GLfloat n3f_v3f[3][6] = {
        {0, 0, 1, -0.95f, -0.9f + d, 0}, {0.6f, 0, 0.8f, -0.45f, -0.9f, 0}, {0, 0.6f, 0.8f, -0.7f, -0.35f, 0}};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glInterleavedArrays(GL_N3F_V3F, 0, n3f_v3f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_LIGHTING);

    GLfloat t2f_v3f[4][5] = {
        {0, 0, -0.3f, -0.9f, 0}, {1, 0, 0.2f, -0.9f, 0}, {1, 1, 0.2f - d, -0.4f, 0}, {0, 1, -0.3f, -0.4f, 0}};
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glClientActiveTexture(GL_TEXTURE1);
    glInterleavedArrays(GL_T2F_V3F, 0, t2f_v3f);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);

    GLfloat plain[3][6] = {{1, 1, 1, 0.35f, -0.9f, 0}, {1, 1, 1, 0.95f - d, -0.9f, 0}, {1, 1, 1, 0.65f, -0.35f, 0}};
    glInterleavedArrays(GL_C3F_V3F, 0, plain);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.6f, 0.1f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);

    glXSwapBuffers(display, w.window);
  }
  GLenum error = glGetError();
  glXMakeCurrent(display, None, NULL);
  glx_window_close(display, &w);
  XCloseDisplay(display);
  printf("prog-interleaved-arrays: %d frames, GL error 0x%x\n", frames, error);
  return error == GL_NO_ERROR ? 0 : 1;
}
