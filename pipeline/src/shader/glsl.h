// GLSL 1.10/1.20 (the GL 2.0/2.1 shading language): types, the typed syntax
// tree the front end builds, and the linked executable the interpreter runs.
//
//   CompiledShader cs = compile_glsl(source, ShaderStage::kFragment);   // cs.ok, cs.log
//   auto exe = link_glsl({&vs_unit, &fs_unit}, &log);                  // null on a link error
//   ShaderInvocation inv(*exe->stage[kFragment], uniforms, textures);
//   inv.run();                                                          // false: discard
//
// Every value is a flat array of floats (ints and bools stored exactly as
// floats): a vector its components, a matrix its columns, a struct its
// fields in order, an array its elements. Variables live at fixed offsets
// of one memory array per invocation (GLSL has no recursion, so every
// function's locals get their own place); uniforms in the program's
// uniform block.
#pragma once
#include <GL/gl.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sgl {

struct TextureObject;
struct TextureParams;

namespace glsl {

enum class ShaderStage : uint8_t { kVertex = 0, kFragment = 1 };

enum class Base : uint8_t { kVoid, kFloat, kInt, kBool, kSampler, kStruct };

struct StructType;

struct Type {
  Base base = Base::kVoid;
  uint8_t rows = 1;    // vector size; a matrix's rows
  uint8_t cols = 1;    // a matrix's columns (1: not a matrix)
  int array = 0;       // element count of an array (0: not an array)
  GLenum sampler = 0;  // GL_SAMPLER_2D ...
  const StructType* st = nullptr;

  bool is_array() const { return array > 0; }
  bool is_matrix() const { return cols > 1 && array == 0; }
  bool is_scalar() const { return rows == 1 && cols == 1 && array == 0 && base != Base::kStruct; }
  bool is_vector() const { return rows > 1 && cols == 1 && array == 0; }
  bool is_numeric() const { return (base == Base::kFloat || base == Base::kInt) && array == 0; }
  int element_size() const;  // floats of one element
  int size() const { return element_size() * (array > 0 ? array : 1); }
  Type element() const {  // of an array
    Type t = *this;
    t.array = 0;
    return t;
  }
  bool operator==(const Type& o) const {
    return base == o.base && rows == o.rows && cols == o.cols && array == o.array && sampler == o.sampler && st == o.st;
  }
  bool operator!=(const Type& o) const { return !(*this == o); }
};

struct StructField {
  std::string name;
  Type type;
  int offset;
};
struct StructType {
  std::string name;
  std::vector<StructField> fields;
  int size = 0;
};

Type scalar_type(Base b);
Type vector_type(Base b, int n);
Type matrix_type(int cols, int rows);
std::string type_name(const Type& t);
// The GL enum of a type (GL_FLOAT_VEC3, GL_SAMPLER_2D, ...), 0 for structs.
GLenum type_gl_enum(const Type& t);

enum class Qualifier : uint8_t { kNone, kConst, kAttribute, kVarying, kUniform, kIn, kOut, kInOut };

enum class Storage : uint8_t { kMemory, kUniform };

struct Variable {
  std::string name;
  Type type;
  Qualifier qual = Qualifier::kNone;
  Storage storage = Storage::kMemory;
  int offset = -1;  // in the invocation memory or the uniform block
  bool builtin = false;
  bool read_only = false;
  bool used = false;               // read or written by some statement
  bool flat = false;               // GLSL 1.30 `flat' (a varying: not interpolated)
  std::vector<float> const_value;  // a const with a constant initializer
  int line = 0;
};

struct Function;

enum class ExprOp : uint8_t {
  kConst,
  kVar,
  kIndex,
  kField,
  kSwizzle,
  kCall,
  kBuiltin,
  kConstruct,
  kNeg,
  kNot,
  kPreInc,
  kPreDec,
  kPostInc,
  kPostDec,
  kAdd,
  kSub,
  kMul,
  kDiv,
  kLess,
  kGreater,
  kLessEq,
  kGreaterEq,
  kEq,
  kNotEq,
  kAnd,
  kOr,
  kXor,
  kAssign,
  kAddAssign,
  kSubAssign,
  kMulAssign,
  kDivAssign,
  kTernary,
  kComma,
  // GLSL 1.30 5.9 integer operators (operands int scalars or vectors)
  kMod,
  kBitAnd,
  kBitOr,
  kBitXor,
  kShl,
  kShr,
  kBitNot,
};

struct Expr {
  ExprOp op;
  Type type;
  int line = 0;
  std::vector<Expr*> args;
  std::vector<float> value;  // kConst
  Variable* var = nullptr;   // kVar
  int field_offset = 0;      // kField
  uint8_t swizzle[4] = {0, 0, 0, 0};
  int nswizzle = 0;        // kSwizzle
  Function* fn = nullptr;  // kCall
  int builtin = -1;        // kBuiltin
  bool constant = false;   // a constant expression (value holds it)
};

// kSwitch (GLSL 1.30 6.2): expr the selector, list the body's statements
// with its kCase labels among them (expr the label's constant, null for
// default).
enum class StmtOp : uint8_t {
  kExpr,
  kDecl,
  kBlock,
  kIf,
  kFor,
  kWhile,
  kDoWhile,
  kReturn,
  kBreak,
  kContinue,
  kDiscard,
  kSwitch,
  kCase
};

struct Stmt {
  StmtOp op;
  int line = 0;
  Expr* expr = nullptr;     // expression, condition, return value
  Expr* step = nullptr;     // for
  Stmt* init = nullptr;     // for
  Stmt* body = nullptr;     // loops, if's then
  Stmt* other = nullptr;    // else
  Variable* var = nullptr;  // kDecl (one declarator; lists become blocks)
  Expr* init_expr = nullptr;
  std::vector<Stmt*> list;  // kBlock
};

struct Function {
  std::string name;
  Type ret;
  std::vector<Variable*> params;
  std::vector<Qualifier> param_qual;  // kIn, kOut, kInOut
  Stmt* body = nullptr;               // null: a prototype only
  Function* definition = nullptr;     // resolved at link for prototypes
  int line = 0;
  Variable* ret_var = nullptr;   // where a return statement puts the value (non-void functions)
  std::vector<Function*> calls;  // user functions its body calls (recursion is a link error)
};

// Everything one compilation allocates (the tree is arena-like: freed at once).
struct Unit {
  ShaderStage stage;
  int version = 110;
  std::vector<std::unique_ptr<Expr>> exprs;
  std::vector<std::unique_ptr<Stmt>> stmts;
  std::vector<std::unique_ptr<Variable>> vars;
  std::vector<std::unique_ptr<Function>> functions;
  std::vector<std::unique_ptr<StructType>> structs;
  std::vector<Variable*> globals;   // in declaration order, built-ins first
  std::vector<Stmt*> global_inits;  // declarations of globals with initializers, in order
  bool uses_derivatives = false;
  bool uses_discard = false;
};

struct CompiledShader {
  bool ok = false;
  std::string log;
  std::shared_ptr<Unit> unit;
};

CompiledShader compile_glsl(const std::string& source, ShaderStage stage);

// One uniform of the linked program: a basic-typed leaf (struct and array
// uniforms are split into name.field / name[i] entries as GL 2.1 2.15.3 says
// for glGetActiveUniform and locations).
struct UniformInfo {
  std::string name;  // "u", "s.f", "a[0]" (an array's entry names its first element)
  Type type;         // element type for arrays
  int array = 1;     // elements (1 for a non-array)
  int offset;        // in the uniform block
  bool builtin;      // gl_* state
};

struct AttribInfo {
  std::string name;
  Type type;
  int offset;    // in the vertex invocation memory
  int location;  // bound at link
};

// A user varying written by the vertex and read by the fragment stage. Soft's
// vertices and fragments carry it in the texture coordinates the fragment
// stage does not read as gl_TexCoord (kMaxTextureCoords vec4s, seen as one
// array of floats): clipping and every rasterizer interpolate them, and
// perspective-correct, as GLSL 1.10 4.3.6 asks of varyings.
struct VaryingSlot {
  std::string name;
  int size;
  int vs_offset, fs_offset;  // vs_offset -1: no vertex shader (the value is undefined)
  int slot;                  // first float in the texture coordinates (texcoord[slot / 4][slot % 4])
  bool flat = false;         // GLSL 1.30 `flat': the provoking vertex's value over the whole primitive
};

constexpr int kMaxVaryingFloats = 32;
constexpr int kMaxVertexAttribs = 16;
constexpr int kMaxUniformComponents = 1024;
constexpr int kMaxTextureCoords = 8;  // gl_MaxTextureCoords (the context's units)
constexpr int kMaxClipDistances = 8;  // gl_MaxClipDistances (the context's user clip planes)

struct StageExecutable {
  ShaderStage stage;
  std::vector<std::shared_ptr<Unit>> units;  // own the trees (one or more shaders of the stage)
  Function* main = nullptr;
  int memory_size = 0;
  std::vector<Variable*> globals;
  // offsets of the built-in inputs and outputs (-1: not declared in this stage)
  int off[64];
  bool uses_derivatives = false;
  bool uses_discard = false;
  bool writes_depth = false;
  bool writes_clip_distance = false;  // vertex stage: gl_ClipDistance replaces the user planes' distances
  bool reads_primitive_id = false;    // fragment stage: gl_PrimitiveID
  std::vector<VaryingSlot> varyings;  // the user varyings the stage writes (vertex) or reads (fragment)
  // fragment stage: where the colour is: a GLSL 1.30 `out' variable, else
  // gl_FragData (when written), else gl_FragColor; -1: none is declared
  int color_output = -1;
};

// Built-in variable slots of StageExecutable::off.
enum BuiltinSlot {
  kVertexIn,
  kColorIn,
  kSecondaryColorIn,
  kNormalIn,
  kMultiTexCoord0In,
  kFogCoordIn = kMultiTexCoord0In + 8,
  kPositionOut,
  kPointSizeOut,
  kClipVertexOut,
  kFrontColorOut,
  kBackColorOut,
  kFrontSecondaryOut,
  kBackSecondaryOut,
  kTexCoordVar,
  kFogFragCoordVar,
  kFragCoordIn,
  kFrontFacingIn,
  kFragColorOut,
  kFragDataOut,
  kFragDepthOut,
  kPointCoordIn,
  kClipDistanceOut,  // GLSL 1.30
  kPrimitiveIdIn,    // EXT_gpu_shader4
  kFsColorIn,
  kFsSecondaryIn,
  kBuiltinSlotCount
};

struct Executable {
  std::unique_ptr<StageExecutable> stage[2];  // null: fixed function for that stage
  std::vector<UniformInfo> uniforms;
  int uniform_size = 0;
  std::vector<float> uniform_init;  // zeros (GL 2.1: uniforms start at 0)
  std::vector<AttribInfo> attribs;
  std::vector<VaryingSlot> varyings;
  int varying_floats = 0;
  bool flat_varyings = false;  // some varying is flat
  // state uniforms used (by name, offset) for the context to fill at a draw
  std::vector<std::pair<std::string, int>> state_uniforms;
};

struct AttribBinding {
  std::string name;
  int location;
};

// Links the compiled units (each compiled again by the caller from the
// source of its last compile); null on error, with the reasons in *log.
std::unique_ptr<Executable> link_glsl(const std::vector<std::shared_ptr<Unit>>& vertex,
                                      const std::vector<std::shared_ptr<Unit>>& fragment,
                                      const std::vector<AttribBinding>& bindings, std::string* log);

// What a sampler reads: the texture of its unit for its target, or null
// (incomplete or none: the lookup returns (0, 0, 0, 1)).
// Left unset when made (a FragmentState is made per primitive and only a
// program's fills it): bind_samplers or none() give it its values.
// The textures a program's samplers read, in slots: a program's samplers
// name at most kMaxTextureCoords distinct image units (the fragment stage's
// GL_MAX_TEXTURE_IMAGE_UNITS), of the context's kMaxTextureImageUnits.
struct SamplerBinding {
  int unit[kMaxTextureCoords];                     // the image unit of each slot (-1: none)
  const TextureObject* tex[kMaxTextureCoords][4];  // by slot, by target (kTex1D .. kTexCube order)
  // the sampling state of each: a sampler object's bound to the unit, else the texture's
  const TextureParams* params[kMaxTextureCoords][4];
  float lod_bias[kMaxTextureCoords];  // the unit's GL_TEXTURE_LOD_BIAS
  SamplerBinding() {}
  static SamplerBinding none() {
    SamplerBinding b;
    for (int& u : b.unit) u = -1;
    for (auto& unit : b.tex)
      for (auto& t : unit) t = nullptr;
    for (auto& unit : b.params)
      for (auto& p : unit) p = nullptr;
    for (float& bias : b.lod_bias) bias = 0.0f;
    return b;
  }
  int slot_of(int image_unit) const {
    for (int s = 0; s < kMaxTextureCoords; ++s)
      if (unit[s] == image_unit) return s;
    return -1;
  }
};

// One run of a stage. memory: memory_size floats, the inputs written at the
// offsets in StageExecutable::off and the varyings' offsets.
struct Invocation {
  const StageExecutable* exe;
  const float* uniforms;
  const SamplerBinding* samplers;
  float* memory;
  // Fragment derivatives: the values each texture lookup's coordinate and
  // each dFdx/dFdy argument took at the neighbour pixels (x+1, y) and
  // (x, y+1), recorded by runs with probe set (lookups return 0 there).
  bool probe = false;
  std::vector<float>* record = nullptr;    // probe runs append here
  const std::vector<float>* dx = nullptr;  // the (x+1, y) run's record
  const std::vector<float>* dy = nullptr;  // the (x, y+1) run's record
  size_t cursor = 0;
  bool discarded = false;
};

// Runs the global initializers and main(); false when the fragment was discarded.
bool run_invocation(Invocation* inv);

}  // namespace glsl
}  // namespace sgl
