// The API model generated from gl.xml: scope, kinds, sizes, enum names.
#include <gtest/gtest.h>

#include <set>

#include "gltape/api_model.h"
#include "gltape/call_format.h"

using namespace gltape;

TEST(ApiModel, CoversGl15AndTheListedExtensions) {
  for (const char* name : {"glBegin", "glVertex3f", "glTexImage3D", "glActiveTexture", "glBlendFuncSeparate",
                           "glBindBuffer", "glBeginQuery", "glMultiTexCoord4fARB", "glLoadTransposeMatrixfARB",
                           "glPointParameterfARB", "glWindowPos2iARB", "glBindTextureEXT", "glLockArraysEXT",
                           "glDrawRangeElementsEXT", "glTexImage3DEXT", "glBlendColorEXT", "glBlendEquationEXT",
                           "glFogCoordfEXT", "glSecondaryColor3fEXT", "glMultiDrawArraysEXT",
                           "glBindFramebufferEXT", "glCompressedTexImage2DARB", "glXSwapBuffers",
                           "glXGetProcAddressARB", "glXCreateContextAttribsARB", "eglSwapBuffers", "eglGetProcAddress"})
    EXPECT_NE(api::find_function(name), nullptr) << name;
  EXPECT_EQ(api::find_function("glUseProgram"), nullptr) << "GL 2.0 is out of scope";
  EXPECT_EQ(api::find_function("glNoSuchThing"), nullptr);
}

TEST(ApiModel, StableIdsAreUniqueHashesOfNames) {
  std::set<uint32_t> ids;
  for (const auto& f : api::functions()) EXPECT_TRUE(ids.insert(f.stable_id).second) << f.name;
}

TEST(ApiModel, KindsAndSizeRules) {
  const auto* v = api::find_function("glVertex3f");
  ASSERT_EQ(v->nparams, 3);
  EXPECT_EQ(v->params[0].kind, api::Kind::F32);
  const auto* l = api::find_function("glLightfv");
  EXPECT_EQ(l->params[1].kind, api::Kind::Enum);
  EXPECT_STREQ(l->params[1].group, "LightParameter");
  EXPECT_EQ(l->params[2].kind, api::Kind::Array);
  EXPECT_EQ(l->params[2].elem, api::Kind::F32);
  EXPECT_EQ(l->params[2].size_rule, api::SizeRule::Pname);
  EXPECT_EQ(l->params[2].size_args[0], 1);
  const auto* m = api::find_function("glMultMatrixf");
  EXPECT_EQ(m->params[0].size_rule, api::SizeRule::Fixed);
  EXPECT_EQ(m->params[0].size_value, 16u);
  const auto* t = api::find_function("glTexImage2D");
  EXPECT_EQ(t->params[8].size_rule, api::SizeRule::Image);
  const auto* g = api::find_function("glGenTextures");
  EXPECT_TRUE(g->params[1].output);
  EXPECT_EQ(g->params[1].size_rule, api::SizeRule::Param);
  const auto* alias = api::find_function("glTexImage3DEXT");
  EXPECT_EQ(alias->params[9].size_rule, api::SizeRule::Image) << "aliases inherit the core function's rule";
  // Every input pointer of a GL function has a size rule.
  for (const auto& f : api::functions())
    for (const auto& p : f.param_span())
      if (p.kind == api::Kind::Array) {
        EXPECT_NE(p.size_rule, api::SizeRule::Unknown) << f.name << " " << p.name;
      }
}

TEST(ApiModel, EnumsPrintByName) {
  EXPECT_STREQ(api::enum_name(0x0004, "PrimitiveType"), "GL_TRIANGLES");
  EXPECT_STREQ(api::enum_name(0x0000, "PrimitiveType"), "GL_POINTS");
  EXPECT_STREQ(api::enum_name(0x1201, "LightParameter"), "GL_DIFFUSE");
  EXPECT_STREQ(api::enum_name(0x0DE1), "GL_TEXTURE_2D");
  EXPECT_EQ(api::bitfield_string(0x4100, "ClearBufferMask"), "GL_DEPTH_BUFFER_BIT|GL_COLOR_BUFFER_BIT");
  uint32_t v = 0;
  EXPECT_TRUE(api::enum_value("GL_BLEND", &v));
  EXPECT_EQ(v, 0x0BE2u);
}

TEST(CallFormat, PrintsLikeTheDump) {
  trace::TraceFunction fn;
  fn.name = "glLightfv";
  fn.params = {{api::Kind::Enum, api::Kind::Void, "light", "LightName"},
               {api::Kind::Enum, api::Kind::Void, "pname", "LightParameter"},
               {api::Kind::Array, api::Kind::F32, "params", ""}};
  trace::Call c;
  c.number = 12;
  c.fn = &fn;
  c.nargs = 3;
  c.args[0].u = 0x4000;
  c.args[1].u = 0x1203;
  float pos[4] = {1, 2.5f, 3, 0};
  c.args[2].tag = trace::Value::Tag::Data;
  c.args[2].data = reinterpret_cast<const uint8_t*>(pos);
  c.args[2].size = sizeof pos;
  EXPECT_EQ(trace::format_call(c), "12 glLightfv(GL_LIGHT0, GL_POSITION, {1, 2.5, 3, 0})");
}
