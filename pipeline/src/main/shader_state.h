// Shader and program objects (GL 2.1 2.15), generic vertex attributes
// (2.7), and what a draw reads of them: the program in use, its uniform
// block with the built-in state uniforms filled in.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "main/context.h"
#include "shader/glsl.h"

namespace sgl {

struct ShaderObject {
  GLuint name = 0;
  GLenum type = 0;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER
  std::string source;
  bool has_source = false;
  bool compiled = false;
  std::string log;
  std::string compiled_source;  // what the last successful compile read (linking uses it)
  bool delete_pending = false;
  int attachments = 0;
};

struct UniformLocation {
  int uniform;  // index into Executable::uniforms
  int element;  // array element
};

struct ProgramObject {
  GLuint name = 0;
  std::vector<GLuint> attached;
  bool linked = false;
  bool validated = false;
  std::string log;
  std::shared_ptr<glsl::Executable> exe;  // the last successful link
  std::vector<float> uniforms;            // exe's uniform block
  std::vector<UniformLocation> locations;
  std::vector<glsl::AttribBinding> bindings;  // glBindAttribLocation, applied at the next link
  bool delete_pending = false;
};

struct GenericAttrib {
  Vec4 current{{0, 0, 0, 1}};
  ArrayState array;  // glVertexAttribPointer; array.enabled by glEnableVertexAttribArray
  bool normalized = false;
};

struct ShaderState {
  ObjectMap<ShaderObject> shaders;
  ObjectMap<ProgramObject> programs;
  GLuint next_name = 1;
  GLuint current = 0;  // GL_CURRENT_PROGRAM
  GenericAttrib attrib[glsl::kMaxVertexAttribs];
};

ShaderState& shader_state(Context* ctx);
// The program in use with a successful link (null: fixed function).
ProgramObject* active_program(Context* ctx);
// Fills the built-in state uniforms (gl_ModelViewMatrix ...) the program
// reads from the context (waits for queued work when they change).
void update_state_uniforms(Context* ctx, ProgramObject* p);
// Recomputes ctx->program_flags after the program in use or its link changed.
void refresh_program_flags(Context* ctx);
// Whether generic attribute 0 (the vertex position) comes from an array.
inline bool generic_position_array(const Context* ctx) { return ctx->shaders && ctx->shaders->attrib[0].array.enabled; }
// Generic attributes 1.. of element i from their enabled arrays into the
// current values (tnl/arrays.cpp); position: attribute 0's.
void generic_element_attributes(Context* ctx, GLint i);
void generic_element_position(Context* ctx, GLint i, float v[4]);
// The vertex shader of the program in use on the current attributes and
// position v->obj: clip coordinates, colours, texture and fog coordinates.
void run_vertex_program(Context* ctx, Vertex* v);
// At glBegin (and a raster position): the state uniforms of the program in use.
void prepare_vertex_program(Context* ctx);
// The samplers of a draw: each unit's complete texture per target.
void bind_samplers(Context* ctx, glsl::SamplerBinding* out);

}  // namespace sgl
