// Image comparison for scene tests.
//
// exact:    every byte equal (our own golden images: regressions).
// tolerant: (our image vs Mesa's) a pixel matches when every channel
//           differs by at most kColorTolerance (2/255); a pixel that does
//           not match still passes when some pixel within 1 px (8-neighbour)
//           in the other image matches it, which accepts edges that moved by
//           one pixel (the position-deviation idea of dEQP's compare).
//           Depth: |dz| <= kDepthTolerance in window z, same neighbour rule.
//           Stencil: equal values, same neighbour rule.
//           A scene passes when at most 0.05% of its pixels still fail
//           (scenes.h); the counts are printed as MESA_COMPARE lines.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "backend.h"

constexpr int kColorTolerance = 2;
constexpr float kDepthTolerance = 1.0f / 4096.0f;

struct CompareResult {
  int raw_mismatches = 0;                     // pixels over the tolerance at the same position
  int mismatches = 0;                         // after the 1-pixel neighbour rule
  std::vector<std::pair<int, int>> failures;  // first few failing pixels
};

CompareResult compare_color(const Image& a, const Image& b);
CompareResult compare_depth(const Image& a, const Image& b);
CompareResult compare_stencil(const Image& a, const Image& b);
// r's failing pixels, "(x,y) soft R,G,B,A mesa R,G,B,A" each on a line of
// its own (empty when there are none): for a failed expectation's message.
std::string failing_pixels(const Image& ours, const Image& theirs, const CompareResult& r);

bool write_png(const std::string& path, const Image& img);
bool read_png(const std::string& path, Image* img);

// Golden images live in tests/pipeline/golden/<name>.png. With
// SOFTGL_UPDATE_GOLDEN=1 in the environment the golden is (re)written
// instead of compared. Returns "" on match, else a message.
std::string check_golden(const std::string& name, const Image& img);
