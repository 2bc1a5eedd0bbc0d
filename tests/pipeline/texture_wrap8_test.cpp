// The eight-lane wrap modes (raster/texture_wrap8.h) against the scalar
// wrap_nearest and wrap_linear (texture/texture_sample.h) the other loops
// use: the same indices and the same weight bits for every coordinate, in
// both of their paths (32-bit lanes where every floor fits, else 64-bit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "texture/texture_sample.h"

#if defined(__x86_64__)
#include "raster/texture_wrap8.h"

namespace {

using namespace sgl;

struct Wrapped8 {
  int nearest[8], i0[8], i1[8];
  float alpha[8];
};

// (GCC 12 warns about its own _mm512_undefined_* inside the conversion
// intrinsics: a known false positive, as in triangle_textured_avx512.cpp.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
SGL_AVX512 void wrap8(GLenum wrap, const float* s, int n, Wrapped8* out) {
  const __m256 v = _mm256_loadu_ps(s);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out->nearest), wrap_nearest8(wrap, v, n));
  __m256i i0, i1;
  __m256 alpha;
  wrap_linear8(wrap, v, n, &i0, &i1, &alpha);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out->i0), i0);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out->i1), i1);
  _mm256_storeu_ps(out->alpha, alpha);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

float from_bits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// Coordinates: every 3989th float bit pattern (all magnitudes, NaNs and
// infinities: eight neighbours mix them, so most groups take the 64-bit
// path), then small ones (texture space: the 32-bit path), with the floors
// around +-2^30 and the specials among them.
std::vector<float> coordinates(int n) {
  std::vector<float> v;
  for (uint64_t u = 0; u <= 0xFFFFFFFFu; u += 3989) v.push_back(from_bits(uint32_t(u)));
  uint32_t x = 12345;
  for (int i = 0; i < 1 << 19; ++i) {
    x = x * 1664525u + 1013904223u;
    v.push_back(float(int32_t(x >> 8) - (1 << 23)) / float(1 << 21));  // -4 .. 4
  }
  const float edge = float(1 << 30) / float(n);
  for (float e : {edge, -edge, 2 * edge, -2 * edge})
    for (int k = -8; k <= 8; ++k) v.push_back(std::nextafter(e, k < 0 ? -INFINITY : INFINITY) + float(k) / float(n));
  for (float e : {0.0f, -0.0f, INFINITY, -INFINITY, NAN, 1.0f, 0.5f, 1e30f, -1e30f}) v.push_back(e);
  while (v.size() % 8) v.push_back(0.25f);
  return v;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_as_scalar(GLenum wrap, int n) {
  const std::vector<float> s = coordinates(n);
  size_t differed = 0;
  for (size_t g = 0; g < s.size(); g += 8) {
    Wrapped8 w;
    wrap8(wrap, &s[g], n, &w);
    for (int l = 0; l < 8; ++l) {
      int i0, i1;
      float alpha;
      wrap_linear(wrap, s[g + l], n, &i0, &i1, &alpha);
      const bool same = w.nearest[l] == wrap_nearest(wrap, s[g + l], n) && w.i0[l] == i0 && w.i1[l] == i1 &&
                        same_bits(w.alpha[l], alpha);
      if (!same && ++differed <= 5) ADD_FAILURE() << std::hex << wrap << std::dec << " n " << n << " s " << s[g + l];
    }
  }
  EXPECT_EQ(differed, 0u) << std::hex << wrap << std::dec << " n " << n;
}

TEST(TextureWrap8, RepeatSameAsTheScalarWrap) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512";
  for (int n : {1, 2, 4, 64, 1024, 1 << 20, 1 << 30}) expect_same_as_scalar(GL_REPEAT, n);
}

TEST(TextureWrap8, ClampsSameAsTheScalarWrap) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512";
  for (GLenum wrap : {GLenum(GL_CLAMP), GLenum(GL_CLAMP_TO_EDGE)})
    for (int n : {1, 2, 3, 64, 100, 1000, 1 << 20}) expect_same_as_scalar(wrap, n);
}

}  // namespace
#endif
