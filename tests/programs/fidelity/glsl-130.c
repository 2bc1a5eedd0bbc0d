/*
 * glsl-130.c - GLSL 1.30 as programs recorded on today's drivers use it
 * (piglit's texwrap offset and vertex-fallbacks tests): #version 130
 * shaders with in/out declarations, a flat varying, gl_ClipDistance,
 * textureOffset, EXT_gpu_shader4's gl_PrimitiveID and a user fragment
 * output; generic attributes and fixed-function colours from BGRA arrays
 * in client memory (ARB_vertex_array_bgra).
 *
 * Every edge lies on a pixel boundary (the clip distance's too) and the
 * texture is sampled GL_NEAREST away from texel edges, so a replay must
 * give the readbacks back exactly. A replay that interpolated the flat
 * varying, ignored the clip distance or the offset, counted primitives
 * otherwise or read the BGRA bytes as RGBA differs.
 */
#include "fidelity.h"

static const char* const vs_src =
    "#version 130\n"
    "in vec2 pos;\n"
    "in vec4 col;\n"
    "flat out vec4 v_flat;\n"
    "out vec2 v_tc;\n"
    "void main() {\n"
    "    gl_Position = vec4(pos / 32.0 - 1.0, 0.0, 1.0);\n"
    "    gl_ClipDistance[0] = 56.0 - pos.x;\n"
    "    v_flat = col;\n"
    "    v_tc = pos / 64.0;\n"
    "}\n";

static const char* const fs_src =
    "#version 130\n"
    "#extension GL_EXT_gpu_shader4 : require\n"
    "uniform sampler2D tex;\n"
    "flat in vec4 v_flat;\n"
    "in vec2 v_tc;\n"
    "out vec4 colour;\n"
    "void main() {\n"
    "    vec4 t = textureOffset(tex, v_tc, ivec2(1, -1));\n"
    "    colour = vec4(v_flat.r, t.g, float(gl_PrimitiveID) * 0.2, v_flat.a);\n"
    "}\n";

static GLuint compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  GLint ok = 0;
  char log[1024];
  glShaderSource(s, 1, &src, NULL);
  glCompileShader(s);
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  glGetShaderInfoLog(s, sizeof log, NULL, log);
  if (!ok) {
    fprintf(stderr, "glsl-130: shader did not compile: %s\n", log);
    exit(1);
  }
  return s;
}

static void draw(void) {
  static GLubyte shader_pixels[64 * 64 * 4], fixed_pixels[64 * 64 * 4];
  /* 4x4 texels, green = 64 * x + 16 * y */
  static GLubyte texels[4 * 4 * 4];
  /* four triangles over the viewport; each one's last vertex provokes */
  static const GLfloat pos[24] = {0, 0,  32, 0,  0, 32, 32, 0,  64, 0,  64, 32,
                                  0, 32, 32, 64, 0, 64, 32, 32, 64, 32, 64, 64};
  /* B, G, R, A bytes: the red the flat varying shows is the third byte */
  static const GLubyte bgra[48] = {0, 0, 10,  255, 0, 0, 20,  255, 0, 0, 255, 255, 0, 0, 30,  255,
                                   0, 0, 40,  255, 0, 0, 200, 255, 0, 0, 50,  255, 0, 0, 60,  255,
                                   0, 0, 150, 255, 0, 0, 70,  255, 0, 0, 80,  255, 0, 0, 100, 255};
  static const GLfloat quad[8] = {8, 8, 56, 8, 56, 56, 8, 56};
  static const GLubyte quad_bgra[16] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
  GLuint vs, fs, prog, tex;
  GLint ok = 0, col_loc, size = 0;
  char log[1024];
  int i;

  for (i = 0; i < 16; ++i) {
    texels[i * 4 + 0] = 0;
    texels[i * 4 + 1] = (GLubyte)(64 * (i % 4) + 16 * (i / 4));
    texels[i * 4 + 2] = 0;
    texels[i * 4 + 3] = 255;
  }
  vs = compile(GL_VERTEX_SHADER, vs_src);
  fs = compile(GL_FRAGMENT_SHADER, fs_src);
  prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glBindAttribLocation(prog, 0, "pos");
  glLinkProgram(prog);
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  glGetProgramInfoLog(prog, sizeof log, NULL, log);
  if (!ok) {
    fprintf(stderr, "glsl-130: program did not link: %s\n", log);
    exit(1);
  }
  col_loc = glGetAttribLocation(prog, "col");

  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

  glViewport(0, 0, 64, 64);
  glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(prog);
  glUniform1i(glGetUniformLocation(prog, "tex"), 0);
  glEnable(GL_CLIP_PLANE0); /* GL_CLIP_DISTANCE0 */
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, pos);
  glVertexAttribPointer((GLuint)col_loc, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, 0, bgra);
  glGetVertexAttribiv((GLuint)col_loc, GL_VERTEX_ATTRIB_ARRAY_SIZE, &size);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray((GLuint)col_loc);
  glDrawArrays(GL_TRIANGLES, 0, 12);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, shader_pixels);
  glDisableVertexAttribArray(0);
  glDisableVertexAttribArray((GLuint)col_loc);
  glDisable(GL_CLIP_PLANE0);
  glUseProgram(0);

  /* fixed function: a blue quad from a BGRA colour array */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glVertexPointer(2, GL_FLOAT, 0, quad);
  glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, quad_bgra);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, fixed_pixels);

  /* triangle 0's provoking colour is 255 red; past x = 56 the clip distance cuts */
  if (size != GL_BGRA || shader_pixels[(2 * 64 + 2) * 4] != 255 || shader_pixels[(60 * 64 + 60) * 4 + 0] != 64 ||
      fixed_pixels[(32 * 64 + 32) * 4 + 2] != 255) {
    fprintf(stderr, "glsl-130: unexpected result (size 0x%x, pixels %d %d %d)\n", size, shader_pixels[(2 * 64 + 2) * 4],
            shader_pixels[(60 * 64 + 60) * 4], fixed_pixels[(32 * 64 + 32) * 4 + 2]);
    exit(1);
  }
  glDeleteTextures(1, &tex);
  glDeleteProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
