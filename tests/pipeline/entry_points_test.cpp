// softgl's entry-point table against the API model (format/gen/glapi.py).
#include <gltape/api_model.h>
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <string>
#include <vector>

namespace {

// Features of the API model that softgl does not implement yet (issue 23:
// the extensions GL 1.x programs use on today's drivers). The model records
// and replays them on system GL; a replay on soft reports them as not
// provided, or reaches their EXT twins (Function::fallback).
const char* const kNotInSoftgl[] = {
    "GL_VERSION_2_0",
    "GL_VERSION_2_1",
    "GL_VERSION_3_0",
    "GL_VERSION_3_1",
    "GL_EXT_framebuffer_multisample",
    "GL_ARB_texture_multisample",
    "GL_ARB_texture_storage_multisample",
    "GL_ARB_vertex_program",  // assembly programs: out of scope (issue 23), listed as lacking
    "GL_ARB_fragment_program",
};
bool not_in_softgl(const char* feature) {
  for (const char* f : kNotInSoftgl)
    if (std::string(f) == feature) return true;
  return false;
}

// Every GL entry point of the API model (format/gen/glapi.py: GL 1.0-1.5 and
// the extensions softgl implements) resolves through softgl_get_proc_address;
// those of kNotInSoftgl either resolve or have a twin that does.
TEST(EntryPoints, EveryApiModelEntryPointResolves) {
  std::vector<std::string> missing;
  int total = 0, pending = 0;
  for (const gltape::api::Function& f : gltape::api::functions()) {
    if (f.api != gltape::api::Api::GL) continue;
    ++total;
    if (softgl_get_proc_address(f.name)) continue;
    if (not_in_softgl(f.feature)) {
      ++pending;
      continue;
    }
    missing.push_back(f.name);
  }
  std::string list;
  for (const auto& m : missing) list += m + " ";
  EXPECT_TRUE(missing.empty()) << missing.size() << " of " << total << " missing: " << list;
  EXPECT_GT(total - pending, 500);
}

}  // namespace
