// Scene tests through the OSMesa API: (a) exact against our golden PNG,
// (b) against Mesa's OSMesa within the tolerance of image_compare.h.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "image_compare.h"
#include "scenes.h"

namespace {

class SceneTest : public ::testing::TestWithParam<Scene> {};

TEST_P(SceneTest, MatchesGolden) {
  const Scene& s = GetParam();
  Image img = render(soft_backend(), s.w, s.h, s.fn);
  EXPECT_EQ(check_golden(s.name, img), "");
}

TEST_P(SceneTest, Deterministic) {
  const Scene& s = GetParam();
  Image a = render(soft_backend(), s.w, s.h, s.fn);
  Image b = render(soft_backend(), s.w, s.h, s.fn);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.stencil, b.stencil);
}

TEST_P(SceneTest, MatchesMesaWithinTolerance) {
  const Scene& s = GetParam();
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image ours = render(soft_backend(), s.w, s.h, s.fn);
  Image theirs = render(*mesa, s.w, s.h, s.fn);
  CompareResult c = compare_color(ours, theirs);
  CompareResult d = compare_depth(ours, theirs);
  CompareResult st = compare_stencil(ours, theirs);
  std::printf("MESA_COMPARE %-16s pixels=%d color_raw=%d color=%d depth_raw=%d depth=%d stencil_raw=%d stencil=%d\n",
              s.name.c_str(), s.w * s.h, c.raw_mismatches, c.mismatches, d.raw_mismatches, d.mismatches,
              st.raw_mismatches, st.mismatches);
  RecordProperty("color_mismatches", c.mismatches);
  RecordProperty("depth_mismatches", d.mismatches);
  RecordProperty("stencil_mismatches", st.mismatches);
  if (const char* dir = std::getenv("SOFTGL_DUMP_DIR")) {
    write_png(std::string(dir) + "/" + s.name + ".soft.png", ours);
    write_png(std::string(dir) + "/" + s.name + ".mesa.png", theirs);
  }
  for (auto [x, y] : c.failures) {
    const uint8_t* p = &ours.rgba[(size_t(y) * s.w + x) * 4];
    const uint8_t* q = &theirs.rgba[(size_t(y) * s.w + x) * 4];
    std::printf("  colour (%d,%d) soft=%d,%d,%d,%d mesa=%d,%d,%d,%d\n", x, y, p[0], p[1], p[2], p[3], q[0], q[1], q[2],
                q[3]);
  }
  for (auto [x, y] : d.failures)
    std::printf("  depth (%d,%d) soft=%.6f mesa=%.6f\n", x, y, ours.depth[size_t(y) * s.w + x],
                theirs.depth[size_t(y) * s.w + x]);
  // budget: 0.05% of the pixels unless the scene sets its own
  const int budget = s.max_color_mismatch >= 0 ? s.max_color_mismatch : s.w * s.h / 2000;
  EXPECT_LE(c.mismatches, budget);
  EXPECT_LE(d.mismatches, budget);
  EXPECT_LE(st.mismatches, budget);
}

}  // namespace

void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }

namespace {

INSTANTIATE_TEST_SUITE_P(Pipeline, SceneTest, ::testing::ValuesIn(all_scenes()),
                         [](const ::testing::TestParamInfo<Scene>& i) { return i.param.name; });

}  // namespace
