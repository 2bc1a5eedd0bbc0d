// gltape API model: every GL/GLX/EGL entry point gltape records, generated
// at build time from Khronos' gl.xml and glx.xml (format/gen/).
//
//   #include "gltape/api_model.h"
//   const auto* fn = gltape::api::find_function("glLightfv");
//   for (const auto& p : fn->param_span()) ... p.kind, p.size_rule ...
//   gltape::api::enum_name(0x0004, "PrimitiveType")  -> "GL_TRIANGLES"
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "gltape/api_ids.h"

namespace gltape::api {

// How a value is stored in a trace (see format/SPEC.md, "Values").
enum class Kind : uint8_t {
  Void,
  Bool,
  I8,
  U8,
  I16,
  U16,
  I32,
  U32,
  I64,
  U64,
  F32,
  F64,
  Enum,
  Bitfield,
  Handle,
  String,
  Array,
  Opaque
};

// How the byte count of a pointer parameter is found (format/gen/param_sizes.txt).
enum class SizeRule : uint8_t {
  None,
  Fixed,
  Param,
  Pname,
  Image,
  PackImage,
  Bitmap,
  CallLists,
  Map1,
  Map2,
  Indices,
  MultiIndices,
  ClientArray,
  AttribsGlx,
  AttribsEgl,
  PixelMap,
  TexImage,  // glGetTexImage: a texture level under the pack state (its size asked of GL)
  NotRecorded,
  Unknown,
  ShaderSource,  // glShaderSource: the strings one after another
  Strided,       // n values `stride` bytes apart (IBM_multimode_draw_arrays' modes)
};

enum class Api : uint8_t { GL, GLX, EGL };

struct Param {
  const char* name;
  const char* ctype;  // C type as in the headers, e.g. "const GLfloat *"
  const char* group;  // gl.xml enum group, "" if none
  Kind kind;
  Kind elem;    // element kind when kind == Array
  bool output;  // non-const pointer the implementation writes
  SizeRule size_rule;
  uint8_t nsize_args;
  uint8_t size_args[5];  // indices of the parameters the rule reads
  uint32_t size_value;   // count for Fixed, factor for Param, constants for others
};

struct Function {
  const char* name;
  uint32_t stable_id;  // FNV-1a 32 of the name: never changes
  Api api;
  Kind ret;
  const char* ret_ctype;
  uint8_t nparams;
  const Param* params;
  const char* feature;   // "GL_VERSION_1_1", "GL_EXT_fog_coord", ...
  const char* alias;     // core function an extension function aliases, or ""
  const char* fallback;  // twin a replay resolves when the backend lacks this one, or ""
                         // (the extension function gl.xml aliases to it, or glapi.py's FALLBACKS)

  std::span<const Param> param_span() const { return {params, nparams}; }
};

struct EnumEntry {
  const char* name;
  uint32_t value;
  const char* groups;  // comma-separated gl.xml groups
};

extern const Function kFunctionTable[];
extern const size_t kFunctionCount;
extern const EnumEntry kEnumTable[];  // sorted by value
extern const size_t kEnumCount;

inline std::span<const Function> functions() { return {kFunctionTable, kFunctionCount}; }
inline const Function& function(Fn id) { return kFunctionTable[static_cast<size_t>(id)]; }
inline size_t index_of(const Function* f) { return static_cast<size_t>(f - kFunctionTable); }

// nullptr when the name is not in the model.
const Function* find_function(std::string_view name);

// The enum's name, preferring one in `group`; nullptr if the value has no name.
const char* enum_name(uint32_t value, std::string_view group = {});
// Bitfields print as NAME|NAME (names from `group`), falling back to hex.
std::string bitfield_string(uint32_t value, std::string_view group);
bool enum_value(std::string_view name, uint32_t* value);

// Bytes of one element of a scalar kind (0 for Void/String/Array/Opaque).
size_t kind_size(Kind k);
const char* kind_name(Kind k);

}  // namespace gltape::api
