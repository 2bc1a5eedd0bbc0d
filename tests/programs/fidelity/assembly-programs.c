/*
 * assembly-programs.c - ARB_vertex_program and ARB_fragment_program, the
 * shaders of GL 1.x-era games: program objects of their own names, program
 * strings, local and environment parameters, a generic attribute array set
 * with glVertexAttribPointerARB from client memory. The capture must record
 * all of it (the functions are in the API model) and the replay must give
 * back every readback and query exactly. Soft does not implement the
 * extensions: its replay lists them as lacking.
 */
#include "fidelity.h"

#include <string.h>

/* The extensions' entry points, asked of GL as programs do (libGL need not
 * export them). */
static PFNGLGENPROGRAMSARBPROC gen_programs;
static PFNGLBINDPROGRAMARBPROC bind_program;
static PFNGLPROGRAMSTRINGARBPROC program_string;
static PFNGLPROGRAMLOCALPARAMETER4FARBPROC program_local;
static PFNGLPROGRAMENVPARAMETER4FARBPROC program_env;
static PFNGLGETPROGRAMIVARBPROC get_program;
static PFNGLVERTEXATTRIBPOINTERARBPROC attrib_pointer;
static PFNGLENABLEVERTEXATTRIBARRAYARBPROC enable_attrib;
static PFNGLDISABLEVERTEXATTRIBARRAYARBPROC disable_attrib;
static PFNGLISPROGRAMARBPROC is_program;
static PFNGLDELETEPROGRAMSARBPROC delete_programs;

#define GET(var, type, name) var = (type)(void (*)(void))glutGetProcAddress(name)
static void get_entry_points(void) {
  GET(gen_programs, PFNGLGENPROGRAMSARBPROC, "glGenProgramsARB");
  GET(bind_program, PFNGLBINDPROGRAMARBPROC, "glBindProgramARB");
  GET(program_string, PFNGLPROGRAMSTRINGARBPROC, "glProgramStringARB");
  GET(program_local, PFNGLPROGRAMLOCALPARAMETER4FARBPROC, "glProgramLocalParameter4fARB");
  GET(program_env, PFNGLPROGRAMENVPARAMETER4FARBPROC, "glProgramEnvParameter4fARB");
  GET(get_program, PFNGLGETPROGRAMIVARBPROC, "glGetProgramivARB");
  GET(attrib_pointer, PFNGLVERTEXATTRIBPOINTERARBPROC, "glVertexAttribPointerARB");
  GET(enable_attrib, PFNGLENABLEVERTEXATTRIBARRAYARBPROC, "glEnableVertexAttribArrayARB");
  GET(disable_attrib, PFNGLDISABLEVERTEXATTRIBARRAYARBPROC, "glDisableVertexAttribArrayARB");
  GET(is_program, PFNGLISPROGRAMARBPROC, "glIsProgramARB");
  GET(delete_programs, PFNGLDELETEPROGRAMSARBPROC, "glDeleteProgramsARB");
}

static const char vertex_program[] =
    "!!ARBvp1.0\n"
    "PARAM scale = program.local[0];\n"
    "ATTRIB pos = vertex.attrib[0];\n"
    "ATTRIB tint = vertex.attrib[6];\n"
    "MUL result.position, pos, scale;\n"
    "MOV result.position.w, 1.0;\n"
    "MOV result.color, tint;\n"
    "END\n";
static const char fragment_program[] =
    "!!ARBfp1.0\n"
    "PARAM gain = program.env[2];\n"
    "MUL result.color, fragment.color, gain;\n"
    "END\n";

static void draw(void) {
  static const GLfloat quad[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  static const GLubyte tints[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  static GLubyte pixels[32 * 32 * 4];
  GLuint programs[2];
  GLint native = 0, error_position = 0;
  get_entry_points();
  if (!gen_programs || !program_string || !attrib_pointer) {
    fprintf(stderr, "assembly-programs: GL_ARB_vertex_program/GL_ARB_fragment_program missing\n");
    exit(1);
  }
  glViewport(0, 0, 32, 32);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  gen_programs(2, programs);
  bind_program(GL_VERTEX_PROGRAM_ARB, programs[0]);
  program_string(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB, (GLsizei)strlen(vertex_program), vertex_program);
  glGetIntegerv(GL_PROGRAM_ERROR_POSITION_ARB, &error_position);
  program_local(GL_VERTEX_PROGRAM_ARB, 0, 0.75f, 0.5f, 1, 1);
  bind_program(GL_FRAGMENT_PROGRAM_ARB, programs[1]);
  program_string(GL_FRAGMENT_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB, (GLsizei)strlen(fragment_program),
                 fragment_program);
  get_program(GL_FRAGMENT_PROGRAM_ARB, GL_PROGRAM_UNDER_NATIVE_LIMITS_ARB, &native);
  program_env(GL_FRAGMENT_PROGRAM_ARB, 2, 0.5f, 1, 0.75f, 1);
  glEnable(GL_VERTEX_PROGRAM_ARB);
  glEnable(GL_FRAGMENT_PROGRAM_ARB);
  attrib_pointer(0, 2, GL_FLOAT, GL_FALSE, 0, quad);
  attrib_pointer(6, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, tints);
  enable_attrib(0);
  enable_attrib(6);
  glDrawArrays(GL_QUADS, 0, 4);
  disable_attrib(0);
  disable_attrib(6);
  glDisable(GL_VERTEX_PROGRAM_ARB);
  glDisable(GL_FRAGMENT_PROGRAM_ARB);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  if (!is_program(programs[1])) fprintf(stderr, "assembly-programs: glIsProgramARB says no\n");
  delete_programs(2, programs);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 32, 32, draw); }
