// Replay of synthetic traces on each backend available here: frame counts,
// drawable sizes (a resize), name remapping (textures, lists), client arrays,
// --verify passing on the backend's own readbacks and catching an altered
// pixel, --dump images (libpng, OpenImageIO) equal to what the backend gave,
// and damaged traces (exit status 3).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "gltape/image_io.h"
#include "gltape/replayer.h"
#include "synthetic_trace.h"

namespace gltape {
namespace {

using replay::Buffers;
using replay::Replayer;
using replay::StopAt;

std::string temp_dir() {
  static std::string dir = [] {
    char tmpl[] = "/tmp/gltape-replay-test-XXXXXX";
    return std::string(mkdtemp(tmpl));
  }();
  return dir;
}

std::string tmp(const std::string& name) { return temp_dir() + "/" + name; }

struct Outcome {
  int rc = -1;
  std::string out, err;
};

Outcome run_gltape(const std::string& args) {
  std::string o = tmp("stdout.txt"), e = tmp("stderr.txt");
  std::string cmd = std::string(GLTAPE_BIN) + " " + args + " >" + o + " 2>" + e;
  int st = std::system(cmd.c_str());
  Outcome r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream fo(o), fe(e);
  r.out.assign(std::istreambuf_iterator<char>(fo), {});
  r.err.assign(std::istreambuf_iterator<char>(fe), {});
  return r;
}

std::string last_line(const std::string& s) {
  size_t end = s.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  size_t start = s.rfind('\n', end);
  return s.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

class ReplayBackend : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string err;
    backend_ = replay::make_backend(GetParam(), &err);
    if (!backend_) GTEST_SKIP() << err;
    // A context must work here too (egl may load but find no display).
    trace::FramebufferConfig cfg;
    if (!backend_->create_context(99, 0, cfg, &err) || !backend_->make_current(99, 8, 8, &err))
      GTEST_SKIP() << GetParam() << ": " << err;
    backend_->make_current(0, 0, 0, &err);
    backend_->destroy_context(99);
    backend_.reset();
  }
  std::unique_ptr<replay::Backend> fresh() {
    std::string err;
    auto b = replay::make_backend(GetParam(), &err);
    EXPECT_TRUE(b) << err;
    return b;
  }
  // The readbacks this backend produces for the synthetic trace (recorded "by" it).
  std::vector<std::vector<uint8_t>> own_readbacks(const std::string& path) {
    std::vector<uint64_t> calls;
    test::SynthOptions o;
    write_synthetic_trace(path, o, &calls);
    auto b = fresh();
    Replayer r(*b);
    std::string err;
    EXPECT_TRUE(r.open(path, &err)) << err;
    std::vector<std::vector<uint8_t>> out;
    for (uint64_t c : calls) {
      EXPECT_TRUE(r.run_until(StopAt::Call, c)) << r.error();
      EXPECT_EQ(r.last_call_number(), c);
      Buffers buf;
      EXPECT_TRUE(r.read_buffers(&buf, &err)) << err;
      out.push_back(buf.color);
    }
    return out;
  }
  std::unique_ptr<replay::Backend> backend_;
};

TEST_P(ReplayBackend, FramesSizesAndContent) {
  std::string path = tmp(GetParam() + "-plain.gltape");
  test::SynthOptions o;
  test::write_synthetic_trace(path, o);
  auto b = fresh();
  Replayer r(*b);
  std::string err;
  ASSERT_TRUE(r.open(path, &err)) << err;
  const uint32_t sizes[3][2] = {{64, 48}, {80, 60}, {80, 60}};
  for (int f = 0; f < 3; ++f) {
    ASSERT_TRUE(r.run_until(StopAt::FrameEnd)) << r.error();
    EXPECT_TRUE(r.at_frame_end());
    EXPECT_EQ(r.frame_count(), static_cast<uint64_t>(f + 1));
    EXPECT_EQ(r.width(), sizes[f][0]);
    EXPECT_EQ(r.height(), sizes[f][1]);
    Buffers buf;
    ASSERT_TRUE(r.read_buffers(&buf, &err)) << err;
    ASSERT_EQ(buf.width, sizes[f][0]);
    ASSERT_EQ(buf.color.size(), size_t(buf.width) * buf.height * 4);
    ASSERT_EQ(buf.depth.size(), size_t(buf.width) * buf.height);
    ASSERT_EQ(buf.stencil.size(), size_t(buf.width) * buf.height);
    auto px = [&](uint32_t x, uint32_t y) { return &buf.color[(size_t(y) * buf.width + x) * 4]; };
    // A corner keeps the clear colour (0.1 f, 0.2, 0.3).
    EXPECT_NEAR(px(buf.width - 1, buf.height - 1)[1], 51, 2);
    EXPECT_NEAR(px(buf.width - 1, buf.height - 1)[2], 77, 2);
    EXPECT_NEAR(buf.depth[size_t(buf.height - 1) * buf.width + buf.width - 1], 1.0f, 1e-6);
    if (f == 0) {
      // The yellow triangle (z 0.9 in eye space -> window z 0.05) is in front of the RGB one.
      const uint8_t* c = px(32, 35);
      EXPECT_GT(c[0], 200);
      EXPECT_GT(c[1], 200);
      EXPECT_LT(c[2], 50);
    } else if (f == 1) {
      // The textured quad (trace texture 7, remapped): bottom-left texel is dark (0,64,0).
      const uint8_t* t = px(10, 8);
      EXPECT_LT(t[0], 10);
      EXPECT_NEAR(t[1], 64, 2);
      // The client-array triangle (cyan) at about (0.5, 0.3) in NDC.
      const uint8_t* c = px(60, 38);
      EXPECT_LT(c[0], 10);
      EXPECT_GT(c[1], 240);
      EXPECT_GT(c[2], 240);
    } else {
      // The display list (trace list 5) drew orange with stencil 3 over the lower-left half.
      const uint8_t* c = px(10, 10);
      EXPECT_GT(c[0], 240);
      EXPECT_NEAR(c[1], 128, 2);
      EXPECT_EQ(buf.stencil[size_t(10) * buf.width + 10], 3);
      EXPECT_EQ(buf.stencil[size_t(buf.height - 2) * buf.width + buf.width - 2], 0);
      EXPECT_NEAR(buf.depth[size_t(10) * buf.width + 10], 0.4f, 1e-5);
    }
  }
  EXPECT_FALSE(r.run_until(StopAt::FrameEnd));
  EXPECT_EQ(r.status(), replay::Status::End);
  EXPECT_EQ(r.frame_count(), 3u);
  for (const auto& u : r.unfaithful()) ADD_FAILURE() << u.what << " at call " << u.first_call;
}

TEST_P(ReplayBackend, StepToCallAndLastCallText) {
  std::string path = tmp(GetParam() + "-step.gltape");
  test::write_synthetic_trace(path, {});
  auto b = fresh();
  Replayer r(*b);
  std::string err;
  ASSERT_TRUE(r.open(path, &err));
  ASSERT_TRUE(r.run_until(StopAt::Call, 3));
  EXPECT_FALSE(r.at_frame_end());
  EXPECT_EQ(r.last_call_number(), 3u);
  EXPECT_EQ(r.last_call_text(), "3 glClear(GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT|GL_COLOR_BUFFER_BIT)");
  ASSERT_TRUE(r.run_until(StopAt::FrameEnd));
  EXPECT_TRUE(r.at_frame_end());
  EXPECT_EQ(r.frame_count(), 1u);
}

// Save points (Replayer::save, soft only): restored, latest first (each a
// step back), the replay goes on to the same buffers after every call as
// the replay that never went back, through frame ends, a resize, client
// arrays, textures and display lists, across chunks of the trace.
TEST_P(ReplayBackend, SavePointsReplayOnAsTheStraightReplay) {
  std::string path = tmp(GetParam() + "-savepoints.gltape");
  test::write_synthetic_trace(path, {});
  auto b = fresh();
  Replayer r(*b);
  std::string err;
  ASSERT_TRUE(r.open(path, &err)) << err;
  auto read = [&](std::vector<uint8_t>* out) {
    Buffers buf;
    if (!r.read_buffers(&buf, &err)) return false;
    *out = buf.color;
    const auto* z = reinterpret_cast<const uint8_t*>(buf.depth.data());
    out->insert(out->end(), z, z + buf.depth.size() * sizeof(float));
    out->insert(out->end(), buf.stencil.begin(), buf.stencil.end());
    out->push_back(uint8_t(buf.width));
    out->push_back(uint8_t(buf.height));
    return true;
  };
  std::map<uint64_t, std::vector<uint8_t>> straight;
  std::map<uint64_t, std::shared_ptr<const replay::SavePoint>> points;
  uint64_t last = 0;
  for (uint64_t c = 0; r.run_until(StopAt::Call, c) && r.last_call_number() == c; ++c) {
    last = c;
    std::vector<uint8_t> bytes;
    if (read(&bytes)) straight[c] = bytes;
    if (c % 3 == 0)
      if (auto p = r.save()) points[c] = p;
  }
  ASSERT_GT(last, 20u);
  if (GetParam() != "soft") {
    EXPECT_TRUE(points.empty()) << "only soft copies its contexts";
    return;
  }
  ASSERT_GE(points.size(), 5u);
  for (int round = 0; round < 2; ++round)  // twice: the points are unchanged by what came after
    for (auto it = points.rbegin(); it != points.rend(); ++it) {
      ASSERT_TRUE(r.restore(*it->second)) << r.error();
      EXPECT_EQ(r.last_call_number(), it->first);
      for (uint64_t c = it->first + 1; c <= std::min(last, it->first + 25); ++c) {
        ASSERT_TRUE(r.run_until(StopAt::Call, c)) << r.error();
        ASSERT_EQ(r.last_call_number(), c);
        std::vector<uint8_t> bytes;
        if (!read(&bytes)) continue;
        auto want = straight.find(c);
        ASSERT_NE(want, straight.end()) << "call " << c;
        EXPECT_TRUE(bytes == want->second) << "call " << c << " after the point at call " << it->first;
      }
    }
  EXPECT_TRUE(r.unfaithful().empty());
}

TEST_P(ReplayBackend, VerifyPassesOnOwnReadbacksAndCatchesAlteredPixel) {
  std::string path = tmp(GetParam() + "-verify.gltape");
  auto own = own_readbacks(path);
  ASSERT_EQ(own.size(), 3u);
  test::SynthOptions o;
  o.readbacks = own;
  test::write_synthetic_trace(path, o);
  {
    auto b = fresh();
    replay::ReplayOptions ro;
    ro.verify = true;
    Replayer r(*b, ro);
    std::string err;
    ASSERT_TRUE(r.open(path, &err));
    while (r.run_until(StopAt::FrameEnd)) {}
    EXPECT_EQ(r.status(), replay::Status::End) << r.error();
    EXPECT_EQ(r.readbacks_verified(), 3u);
    EXPECT_EQ(r.readbacks_differed(), 0u);
  }
  // One recorded pixel changed by 40 in frame 1.
  std::string altered = tmp(GetParam() + "-altered.gltape");
  o.alter = [](size_t index, std::vector<uint8_t>& px) {
    if (index == 1) px[(10 * 80 + 10) * 4 + 1] ^= 40;
  };
  test::write_synthetic_trace(altered, o);
  auto b = fresh();
  replay::ReplayOptions ro;
  ro.verify = true;
  std::vector<replay::ReadbackResult> diffs;
  ro.on_readback = [&](const replay::ReadbackResult& r) {
    if (r.differing) diffs.push_back(r);
  };
  Replayer r(*b, ro);
  std::string err;
  ASSERT_TRUE(r.open(altered, &err));
  while (r.run_until(StopAt::FrameEnd)) {}
  EXPECT_EQ(r.readbacks_verified(), 3u);
  EXPECT_EQ(r.readbacks_differed(), 1u);
  ASSERT_EQ(diffs.size(), 1u);
  EXPECT_EQ(diffs[0].differing, 1u);
  EXPECT_EQ(diffs[0].frame, 1u);
  EXPECT_EQ(diffs[0].pixels, 80u * 60u);
  EXPECT_NEAR(diffs[0].max_difference, 40, 2.5);

  // The command: last line and exit status, both ways.
  Outcome ok = run_gltape("replay " + path + " --backend " + GetParam() + " --verify");
  EXPECT_EQ(ok.rc, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("readbacks: 3 verified, 0 differed\nqueries: 0 verified, 0 differed\n"), std::string::npos)
      << ok.out;
  Outcome bad = run_gltape("replay " + altered + " --backend " + GetParam() + " --verify");
  EXPECT_EQ(bad.rc, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("readbacks: 3 verified, 1 differed\nqueries: 0 verified, 0 differed\n"), std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("1 of 4800 pixels differ"), std::string::npos) << bad.out;
}

// Queries: what the program was answered is compared under --verify
// (replay/README.md "Queries, and GL errors"): a viewport, a bound texture's
// trace name, glIsEnabled, an implementation limit (not counted), and
// glGetError after the program's own error (not a replay fault).
TEST_P(ReplayBackend, VerifyComparesQueriesAndTheProgramsOwnErrors) {
  auto write = [](const std::string& path, int32_t viewport_h, uint32_t error) {
    test::SynthWriter s;
    using W = test::SynthWriter;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 100, 64, 48);
    s.call(test::Fn::glViewport, {W::i(0), W::i(0), W::i(64), W::i(48)});
    const int32_t vp[4] = {0, 0, 64, viewport_h};
    s.call(test::Fn::glGetIntegerv, {W::u(GL_VIEWPORT), W::arr(nullptr, 0)});
    s.w.output(1, vp, sizeof vp);
    const uint32_t tex = 7;
    s.call(test::Fn::glGenTextures, {W::i(1), W::arr(nullptr, 0)});
    s.w.output(1, &tex, 4);
    s.call(test::Fn::glBindTexture, {W::u(GL_TEXTURE_2D), W::u(7)});
    s.call(test::Fn::glGetIntegerv, {W::u(GL_TEXTURE_BINDING_2D), W::arr(nullptr, 0)});
    s.w.output(1, &tex, 4);
    s.call(test::Fn::glEnable, {W::u(GL_BLEND)});
    const W::Arg yes = W::u(1);
    s.call(test::Fn::glIsEnabled, {W::u(GL_BLEND)}, &yes);
    const int32_t huge = 1 << 30;  // no implementation's GL_MAX_TEXTURE_SIZE
    s.call(test::Fn::glGetIntegerv, {W::u(GL_MAX_TEXTURE_SIZE), W::arr(nullptr, 0)});
    s.w.output(1, &huge, 4);
    s.call(test::Fn::glEnable, {W::u(0x1234)});  // the program's own GL_INVALID_ENUM
    const W::Arg err = W::u(error);
    s.call(test::Fn::glGetError, {}, &err);
    s.w.frame_end(1, 64, 48);
    std::string e;
    ASSERT_TRUE(s.w.close(&e)) << e;
  };
  std::string good = tmp(GetParam() + "-queries.gltape"), bad = tmp(GetParam() + "-queries-altered.gltape");
  write(good, 48, GL_INVALID_ENUM);
  write(bad, 47, GL_NO_ERROR);
  Outcome ok = run_gltape("replay " + good + " --backend " + GetParam() + " --verify --check-errors");
  EXPECT_EQ(ok.rc, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("\nqueries: 4 verified, 0 differed\n"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("implementation-dependent answer differs (not counted): glGetIntegerv(GL_MAX_TEXTURE_SIZE)"),
            std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("the program's own GL error"), std::string::npos) << ok.out;
  EXPECT_EQ(ok.out.find("not faithful"), std::string::npos) << ok.out;
  Outcome no = run_gltape("replay " + bad + " --backend " + GetParam() + " --verify --check-errors");
  EXPECT_EQ(no.rc, 1) << no.out << no.err;
  EXPECT_NE(no.out.find("\nqueries: 4 verified, 2 differed\n"), std::string::npos) << no.out;
  EXPECT_NE(no.out.find("glGetIntegerv(GL_VIEWPORT) returned 0,0,64,48, recorded 0,0,64,47"), std::string::npos)
      << no.out;
  EXPECT_NE(no.out.find("glGetError() returned GL_INVALID_ENUM, recorded GL_NO_ERROR"), std::string::npos) << no.out;
  EXPECT_NE(no.out.find("not faithful: GL_INVALID_ENUM raised by glEnable"), std::string::npos) << no.out;
}

// A query the backend refuses (GL 4.1's GL_PROGRAM_PIPELINE_BINDING on a GL
// 1.x implementation) raises an error the original did not: it is not
// compared, and it neither reaches the program's glGetError nor stands in
// for the program's own error that follows (checked once a frame, as a
// plain --verify does, and after every call).
TEST_P(ReplayBackend, VerifyKeepsARefusedQuerysErrorFromTheProgramsOwn) {
  std::string path = tmp(GetParam() + "-refused-query.gltape");
  {
    test::SynthWriter s;
    using W = test::SynthWriter;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 100, 16, 16);
    const int32_t size = 2048, zero = 0;
    s.call(test::Fn::glGetIntegerv, {W::u(GL_MAX_TEXTURE_SIZE), W::arr(nullptr, 0)});
    s.w.output(1, &size, 4);
    s.call(test::Fn::glGetIntegerv, {W::u(0x825A), W::arr(nullptr, 0)});  // GL_PROGRAM_PIPELINE_BINDING
    s.w.output(1, &zero, 4);
    s.call(test::Fn::glEnable, {W::u(0x1234)});  // the program's own GL_INVALID_ENUM
    const W::Arg invalid = W::u(GL_INVALID_ENUM), none = W::u(GL_NO_ERROR);
    s.call(test::Fn::glGetError, {}, &invalid);
    s.call(test::Fn::glGetError, {}, &none);
    s.w.frame_end(1, 16, 16);
    std::string e;
    ASSERT_TRUE(s.w.close(&e)) << e;
  }
  for (const char* mode : {"", " --check-errors"}) {
    Outcome o = run_gltape("replay " + path + " --backend " + GetParam() + " --verify" + mode);
    EXPECT_EQ(o.rc, 0) << mode << o.out << o.err;
    EXPECT_EQ(o.out.find("not faithful"), std::string::npos) << mode << o.out;
    EXPECT_EQ(o.out.find("returned"), std::string::npos) << mode << o.out;  // no query or glGetError differs
    if (GetParam() == "soft") {
      EXPECT_NE(o.out.find("glGetIntegerv(0x825a) not answered by this backend"), std::string::npos) << mode << o.out;
    }
  }
}

// glGetTexImage: the texels the program got (the capture's Output record)
// are compared under --verify as a glReadPixels is, under the pack state.
TEST_P(ReplayBackend, VerifyComparesGetTexImageTexels) {
  auto write = [](const std::string& path, uint8_t altered_texel) {
    test::SynthWriter s;
    using W = test::SynthWriter;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 100, 16, 16);
    uint8_t texels[4 * 3 * 4];  // 4x3 RGBA
    for (size_t i = 0; i < sizeof texels; ++i) texels[i] = uint8_t(i * 19 + 5);
    const uint32_t tex = 3;
    s.call(test::Fn::glGenTextures, {W::i(1), W::arr(nullptr, 0)});
    s.w.output(1, &tex, 4);
    s.call(test::Fn::glBindTexture, {W::u(GL_TEXTURE_2D), W::u(tex)});
    s.call(test::Fn::glPixelStorei, {W::u(GL_UNPACK_ALIGNMENT), W::i(1)});
    s.call(test::Fn::glTexImage2D, {W::u(GL_TEXTURE_2D), W::i(0), W::i(GL_RGBA8), W::i(4), W::i(3), W::i(0),
                                    W::u(GL_RGBA), W::u(GL_UNSIGNED_BYTE), W::arr(texels, sizeof texels)});
    // read back as GL_RGB rows padded to 4 bytes (4 * 3 = 12: no padding) and
    // with a row length of 5 pixels: 15-byte rows padded to 16
    s.call(test::Fn::glPixelStorei, {W::u(GL_PACK_ROW_LENGTH), W::i(5)});
    std::vector<uint8_t> back(16 * 2 + 12, 0);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x)
        for (int k = 0; k < 3; ++k) back[size_t(y) * 16 + size_t(x) * 3 + size_t(k)] = texels[(y * 4 + x) * 4 + k];
    back[16 + 3 * 2 + 1] ^= altered_texel;
    s.call(test::Fn::glGetTexImage,
           {W::u(GL_TEXTURE_2D), W::i(0), W::u(GL_RGB), W::u(GL_UNSIGNED_BYTE), W::arr(nullptr, 0)});
    s.w.output(4, back.data(), back.size());
    s.w.frame_end(1, 16, 16);
    std::string e;
    ASSERT_TRUE(s.w.close(&e)) << e;
  };
  std::string good = tmp(GetParam() + "-get-tex-image.gltape"), bad = tmp(GetParam() + "-get-tex-image-altered.gltape");
  write(good, 0);
  write(bad, 64);
  Outcome ok = run_gltape("replay " + good + " --backend " + GetParam() + " --verify");
  EXPECT_EQ(ok.rc, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("readbacks: 1 verified, 0 differed\n"), std::string::npos) << ok.out;
  Outcome no = run_gltape("replay " + bad + " --backend " + GetParam() + " --verify");
  EXPECT_EQ(no.rc, 1) << no.out << no.err;
  EXPECT_NE(no.out.find("glGetTexImage GL_TEXTURE_2D level 0 4x3 GL_RGB/GL_UNSIGNED_BYTE: 1 of 12 pixels differ"),
            std::string::npos)
      << no.out;
}

TEST_P(ReplayBackend, DumpWritesImagesEqualToTheBackendsBuffers) {
  std::string path = tmp(GetParam() + "-dump.gltape");
  test::write_synthetic_trace(path, {});
  std::string dir = tmp(GetParam() + "-dump");
  Outcome o = run_gltape("replay " + path + " --backend " + GetParam() + " --dump " + dir + " --dump-calls 3");
  ASSERT_EQ(o.rc, 0) << o.out << o.err;
  // What the backend returns, in process.
  auto b = fresh();
  Replayer r(*b);
  std::string err;
  ASSERT_TRUE(r.open(path, &err));
  for (int f = 0; f < 3; ++f) {
    ASSERT_TRUE(r.run_until(StopAt::FrameEnd));
    Buffers buf;
    ASSERT_TRUE(r.read_buffers(&buf, &err));
    char stem[64];
    std::snprintf(stem, sizeof stem, "%s/frame-%06d", dir.c_str(), f);
    uint32_t w = 0, h = 0;
    int ch = 0;
    std::vector<uint8_t> px;
    ASSERT_TRUE(replay::read_png(std::string(stem) + "-color.png", &w, &h, &ch, &px, &err)) << err;
    EXPECT_EQ(w, buf.width);
    EXPECT_EQ(h, buf.height);
    EXPECT_EQ(ch, 4);
    EXPECT_EQ(px, buf.color);
    std::vector<float> z;
    ASSERT_TRUE(replay::read_exr_depth(std::string(stem) + "-depth.exr", &w, &h, &z, &err)) << err;
    EXPECT_EQ(w, buf.width);
    ASSERT_EQ(z.size(), buf.depth.size());
    for (size_t i = 0; i < z.size(); ++i)
      if (z[i] != buf.depth[i]) {
        ADD_FAILURE() << "depth differs at " << i << ": " << z[i] << " vs " << buf.depth[i];
        break;
      }
    ASSERT_TRUE(replay::read_png(std::string(stem) + "-stencil.png", &w, &h, &ch, &px, &err)) << err;
    EXPECT_EQ(ch, 1);
    EXPECT_EQ(px, buf.stencil);
  }
  struct stat st;
  EXPECT_EQ(::stat((dir + "/call-000000003-color.png").c_str(), &st), 0);
  EXPECT_NE(::stat((dir + "/frame-000003-color.png").c_str(), &st), 0);
}

TEST_P(ReplayBackend, FramesRangeAndBenchmark) {
  std::string path = tmp(GetParam() + "-range.gltape");
  test::write_synthetic_trace(path, {});
  std::string dir = tmp(GetParam() + "-range");
  Outcome o = run_gltape("replay " + path + " --backend " + GetParam() + " --dump " + dir + " --frames 1-1");
  ASSERT_EQ(o.rc, 0) << o.out << o.err;
  struct stat st;
  EXPECT_NE(::stat((dir + "/frame-000000-color.png").c_str(), &st), 0);
  EXPECT_EQ(::stat((dir + "/frame-000001-color.png").c_str(), &st), 0);
  EXPECT_NE(::stat((dir + "/frame-000002-color.png").c_str(), &st), 0);
  Outcome bench = run_gltape("replay " + path + " --backend " + GetParam() + " --benchmark");
  ASSERT_EQ(bench.rc, 0) << bench.out << bench.err;
  EXPECT_EQ(last_line(bench.out).rfind("replayed 3 frames, ", 0), 0u) << bench.out;
  EXPECT_NE(bench.out.find(" fps, "), std::string::npos);
  EXPECT_NE(bench.out.find(" ns/call"), std::string::npos);
  // Start-up apart from steady state, on the line before the total: the
  // first frame's seconds, then the other two frames' seconds and fps.
  std::string lines = bench.out.substr(0, bench.out.rfind("replayed 3 frames, "));
  std::string startup = last_line(lines);
  double first = -1, rest = -1, fps = -1;
  unsigned long frames = 0;
  ASSERT_EQ(std::sscanf(startup.c_str(), "first frame %lf s; steady state %lu frames in %lf s: %lf fps", &first,
                        &frames, &rest, &fps),
            4)
      << bench.out;
  EXPECT_EQ(frames, 2u);
  EXPECT_GE(first, 0.0);
  EXPECT_GE(rest, 0.0);
  EXPECT_GE(fps, 0.0);
  // One frame: a first frame and no steady state.
  Outcome one = run_gltape("replay " + path + " --backend " + GetParam() + " --benchmark --frames 0-0");
  ASSERT_EQ(one.rc, 0) << one.out << one.err;
  EXPECT_EQ(last_line(one.out).rfind("replayed 1 frames, ", 0), 0u) << one.out;
  EXPECT_NE(one.out.find("; steady state: no frames after the first\n"), std::string::npos) << one.out;
}

TEST_P(ReplayBackend, DamagedTraceReplaysUpToTheDamageThenExit3) {
  std::string path = tmp(GetParam() + "-damaged.gltape");
  test::SynthOptions o;
  o.frames = 12;
  // Incompressible recorded pixels: a trace of several chunks.
  o.alter = [](size_t index, std::vector<uint8_t>& px) {
    uint32_t x = 12345u + static_cast<uint32_t>(index);
    for (auto& b : px) b = static_cast<uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
  };
  test::write_synthetic_trace(path, o);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 100000u);
  // Flip bytes in the middle (inside a chunk).
  std::string damaged = bytes;
  for (size_t i = bytes.size() / 2; i < bytes.size() / 2 + 16; ++i) damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
  std::string dpath = tmp(GetParam() + "-damaged2.gltape");
  std::ofstream(dpath, std::ios::binary) << damaged;
  Outcome r = run_gltape("replay " + dpath + " --backend " + GetParam());
  EXPECT_EQ(r.rc, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("byte "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("up to call "), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // Truncated in the middle: replays the frames before the cut.
  std::string tpath = tmp(GetParam() + "-truncated.gltape");
  std::ofstream(tpath, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  auto b = fresh();
  Replayer rp(*b);
  std::string err;
  ASSERT_TRUE(rp.open(tpath, &err));
  while (rp.run_until(StopAt::FrameEnd)) {}
  EXPECT_GT(rp.frame_count(), 0u);
  EXPECT_LT(rp.frame_count(), 12u);
}

TEST_P(ReplayBackend, HostileCountIsALimitErrorNamingTheCall) {
  // glGenTextures(2^30): 4 GiB of output names. The replay refuses it with
  // one line naming the call and frame, exit 3, and keeps what came before.
  std::string path = tmp(GetParam() + "-hostile.gltape");
  {
    test::SynthWriter s;
    using W = test::SynthWriter;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 100, 16, 16);
    s.call(api::Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT)});
    s.w.frame_end(1, 16, 16);
    s.call(api::Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT)});
    s.call(api::Fn::glGenTextures, {W::i(1 << 30), W::arr(nullptr, 0)});
    s.w.frame_end(1, 16, 16);
    std::string err;
    ASSERT_TRUE(s.w.close(&err)) << err;
  }
  Outcome r = run_gltape("replay " + path + " --backend " + GetParam());
  EXPECT_EQ(r.rc, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("call 2 (frame 1, glGenTextures)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("over the replay limit"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A client array recorded shorter than its draw reads (3 vertices recorded,
// glDrawArrays of 3000000): the implementation would read megabytes past the
// recorded bytes. The replay skips the draw, names it, and goes on; the
// draws that fit are replayed.
TEST_P(ReplayBackend, ClientArrayShorterThanTheDrawIsSkippedNotRead) {
  std::string path = tmp(GetParam() + "-short-array.gltape");
  {
    test::SynthWriter s;
    using W = test::SynthWriter;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 100, 16, 16);
    const float verts[3][3] = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}};
    s.call(api::Fn::glEnableClientState, {W::u(GL_VERTEX_ARRAY)});
    s.call(api::Fn::glVertexPointer, {W::i(3), W::u(GL_FLOAT), W::i(0), W::arr(nullptr, 0)});
    s.w.client_array(trace::ClientArraySlot::Vertex, 3, GL_FLOAT, 12, 0, verts, sizeof verts);
    s.call(api::Fn::glDrawArrays, {W::u(GL_TRIANGLES), W::i(0), W::i(3000000)});
    s.w.client_array(trace::ClientArraySlot::Vertex, 3, GL_FLOAT, 12, 0, verts, sizeof verts);
    s.call(api::Fn::glDrawArrays, {W::u(GL_TRIANGLES), W::i(1), W::i(3)});  // elements 1..3: one too many
    s.w.client_array(trace::ClientArraySlot::Vertex, 3, GL_FLOAT, 12, 0, verts, sizeof verts);
    s.call(api::Fn::glDrawArrays, {W::u(GL_TRIANGLES), W::i(0), W::i(3)});  // fits
    s.w.frame_end(1, 16, 16);
    std::string err;
    ASSERT_TRUE(s.w.close(&err)) << err;
  }
  Outcome r = run_gltape("replay " + path + " --backend " + GetParam());
  EXPECT_EQ(r.rc, 1) << r.out << r.err;  // not damage: the calls are skipped as unfaithful, the rest replays
  const std::string all = r.out + r.err;
  EXPECT_NE(all.find("glDrawArrays: a recorded client array is shorter than the draw reads (call skipped) "
                     "(first at call 2, 2 times)"),
            std::string::npos)
      << all;
}

TEST_P(ReplayBackend, HostileDrawableAndContextCountsAreLimitErrors) {
  std::string path = tmp(GetParam() + "-hostile-size.gltape");
  {
    test::SynthWriter s;
    using W = test::SynthWriter;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 100, 16, 16);
    s.call(api::Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT)});
    s.w.make_current(1, 100, 1u << 20, 1u << 20);  // 4 TiB of RGBA
    s.call(api::Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT)});
    std::string err;
    ASSERT_TRUE(s.w.close(&err)) << err;
  }
  Outcome r = run_gltape("replay " + path + " --backend " + GetParam());
  EXPECT_EQ(r.rc, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("drawable 1048576x1048576 after call 0 (frame 0) is over the replay limit"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  if (GetParam() != "soft") return;  // contexts: one backend is enough
  path = tmp("hostile-contexts.gltape");
  {
    test::SynthWriter s;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    for (uint64_t id = 1; id <= 1000; ++id) s.w.context(id, 0, cfg);
    std::string err;
    ASSERT_TRUE(s.w.close(&err)) << err;
  }
  r = run_gltape("replay " + path + " --backend soft");
  EXPECT_EQ(r.rc, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("context 65 is over the replay limit of 64 contexts"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Backends, ReplayBackend, ::testing::Values("soft", "osmesa", "egl", "window"),
                         [](const auto& info) { return info.param; });

TEST(Replay, UnknownBackendIsAUsageError) {
  std::string path = tmp("usage.gltape");
  test::write_synthetic_trace(path, {});
  Outcome o = run_gltape("replay " + path + " --backend nosuch");
  EXPECT_EQ(o.rc, 2);
  EXPECT_NE(o.err.find("unknown backend"), std::string::npos);
  Outcome m = run_gltape("replay /nonexistent.gltape --backend osmesa");
  EXPECT_EQ(m.rc, 2);
}

}  // namespace
}  // namespace gltape

namespace gltape {
namespace {

// glCallLists through glListBase with trace list names (10, 11) the backend
// names differently, and an interleaved client array as the capture records it.
TEST(ReplayOsmesa, CallListsWithBaseAndInterleavedArrays) {
  using api::Fn;
  std::string err;
  auto b = replay::make_backend("osmesa", &err);
  if (!b) GTEST_SKIP() << err;
  std::string path = tmp("lists.gltape");
  {
    test::SynthWriter s;
    using W = test::SynthWriter;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 1, 32, 32);
    s.call(test::Fn::glClearColor, {W::f(0), W::f(0), W::f(0), W::f(1)});
    s.call(test::Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT)});
    W::Arg ret = W::u(10);
    s.call(test::Fn::glGenLists, {W::i(2)}, &ret);
    for (int l = 0; l < 2; ++l) {
      float x0 = l ? 0.0f : -1.0f, x1 = l ? 1.0f : 0.0f;
      s.call(test::Fn::glNewList, {W::u(10 + l), W::u(GL_COMPILE)});
      s.call(test::Fn::glColor3f, {W::f(l ? 0 : 1), W::f(l ? 1 : 0), W::f(0)});
      s.call(test::Fn::glRectf, {W::f(x0), W::f(-1), W::f(x1), W::f(0)});
      s.call(test::Fn::glEndList, {});
    }
    s.call(test::Fn::glListBase, {W::u(10)});
    const uint8_t offsets[2] = {0, 1};
    s.call(test::Fn::glCallLists, {W::i(2), W::u(GL_UNSIGNED_BYTE), W::arr(offsets, 2)});
    // Upper half: an interleaved C3F_V3F triangle (blue).
    const float tri[3][6] = {{0, 0, 1, -1, 0.1f, 0}, {0, 0, 1, 1, 0.1f, 0}, {0, 0, 1, 0, 1, 0}};
    s.call(test::Fn::glInterleavedArrays, {W::u(GL_C3F_V3F), W::i(0), W::arr(nullptr, 0)});
    s.w.client_array(trace::ClientArraySlot::Interleaved, GL_C3F_V3F, 0, 24, 0, tri, sizeof tri);
    s.call(test::Fn::glDrawArrays, {W::u(GL_TRIANGLES), W::i(0), W::i(3)});
    s.w.frame_end(1, 32, 32);
    s.w.close();
  }
  Replayer r(*b);
  ASSERT_TRUE(r.open(path, &err));
  ASSERT_TRUE(r.run_until(StopAt::FrameEnd));
  Buffers buf;
  ASSERT_TRUE(r.read_buffers(&buf, &err)) << err;
  auto px = [&](int x, int y) { return &buf.color[(size_t(y) * 32 + x) * 4]; };
  EXPECT_EQ(px(4, 4)[0], 255);  // list 10: red, lower left
  EXPECT_EQ(px(4, 4)[1], 0);
  EXPECT_EQ(px(28, 4)[1], 255);  // list 11: green, lower right
  EXPECT_EQ(px(28, 4)[0], 0);
  EXPECT_EQ(px(16, 20)[2], 255);  // interleaved triangle: blue
  EXPECT_EQ(px(16, 20)[0], 0);
  EXPECT_EQ(px(2, 30)[2], 0);  // outside it
  for (const auto& u : r.unfaithful()) ADD_FAILURE() << u.what;
}

}  // namespace
}  // namespace gltape

namespace gltape {
namespace {

// Conformance's use: two replayers on two backends in one process, stepped
// frame by frame in lockstep (each backend's GL stays behind its own handle).
TEST(ReplayLockstep, OsmesaAndEglInOneProcess) {
  std::string err;
  auto a = replay::make_backend("osmesa", &err);
  if (!a) GTEST_SKIP() << err;
  auto b = replay::make_backend("egl", &err);
  if (!b) GTEST_SKIP() << err;
  std::string path = tmp("lockstep.gltape");
  test::write_synthetic_trace(path, {});
  Replayer ra(*a), rb(*b);
  ASSERT_TRUE(ra.open(path, &err));
  ASSERT_TRUE(rb.open(path, &err));
  int frames = 0;
  for (;;) {
    bool ga = ra.run_until(StopAt::FrameEnd), gb = rb.run_until(StopAt::FrameEnd);
    ASSERT_EQ(ga, gb);
    if (!ga) break;
    ++frames;
    Buffers ba, bb;
    ASSERT_TRUE(ra.read_buffers(&ba, &err)) << err;
    ASSERT_TRUE(rb.read_buffers(&bb, &err)) << err;
    ASSERT_EQ(ba.width, bb.width);
    ASSERT_EQ(ba.height, bb.height);
    size_t off = 0;
    for (size_t i = 0; i < ba.color.size(); ++i) off += std::abs(int(ba.color[i]) - int(bb.color[i])) > 2;
    EXPECT_EQ(off, 0u) << "frame " << frames - 1;  // both are llvmpipe
    ASSERT_EQ(ba.depth.size(), bb.depth.size());
    for (size_t i = 0; i < ba.depth.size(); ++i)
      if (std::fabs(ba.depth[i] - bb.depth[i]) > 1.0 / 65536) {
        ADD_FAILURE() << "depth differs at " << i;
        break;
      }
    EXPECT_EQ(ba.stencil, bb.stencil);
  }
  EXPECT_EQ(frames, 3);
  EXPECT_EQ(ra.status(), replay::Status::End);
  EXPECT_EQ(rb.status(), replay::Status::End);
}

TEST(ReplayLacks, SoftListsWhatTheTraceCallsThatItLacksBeforeReplaying) {
  std::string err;
  auto soft = replay::make_backend("soft", &err);
  if (!soft) GTEST_SKIP() << err;
  std::string path = tmp("lacks.gltape");
  {
    test::SynthWriter s;
    ASSERT_TRUE(s.open(path));
    trace::FramebufferConfig cfg;
    s.w.context(1, 0, cfg);
    s.w.make_current(1, 100, 8, 8);
    using W = test::SynthWriter;
    s.call(test::Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT)});         // call 0: soft has it
    s.call(test::Fn::glSampleMaski, {W::u(0), W::u(0xFFFFFFFFu)});  // call 1: ARB_texture_multisample
    s.call(test::Fn::glSampleMaski, {W::u(0), W::u(0xFFFFFFFFu)});  // call 2
    s.call(test::Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT)});         // call 3
    s.w.frame_end(1, 8, 8);
    ASSERT_TRUE(s.w.close(&err)) << err;
  }
  std::vector<replay::Lack> lacks;
  ASSERT_TRUE(replay::find_lacks(*soft, path, &lacks, &err)) << err;
  ASSERT_EQ(lacks.size(), 1u);
  EXPECT_EQ(lacks[0].describe("soft"),
            "soft lacks GL_ARB_texture_multisample: glSampleMaski first at call 1 (used 2 times)");
  EXPECT_FALSE(replay::find_lacks(*soft, tmp("no-such.gltape"), &lacks, &err));
  EXPECT_NE(err.find("no-such.gltape"), std::string::npos) << err;
}

}  // namespace
}  // namespace gltape
