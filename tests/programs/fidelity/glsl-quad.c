/*
 * glsl-quad.c - GL 2.0 shaders as GL 1.x programs use them on today's
 * drivers (piglit's GL 1.x tests, freeglut): glCreateShader, glShaderSource
 * of two strings (one with an explicit length, one NUL-terminated),
 * glCompileShader, glGetShaderiv/glGetShaderInfoLog, glCreateProgram,
 * glAttachShader, glBindAttribLocation, glLinkProgram, glGetProgramiv,
 * glGetAttribLocation, glGetUniformLocation, glUniform4f/glUniform4fv/
 * glUniform1i (a sampler), and generic vertex attributes from client memory
 * (glVertexAttribPointer, normalized bytes among them) and from a buffer
 * object; then glUseProgram(0) and a fixed-function quad.
 *
 * Every edge lies on pixel boundaries and the 2x2 texture is sampled
 * GL_NEAREST at pixel centres away from its texel edges, with tints of 0 or
 * 1 per channel: a replay must give back both readbacks exactly. A replay
 * that lost the shader calls draws the quads with fixed function (white,
 * untextured) and differs.
 */
#include <string.h>

#include "fidelity.h"

static const char* const vs_src[2] = {
    "#version 110\n"
    "attribute vec2 pos;\n"
    "attribute vec2 tc;\n",
    "varying vec2 v_tc;\n"
    "void main() {\n"
    "    gl_Position = vec4(pos / 32.0 - 1.0, 0.0, 1.0);\n"
    "    v_tc = tc;\n"
    "}\n"};

static const char* const fs_src[2] = {
    "#version 110\n"
    "uniform vec4 tint;\n"
    "uniform sampler2D tex;\n"
    "THIS PART IS CUT OFF BY THE LENGTH",
    "varying vec2 v_tc;\n"
    "void main() {\n"
    "    gl_FragColor = texture2D(tex, v_tc) * tint;\n"
    "}\n"};

static GLuint compile(GLenum type, const char* const* src, const GLint* length) {
  GLuint s = glCreateShader(type);
  GLint ok = 0, log_length = 0;
  char log[1024];
  glShaderSource(s, 2, src, length);
  glCompileShader(s);
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &log_length);
  glGetShaderInfoLog(s, sizeof log, NULL, log);
  if (!ok) {
    fprintf(stderr, "glsl-quad: shader did not compile: %s\n", log);
    exit(1);
  }
  return s;
}

static void draw(void) {
  static GLubyte shader_pixels[64 * 64 * 4], fixed_pixels[64 * 64 * 4];
  /* a 2x2 texture: red, green / blue, white */
  static const GLubyte texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  /* client memory quad (0,0)-(32,32), texture coordinates as normalized bytes */
  static const GLfloat client_pos[8] = {0, 0, 32, 0, 32, 32, 0, 32};
  static const GLubyte client_tc[8] = {0, 0, 255, 0, 255, 255, 0, 255};
  /* buffer object quad (32,16)-(64,48): positions then float texture coordinates */
  static const GLfloat vbo_data[16] = {32, 16, 64, 16, 64, 48, 32, 48, 0, 0, 1, 0, 1, 1, 0, 1};
  static const GLfloat tint2[4] = {1.0f, 0.0f, 1.0f, 1.0f};
  const GLint fs_length[2] = {(GLint)(strstr(fs_src[0], "THIS") - fs_src[0]), -1};
  GLuint vs, fs, prog, tex, vbo;
  GLint ok = 0, uniforms = 0, size = 0, current = 0, tc_loc, tint_loc, tex_loc, missing_loc;
  GLenum type = 0;
  GLsizei length = 0;
  char name[64], log[1024];

  vs = compile(GL_VERTEX_SHADER, vs_src, NULL);
  fs = compile(GL_FRAGMENT_SHADER, fs_src, fs_length);
  prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glBindAttribLocation(prog, 0, "pos");
  glLinkProgram(prog);
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  glGetProgramInfoLog(prog, sizeof log, NULL, log);
  if (!ok) {
    fprintf(stderr, "glsl-quad: program did not link: %s\n", log);
    exit(1);
  }
  glGetProgramiv(prog, GL_ACTIVE_UNIFORMS, &uniforms);
  glGetActiveUniform(prog, 0, sizeof name, &length, &size, &type, name);
  tc_loc = glGetAttribLocation(prog, "tc");
  tint_loc = glGetUniformLocation(prog, "tint");
  tex_loc = glGetUniformLocation(prog, "tex");
  missing_loc = glGetUniformLocation(prog, "not_there");
  if (uniforms != 2 || tc_loc < 0 || tint_loc < 0 || tex_loc < 0 || missing_loc != -1 || !glIsProgram(prog)) {
    fprintf(stderr, "glsl-quad: uniforms %d, locations %d %d %d %d\n", uniforms, tc_loc, tint_loc, tex_loc,
            missing_loc);
    exit(1);
  }

  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

  glViewport(0, 0, 64, 64);
  glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(prog);
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  glUniform1i(tex_loc, 0);
  glUniform4f(tint_loc, 1.0f, 1.0f, 1.0f, 1.0f);
  glUniform4f(missing_loc, 0.0f, 0.0f, 0.0f, 0.0f); /* location -1: ignored */

  /* generic attributes from client memory */
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, client_pos);
  glVertexAttribPointer((GLuint)tc_loc, 2, GL_UNSIGNED_BYTE, GL_TRUE, 0, client_tc);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray((GLuint)tc_loc);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);

  /* from a buffer object, another tint */
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof vbo_data, vbo_data, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (const void*)0);
  glVertexAttribPointer((GLuint)tc_loc, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(GLfloat), (const void*)(8 * sizeof(GLfloat)));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUniform4fv(tint_loc, 1, tint2);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, shader_pixels);

  /* fixed function again: an untextured yellow quad over the top left */
  glUseProgram(0);
  glDisableVertexAttribArray(0);
  glDisableVertexAttribArray((GLuint)tc_loc);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3ub(255, 255, 0);
  glBegin(GL_QUADS);
  glVertex2f(0, 40);
  glVertex2f(24, 40);
  glVertex2f(24, 64);
  glVertex2f(0, 64);
  glEnd();
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, fixed_pixels);

  if (current != (GLint)prog || shader_pixels[0] != 255 || shader_pixels[1] != 0 ||
      shader_pixels[(20 * 64 + 40) * 4 + 1] != 0) {
    fprintf(stderr, "glsl-quad: unexpected result (current program %d, pixel %d,%d,%d)\n", current, shader_pixels[0],
            shader_pixels[1], shader_pixels[2]);
    exit(1);
  }

  glDeleteBuffers(1, &vbo);
  glDeleteTextures(1, &tex);
  glDeleteProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
