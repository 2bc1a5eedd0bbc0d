// The result model as nlohmann JSON values, inside conformance/: results.json
// (results.cpp) and the worker pipe of `gltape compare` (compare_run.cpp).
// Objects keep the order their members were set in (ordered_json), so
// results.json lists fields in the order results.cpp writes them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "gltape/conformance/results.h"

namespace gltape::conformance {

using Json = nlohmann::ordered_json;

Json to_json(const TraceResult& t);
Json to_json(const RunResults& r);
// Lenient, as a results file may come from an older or newer gltape: a field
// that is absent or of another type takes its default.
bool from_json(const Json& j, TraceResult* out, std::string* error);
bool from_json(const Json& j, RunResults* out, std::string* error);

// j[key] when j is an object that has it, else a null value.
const Json& member(const Json& j, const char* key);
// The string, or "" when j is not a string.
std::string text(const Json& j);

}  // namespace gltape::conformance
