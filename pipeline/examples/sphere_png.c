/* sphere_png: renders a lit, tessellated sphere to a PNG through the
 * OSMesa-compatible API of libsoftgl (no GLUT teapot data without a window,
 * so the example draws its own sphere).
 *
 *   softgl_sphere_png out.png [width height]
 */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <softgl/osmesa.h>

static void sphere(float r, int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    float t0 = (float)M_PI * i / stacks - (float)M_PI / 2, t1 = (float)M_PI * (i + 1) / stacks - (float)M_PI / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      float p = 2.0f * (float)M_PI * j / slices;
      float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
      float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
      glNormal3f(x1, y1, z1);
      glVertex3f(r * x1, r * y1, r * z1);
      glNormal3f(x0, y0, z0);
      glVertex3f(r * x0, r * y0, r * z0);
    }
    glEnd();
  }
}

static int write_png(const char* path, const unsigned char* rgba, int w, int h) {
  FILE* f = fopen(path, "wb");
  if (!f) return 1;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    fclose(f);
    return 1;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = h - 1; y >= 0; --y) png_write_row(png, (png_const_bytep)(rgba + (size_t)y * w * 4));
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  fclose(f);
  return 0;
}

int main(int argc, char** argv) {
  const char* out = argc > 1 ? argv[1] : "sphere.png";
  int w = argc > 3 ? atoi(argv[2]) : 320, h = argc > 3 ? atoi(argv[3]) : 240;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  unsigned char* buf = malloc((size_t)w * h * 4);
  if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
    fprintf(stderr, "cannot create context\n");
    return 1;
  }
  GLfloat pos[] = {2, 3, 4, 0}, spec[] = {1, 1, 1, 1}, diff[] = {0.8f, 0.3f, 0.2f, 1};
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -4);
  sphere(1.0f, 48, 24);
  glFinish();
  int rc = write_png(out, buf, w, h);
  OSMesaDestroyContext(ctx);
  free(buf);
  if (rc == 0) printf("wrote %s (%dx%d) with %s\n", out, w, h, "libsoftgl");
  return rc;
}
