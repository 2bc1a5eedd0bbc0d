// The GLSL preprocessor (GLSL 1.20 section 3.3): comments, line
// continuations, #define (object and function-like), #undef, #if/#ifdef/
// #ifndef/#elif/#else/#endif with defined, #error, #pragma, #extension,
// #version, #line, __LINE__, __FILE__, __VERSION__ (GL_ES is not defined).
#pragma once
#include <string>
#include <vector>

namespace sgl::glsl {

struct SourceLine {
  int line;  // as #line and the source numbering say
  std::string text;
};

struct Preprocessed {
  bool ok = true;
  int version = 110;
  // `#extension GL_EXT_gpu_shader4' enabled: of it soft has gl_PrimitiveID only
  // (its other features fail to compile as without the directive)
  bool gpu_shader4 = false;
  std::vector<SourceLine> lines;
  std::string log;  // errors and warnings, "0:LINE(COL): error: ..." per line
};

Preprocessed preprocess_glsl(const std::string& source, const char* stage_name);

}  // namespace sgl::glsl
