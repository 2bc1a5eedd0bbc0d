// Text form of trace records, as `gltape dump` prints them:
//   123 glLightfv(GL_LIGHT0, GL_POSITION, {1, 1, 1, 0})
//   456 glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, blob(12288 bytes, #5f0c1e2a9b3d4c11))
#pragma once

#include <string>

#include "gltape/trace_reader.h"

namespace gltape::trace {

// One value, enums by name (using the parameter's enum group).
std::string format_value(const Value& v, const ParamDef* param);
// "NUMBER name(args) = ret" without a trailing newline.
std::string format_call(const Call& call);
// Non-call records ("-- frame 3 end (300x300)", "-- context 1 created ...").
std::string format_event(const Record& rec);

}  // namespace gltape::trace
