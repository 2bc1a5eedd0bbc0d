/*
 * uniform-block.c - a GLSL 1.40 uniform block fed from a buffer bound with
 * glBindBufferBase (GL 3.0/3.1, on every compatibility context piglit's GL
 * 1.x tests run in): the capture must record the indexed binding, or the
 * replayed program reads a block with no buffer (Mesa crashed in
 * glRasterPos so). The colour the block gives is drawn and read back; the
 * replay must give it back exactly. Soft has no GLSL 1.40.
 */
#include "fidelity.h"

static const char* const vs =
    "#version 140\n"
    "in vec4 position;\n"
    "uniform block { vec4 tint; vec4 offset; };\n"
    "out vec4 colour;\n"
    "void main() { gl_Position = position + offset; colour = tint; }\n";
static const char* const fs =
    "#version 140\n"
    "in vec4 colour;\n"
    "out vec4 result;\n"
    "void main() { result = colour; }\n";

static PFNGLBINDBUFFERBASEPROC bind_buffer_base;
static PFNGLGETUNIFORMBLOCKINDEXPROC block_index;
static PFNGLUNIFORMBLOCKBINDINGPROC block_binding;

static void draw(void) {
  static const GLfloat block[8] = {0.25f, 0.5f, 1.0f, 1.0f, 0.25f, 0, 0, 0};
  static const GLfloat quad[] = {-0.75f, -0.75f, 0.5f, -0.75f, 0.5f, 0.5f, -0.75f, 0.5f};
  static GLubyte pixels[32 * 32 * 4];
  GLuint program = glCreateProgram(), shaders[2], buffer;
  GLint linked = 0;
  int i;
  bind_buffer_base = (PFNGLBINDBUFFERBASEPROC)(void (*)(void))glutGetProcAddress("glBindBufferBase");
  block_index = (PFNGLGETUNIFORMBLOCKINDEXPROC)(void (*)(void))glutGetProcAddress("glGetUniformBlockIndex");
  block_binding = (PFNGLUNIFORMBLOCKBINDINGPROC)(void (*)(void))glutGetProcAddress("glUniformBlockBinding");
  if (!bind_buffer_base || !block_index || !block_binding) {
    fprintf(stderr, "uniform-block: no uniform buffer objects\n");
    exit(1);
  }
  for (i = 0; i < 2; ++i) {
    shaders[i] = glCreateShader(i ? GL_FRAGMENT_SHADER : GL_VERTEX_SHADER);
    glShaderSource(shaders[i], 1, i ? &fs : &vs, NULL);
    glCompileShader(shaders[i]);
    glAttachShader(program, shaders[i]);
  }
  glBindAttribLocation(program, 0, "position");
  glLinkProgram(program);
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    fprintf(stderr, "uniform-block: link failed\n");
    exit(1);
  }
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_UNIFORM_BUFFER, buffer);
  glBufferData(GL_UNIFORM_BUFFER, sizeof block, block, GL_STATIC_DRAW);
  block_binding(program, block_index(program, "block"), 3);
  bind_buffer_base(GL_UNIFORM_BUFFER, 3, buffer);
  glViewport(0, 0, 32, 32);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(program);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, quad);
  glEnableVertexAttribArray(0);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisableVertexAttribArray(0);
  glUseProgram(0);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glDeleteBuffers(1, &buffer);
  glDeleteProgram(program);
  glDeleteShader(shaders[0]);
  glDeleteShader(shaders[1]);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 32, 32, draw); }
