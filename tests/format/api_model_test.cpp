// The API model generated from gl.xml: scope, kinds, sizes, enum names.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "format_test_util.h"
#include "gltape/api_model.h"
#include "gltape/call_format.h"
#include "gltape/gl_sizes.h"

using namespace gltape;

TEST(ApiModel, CoversGl15AndTheListedExtensions) {
  for (const char* name : {"glBegin",
                           "glVertex3f",
                           "glTexImage3D",
                           "glActiveTexture",
                           "glBlendFuncSeparate",
                           "glBindBuffer",
                           "glBeginQuery",
                           "glMultiTexCoord4fARB",
                           "glLoadTransposeMatrixfARB",
                           "glPointParameterfARB",
                           "glWindowPos2iARB",
                           "glBindTextureEXT",
                           "glLockArraysEXT",
                           "glDrawRangeElementsEXT",
                           "glTexImage3DEXT",
                           "glBlendColorEXT",
                           "glBlendEquationEXT",
                           "glFogCoordfEXT",
                           "glSecondaryColor3fEXT",
                           "glMultiDrawArraysEXT",
                           "glBindFramebufferEXT",
                           "glCompressedTexImage2DARB",
                           "glXSwapBuffers",
                           "glXGetProcAddressARB",
                           "glXCreateContextAttribsARB",
                           "eglSwapBuffers",
                           "eglGetProcAddress"})
    EXPECT_NE(api::find_function(name), nullptr) << name;
  EXPECT_EQ(api::find_function("glBindVertexArray"), nullptr) << "GL 3.0 is out of scope";
  EXPECT_EQ(api::find_function("glNoSuchThing"), nullptr);
}

// ARB_framebuffer_object's commands under their core names, as GL 1.x
// programs call them on today's drivers.
const char* const kArbFramebufferObject[] = {"glIsRenderbuffer",
                                             "glBindRenderbuffer",
                                             "glDeleteRenderbuffers",
                                             "glGenRenderbuffers",
                                             "glRenderbufferStorage",
                                             "glGetRenderbufferParameteriv",
                                             "glIsFramebuffer",
                                             "glBindFramebuffer",
                                             "glDeleteFramebuffers",
                                             "glGenFramebuffers",
                                             "glCheckFramebufferStatus",
                                             "glFramebufferTexture1D",
                                             "glFramebufferTexture2D",
                                             "glFramebufferTexture3D",
                                             "glFramebufferRenderbuffer",
                                             "glGetFramebufferAttachmentParameteriv",
                                             "glGenerateMipmap",
                                             "glBlitFramebuffer",
                                             "glRenderbufferStorageMultisample",
                                             "glFramebufferTextureLayer"};

TEST(ApiModel, CoversWhatGl1xProgramsReachOnTodaysDrivers) {
  for (const char* name : kArbFramebufferObject) {
    const auto* f = api::find_function(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_STREQ(f->feature, "GL_ARB_framebuffer_object") << name;
  }
  for (auto [name, feature] : {std::pair{"glBlitFramebufferEXT", "GL_EXT_framebuffer_blit"},
                               {"glRenderbufferStorageMultisampleEXT", "GL_EXT_framebuffer_multisample"},
                               {"glActiveStencilFaceEXT", "GL_EXT_stencil_two_side"},
                               {"glStencilOpSeparateATI", "GL_ATI_separate_stencil"},
                               {"glStencilFuncSeparateATI", "GL_ATI_separate_stencil"},
                               {"glGetStringi", "GL_VERSION_3_0"}}) {
    const auto* f = api::find_function(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_STREQ(f->feature, feature) << name;
  }
  // glGetStringi and the indexed buffer bindings are the GL 3.0 commands
  // taken, the uniform block binding the GL 3.1 ones (glapi.py GL_EXTRA_COMMANDS).
  const auto* gs = api::find_function("glGetStringi");
  EXPECT_EQ(gs->ret, api::Kind::String);
  ASSERT_EQ(gs->nparams, 2);
  EXPECT_EQ(gs->params[0].kind, api::Kind::Enum);
  EXPECT_EQ(gs->params[1].kind, api::Kind::U32);
  for (const char* name : {"glClearBufferiv", "glBeginTransformFeedback", "glVertexAttribIPointer", "glBindVertexArray",
                           "glColorMaski", "glGetIntegeri_v"})
    EXPECT_EQ(api::find_function(name), nullptr) << name << ": the rest of GL 3.0 is out of scope";
  size_t gl30 = 0, gl31 = 0;
  for (const auto& f : api::functions()) {
    gl30 += std::string_view(f.feature) == "GL_VERSION_3_0";
    gl31 += std::string_view(f.feature) == "GL_VERSION_3_1";
  }
  EXPECT_EQ(gl30, 3u);  // glGetStringi, glBindBufferBase, glBindBufferRange
  EXPECT_EQ(gl31, 2u);  // glGetUniformBlockIndex, glUniformBlockBinding
  const auto* bi = api::find_function("glGetUniformBlockIndex");
  ASSERT_NE(bi, nullptr);
  EXPECT_EQ(bi->params[1].kind, api::Kind::String) << "the block's name is recorded as a string";
}

TEST(ApiModel, FramebufferQueriesAndObjectNamesHaveSizeRules) {
  const auto* a = api::find_function("glGetFramebufferAttachmentParameteriv");
  ASSERT_EQ(a->nparams, 4);
  EXPECT_TRUE(a->params[3].output);
  EXPECT_EQ(a->params[3].elem, api::Kind::I32);
  EXPECT_EQ(a->params[3].size_rule, api::SizeRule::Pname);
  EXPECT_EQ(a->params[3].size_args[0], 2);
  const auto* r = api::find_function("glGetRenderbufferParameteriv");
  ASSERT_EQ(r->nparams, 3);
  EXPECT_TRUE(r->params[2].output);
  EXPECT_EQ(r->params[2].size_rule, api::SizeRule::Pname);
  EXPECT_EQ(r->params[2].size_args[0], 1);
  for (const char* name : {"glGetFramebufferAttachmentParameterivEXT", "glGetRenderbufferParameterivEXT"}) {
    const auto* e = api::find_function(name);
    EXPECT_EQ(e->params[e->nparams - 1].size_rule, api::SizeRule::Pname) << name << " inherits the core rule";
  }
  for (const char* name :
       {"glGenFramebuffers", "glGenRenderbuffers", "glDeleteFramebuffers", "glDeleteRenderbuffers"}) {
    const auto* f = api::find_function(name);
    ASSERT_EQ(f->nparams, 2) << name;
    EXPECT_EQ(f->params[1].output, name[2] == 'G') << name;
    EXPECT_EQ(f->params[1].elem, api::Kind::U32) << name;
    EXPECT_EQ(f->params[1].size_rule, api::SizeRule::Param) << name;
    EXPECT_EQ(f->params[1].size_args[0], 0) << name;
    EXPECT_EQ(f->params[1].size_value, 1u) << name;
  }
}

uint32_t enum_of(const char* name) {
  uint32_t v = 0;
  EXPECT_TRUE(api::enum_value(name, &v)) << name << " is not in the model";
  return v;
}

TEST(GlSizes, PnamesOfTheNewExtensionsHaveCounts) {
  // glGetIntegerv/glGetFloatv/glTexParameteriv/... of these return (take) one value.
  for (const char* name :
       {"GL_NUM_EXTENSIONS", "GL_MAJOR_VERSION", "GL_MINOR_VERSION", "GL_CONTEXT_FLAGS", "GL_CONTEXT_PROFILE_MASK",
        "GL_MAX_SAMPLES", "GL_DRAW_FRAMEBUFFER_BINDING", "GL_READ_FRAMEBUFFER_BINDING", "GL_RENDERBUFFER_BINDING",
        "GL_MAX_RENDERBUFFER_SIZE", "GL_MAX_COLOR_ATTACHMENTS", "GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT",
        "GL_TEXTURE_MAX_ANISOTROPY_EXT", "GL_TEXTURE_BINDING_RECTANGLE_ARB", "GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB",
        "GL_MAX_TEXTURE_LOD_BIAS_EXT", "GL_TEXTURE_LOD_BIAS_EXT", "GL_GENERATE_MIPMAP_SGIS",
        "GL_GENERATE_MIPMAP_HINT_SGIS", "GL_COORD_REPLACE_ARB", "GL_POINT_SPRITE_ARB", "GL_ACTIVE_STENCIL_FACE_EXT",
        "GL_STENCIL_TEST_TWO_SIDE_EXT", "GL_STENCIL_BACK_FUNC_ATI", "GL_STENCIL_BACK_PASS_DEPTH_PASS_ATI",
        "GL_TEXTURE_SWIZZLE_R_EXT", "GL_TEXTURE_SWIZZLE_A_EXT", "GL_TEXTURE_STENCIL_SIZE",
        // glGetFramebufferAttachmentParameteriv, glGetRenderbufferParameteriv
        "GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE", "GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME",
        "GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL", "GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING",
        "GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE", "GL_RENDERBUFFER_WIDTH", "GL_RENDERBUFFER_HEIGHT",
        "GL_RENDERBUFFER_INTERNAL_FORMAT", "GL_RENDERBUFFER_SAMPLES", "GL_RENDERBUFFER_STENCIL_SIZE"})
    EXPECT_EQ(glsizes::pname_count(enum_of(name)), 1u) << name;
  EXPECT_EQ(glsizes::pname_count(enum_of("GL_TEXTURE_SWIZZLE_RGBA_EXT")), 4u);
  // Packed depth/stencil pixels: one 32-bit group each.
  glsizes::PixelStore ps;
  EXPECT_EQ(glsizes::image_bytes(ps, enum_of("GL_DEPTH_STENCIL"), enum_of("GL_UNSIGNED_INT_24_8"), 3, 2, 1), 24u);
  EXPECT_EQ(glsizes::image_bytes(ps, enum_of("GL_ABGR_EXT"), enum_of("GL_UNSIGNED_BYTE"), 3, 2, 1), 24u);
}

TEST(ApiModel, CoreFramebufferNamesFallBackToTheirExtTwins) {
  // A backend with only EXT_framebuffer_object (the soft pipeline) gets the
  // EXT function for each core name; glFramebufferTextureLayer has no twin in the model.
  for (const char* name : kArbFramebufferObject) {
    const auto* f = api::find_function(name);
    std::string twin = std::string(name) + "EXT";
    if (twin == "glFramebufferTextureLayerEXT") {
      EXPECT_STREQ(f->fallback, "") << name;
      continue;
    }
    EXPECT_EQ(f->fallback, twin) << name;
  }
  EXPECT_STREQ(api::find_function("glBindFramebufferEXT")->alias, "") << "gl.xml does not alias the binds";
  EXPECT_STREQ(api::find_function("glGenFramebuffersEXT")->alias, "glGenFramebuffers");
  EXPECT_STREQ(api::find_function("glActiveTexture")->fallback, "glActiveTextureARB");
  EXPECT_STREQ(api::find_function("glBindFramebufferEXT")->fallback, "");
  // Every fallback is a function of the model that takes the same C
  // arguments (gl.xml's aliases may type a parameter GLint in one and GLenum
  // in the other: the same 32 bits).
  size_t n = 0;
  for (const auto& f : api::functions()) {
    if (!f.fallback[0]) continue;
    ++n;
    const auto* t = api::find_function(f.fallback);
    ASSERT_NE(t, nullptr) << f.name << " -> " << f.fallback;
    EXPECT_NE(t, &f);
    EXPECT_EQ(t->api, f.api) << f.name;
    EXPECT_EQ(t->ret, f.ret) << f.name;
    ASSERT_EQ(t->nparams, f.nparams) << f.name;
    for (size_t i = 0; i < f.nparams; ++i) {
      const auto &a = f.params[i], &b = t->params[i];
      if (a.kind == api::Kind::Array || b.kind == api::Kind::Array || a.kind == api::Kind::String) {
        EXPECT_EQ(b.kind, a.kind) << f.name << " " << i;
        EXPECT_EQ(api::kind_size(b.elem), api::kind_size(a.elem)) << f.name << " " << i;
      } else {
        EXPECT_EQ(api::kind_size(b.kind), api::kind_size(a.kind)) << f.name << " " << i;
      }
    }
  }
  EXPECT_GE(n, 19u);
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

// GL 2.0 (and 2.1): the shaders GL 1.x programs compile on today's drivers.
TEST(ApiModel, CoversGl20ShadersWithSizeRules) {
  for (const char* name :
       {"glCreateShader", "glShaderSource", "glCompileShader", "glGetShaderiv", "glGetShaderInfoLog", "glCreateProgram",
        "glAttachShader", "glBindAttribLocation", "glLinkProgram", "glGetProgramiv", "glUseProgram",
        "glGetUniformLocation", "glUniform4f", "glUniform1i", "glVertexAttribPointer", "glEnableVertexAttribArray",
        "glDrawBuffers", "glUniformMatrix2x3fv"}) {
    const auto* f = api::find_function(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_TRUE(std::string(f->feature) == "GL_VERSION_2_0" || std::string(f->feature) == "GL_VERSION_2_1") << name;
  }
  auto rule = [](const char* fn, int param) { return api::find_function(fn)->params[param]; };
  EXPECT_EQ(api::find_function("glCreateShader")->ret, api::Kind::U32);
  EXPECT_EQ(api::find_function("glGetUniformLocation")->ret, api::Kind::I32);
  EXPECT_EQ(rule("glGetUniformLocation", 1).kind, api::Kind::String);
  EXPECT_EQ(rule("glBindAttribLocation", 2).kind, api::Kind::String);
  // glUniform{1234}{fi}v: count * N values, glUniformMatrix{234}fv: count * N * N
  const struct {
    const char* fn;
    uint32_t n;
  } counts[] = {{"glUniform1fv", 1},         {"glUniform3iv", 3},         {"glUniform4fv", 4},
                {"glUniformMatrix2fv", 4},   {"glUniformMatrix3fv", 9},   {"glUniformMatrix4fv", 16},
                {"glUniformMatrix2x3fv", 6}, {"glUniformMatrix4x3fv", 12}};
  for (const auto& c : counts) {
    const auto* f = api::find_function(c.fn);
    const auto& v = f->params[f->nparams - 1];
    EXPECT_EQ(v.size_rule, api::SizeRule::Param) << c.fn;
    EXPECT_EQ(v.size_value, c.n) << c.fn;
    EXPECT_EQ(v.size_args[0], 1) << c.fn << ": count";
  }
  EXPECT_EQ(rule("glVertexAttrib4fv", 1).size_rule, api::SizeRule::Fixed);
  EXPECT_EQ(rule("glVertexAttrib4fv", 1).size_value, 4u);
  EXPECT_EQ(rule("glVertexAttrib2sv", 1).size_value, 2u);
  EXPECT_EQ(rule("glDrawBuffers", 1).size_rule, api::SizeRule::Param);
  EXPECT_EQ(rule("glGetShaderiv", 2).size_rule, api::SizeRule::Pname);
  EXPECT_EQ(rule("glGetProgramiv", 2).size_rule, api::SizeRule::Pname);
  EXPECT_EQ(glsizes::pname_count(0x8B81), 1u) << "GL_COMPILE_STATUS";
  EXPECT_EQ(glsizes::pname_count(0x8626), 4u) << "GL_CURRENT_VERTEX_ATTRIB";
  EXPECT_EQ(rule("glGetVertexAttribfv", 2).size_rule, api::SizeRule::Pname);
  // info logs and sources: bufSize characters, their length one value
  for (const char* fn : {"glGetShaderInfoLog", "glGetProgramInfoLog", "glGetShaderSource"}) {
    EXPECT_TRUE(rule(fn, 2).output) << fn;
    EXPECT_EQ(rule(fn, 2).size_rule, api::SizeRule::Fixed) << fn;
    EXPECT_EQ(rule(fn, 2).size_value, 1u) << fn;
    EXPECT_EQ(rule(fn, 3).size_rule, api::SizeRule::Param) << fn;
    EXPECT_EQ(rule(fn, 3).size_args[0], 1) << fn << ": bufSize";
    EXPECT_EQ(rule(fn, 3).elem, api::Kind::I8) << fn;
  }
  for (const char* fn : {"glGetActiveUniform", "glGetActiveAttrib"}) {
    for (int i = 3; i < 6; ++i) EXPECT_EQ(rule(fn, i).size_rule, api::SizeRule::Fixed) << fn << " " << i;
    EXPECT_EQ(rule(fn, 6).size_rule, api::SizeRule::Param) << fn;
  }
  EXPECT_EQ(rule("glGetAttachedShaders", 3).size_rule, api::SizeRule::Param);
  EXPECT_EQ(rule("glGetUniformfv", 2).size_rule, api::SizeRule::NotRecorded) << "its size is the uniform's type";
  EXPECT_EQ(rule("glGetUniformiv", 2).size_rule, api::SizeRule::NotRecorded);
  EXPECT_EQ(rule("glGetVertexAttribPointerv", 2).size_rule, api::SizeRule::NotRecorded);
  EXPECT_EQ(rule("glVertexAttribPointer", 5).size_rule, api::SizeRule::ClientArray);
  // glShaderSource: the strings' characters, one after another
  const auto& src = rule("glShaderSource", 2);
  EXPECT_EQ(src.size_rule, api::SizeRule::ShaderSource);
  EXPECT_EQ(src.elem, api::Kind::I8);
  ASSERT_EQ(src.nsize_args, 2);
  EXPECT_EQ(src.size_args[0], 1) << "count";
  EXPECT_EQ(src.size_args[1], 3) << "length";
  EXPECT_EQ(rule("glShaderSource", 3).size_rule, api::SizeRule::Param);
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

TEST(ApiModel, EnumsOfTheNewExtensionsPrintByName) {
  // Core names first where a value has both (ARB_framebuffer_object's and EXT_framebuffer_object's).
  EXPECT_STREQ(api::enum_name(0x8D40), "GL_FRAMEBUFFER");
  EXPECT_STREQ(api::enum_name(0x8CA9), "GL_DRAW_FRAMEBUFFER");
  EXPECT_STREQ(api::enum_name(0x8CA8), "GL_READ_FRAMEBUFFER");
  EXPECT_STREQ(api::enum_name(0x8CE0), "GL_COLOR_ATTACHMENT0");
  EXPECT_STREQ(api::enum_name(0x821A), "GL_DEPTH_STENCIL_ATTACHMENT");
  EXPECT_STREQ(api::enum_name(0x8CD5), "GL_FRAMEBUFFER_COMPLETE");
  EXPECT_STREQ(api::enum_name(0x0506), "GL_INVALID_FRAMEBUFFER_OPERATION");
  EXPECT_STREQ(api::enum_name(0x84F9), "GL_DEPTH_STENCIL");
  EXPECT_STREQ(api::enum_name(0x88F0), "GL_DEPTH24_STENCIL8");
  EXPECT_STREQ(api::enum_name(0x84FA), "GL_UNSIGNED_INT_24_8");
  EXPECT_STREQ(api::enum_name(0x8D57), "GL_MAX_SAMPLES");
  EXPECT_STREQ(api::enum_name(0x821D), "GL_NUM_EXTENSIONS");
  EXPECT_STREQ(api::enum_name(0x84F5), "GL_TEXTURE_RECTANGLE_ARB");
  EXPECT_STREQ(api::enum_name(0x84F6), "GL_TEXTURE_BINDING_RECTANGLE_ARB");
  EXPECT_STREQ(api::enum_name(0x84FE), "GL_TEXTURE_MAX_ANISOTROPY_EXT");
  EXPECT_STREQ(api::enum_name(0x8501), "GL_TEXTURE_LOD_BIAS") << "the GL 1.4 name before EXT's";
  EXPECT_STREQ(api::enum_name(0x8500), "GL_TEXTURE_FILTER_CONTROL");
  EXPECT_STREQ(api::enum_name(0x8191), "GL_GENERATE_MIPMAP") << "the GL 1.4 name before SGIS'";
  EXPECT_STREQ(api::enum_name(0x8910), "GL_STENCIL_TEST_TWO_SIDE_EXT");
  EXPECT_STREQ(api::enum_name(0x8800), "GL_STENCIL_BACK_FUNC") << "GL 2.0's name before ATI's";
  EXPECT_STREQ(api::enum_name(0x8861), "GL_POINT_SPRITE") << "GL 2.0's name before ARB's";
  EXPECT_STREQ(api::enum_name(0x8C43), "GL_SRGB8_ALPHA8") << "GL 2.1's name before EXT's";
  EXPECT_STREQ(api::enum_name(0x8000, "PixelFormat"), "GL_ABGR_EXT");
  EXPECT_STREQ(api::enum_name(0x8E46), "GL_TEXTURE_SWIZZLE_RGBA_EXT");
  EXPECT_STREQ(api::enum_name(0x8DBB), "GL_COMPRESSED_RED_RGTC1");
  EXPECT_STREQ(api::enum_name(0x83F3), "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT");
}

// The new calls as `gltape dump` prints them: written as the capture writes
// them (outputs as addresses, then Output records), read back, formatted.
TEST(ApiModel, NewCallsDumpWithEnumNames) {
  std::string path = test::temp_path("fbo-dump");
  trace::TraceWriter w;
  std::string err;
  trace::Header h;
  h.set("creator", "gltape tests");
  ASSERT_TRUE(w.open(path, h, {}, &err)) << err;
  auto fn = [](const char* name) -> const api::Function& { return *api::find_function(name); };
  w.begin_call(fn("glBindFramebuffer"));
  w.arg_uint(0x8CA9);
  w.arg_uint(3);
  w.end_call();
  w.begin_call(fn("glFramebufferTexture2D"));
  for (uint64_t v : {0x8D40u, 0x8CE0u, 0x0DE1u, 7u}) w.arg_uint(v);
  w.arg_sint(0);
  w.end_call();
  w.begin_call(fn("glRenderbufferStorageMultisample"));
  w.arg_uint(0x8D41);
  w.arg_sint(4);
  w.arg_uint(0x88F0);
  w.arg_sint(64);
  w.arg_sint(32);
  w.end_call();
  w.begin_call(fn("glCheckFramebufferStatus"));
  w.arg_uint(0x8D40);
  w.arg_uint(0x8CD5);
  w.end_call();
  w.begin_call(fn("glGetStringi"));
  w.arg_uint(0x1F03);
  w.arg_uint(0);
  w.arg_string("GL_ARB_multisample");
  w.end_call();
  int32_t type = 0x1702;
  w.begin_call(fn("glGetFramebufferAttachmentParameteriv"));
  for (uint64_t v : {0x8D40u, 0x8CE0u, 0x8CD0u}) w.arg_uint(v);
  w.arg_address(0x1000);
  w.end_call();
  w.output(3, &type, glsizes::pname_count(0x8CD0) * sizeof type);
  w.begin_call(fn("glBlitFramebufferEXT"));
  for (int64_t v : {0, 0, 64, 32, 0, 0, 64, 32}) w.arg_sint(v);
  w.arg_uint(0x4100);
  w.arg_uint(0x2600);
  w.end_call();
  w.begin_call(fn("glActiveStencilFaceEXT"));
  w.arg_uint(0x0405);
  w.end_call();
  ASSERT_TRUE(w.close(&err)) << err;

  trace::TraceReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  std::vector<std::string> lines;
  trace::Record rec;
  while (r.next(rec))
    lines.push_back(rec.type == trace::RecordType::Call ? trace::format_call(rec.call) : trace::format_event(rec));
  EXPECT_TRUE(r.ok()) << r.error();
  std::remove(path.c_str());
  const std::vector<std::string> expected = {
      "0 glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 3)",
      "1 glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 7, 0)",
      "2 glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, 64, 32)",
      "3 glCheckFramebufferStatus(GL_FRAMEBUFFER) = GL_FRAMEBUFFER_COMPLETE",
      "4 glGetStringi(GL_EXTENSIONS, 0) = \"GL_ARB_multisample\"",
      "5 glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, "
      "GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, 0x1000)",
      "-- output of parameter 3: {2, 23, 0, 0}",  // GL_TEXTURE (0x1702), as bytes
      "6 glBlitFramebufferEXT(0, 0, 64, 32, 0, 0, 64, 32, GL_DEPTH_BUFFER_BIT|GL_COLOR_BUFFER_BIT, GL_NEAREST)",
      "7 glActiveStencilFaceEXT(GL_BACK)",
  };
  EXPECT_EQ(lines, expected);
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
