// Small vector/matrix helpers. Matrices are column-major like GL: m[c*4+r].
#pragma once
#include <cmath>
#include <cstring>

namespace sgl {

struct Vec4 {
  float v[4];
  float& operator[](int i) { return v[i]; }
  float operator[](int i) const { return v[i]; }
};

inline Vec4 vec4(float x, float y, float z, float w) { return Vec4{{x, y, z, w}}; }

struct Mat4 {
  float m[16];
  static Mat4 identity() {
    Mat4 r{};
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0f;
    return r;
  }
  float& at(int r, int c) { return m[c * 4 + r]; }
  float at(int r, int c) const { return m[c * 4 + r]; }
};

// a * b (a applied after b to column vectors).
inline Mat4 mat_mul(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) {
      float s = 0.0f;
      for (int k = 0; k < 4; ++k) s += a.at(rr, k) * b.at(k, c);
      r.at(rr, c) = s;
    }
  return r;
}

inline Vec4 mat_apply(const Mat4& a, const Vec4& v) {
  Vec4 r;
  for (int rr = 0; rr < 4; ++rr)
    r[rr] = a.at(rr, 0) * v[0] + a.at(rr, 1) * v[1] + a.at(rr, 2) * v[2] + a.at(rr, 3) * v[3];
  return r;
}

inline Mat4 mat_transpose(const Mat4& a) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) r.at(rr, c) = a.at(c, rr);
  return r;
}

// General 4x4 inverse (Gauss-Jordan with partial pivoting, in double).
// Returns false (and identity) when singular.
bool mat_inverse(const Mat4& a, Mat4* out);

Mat4 mat_rotate(float angle_deg, float x, float y, float z);
Mat4 mat_translate(float x, float y, float z);
Mat4 mat_scale(float x, float y, float z);
Mat4 mat_frustum(double l, double r, double b, double t, double n, double f);
Mat4 mat_ortho(double l, double r, double b, double t, double n, double f);

inline float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void normalize3(float* v) {
  float len = std::sqrt(dot3(v, v));
  if (len > 0.0f) {
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
  }
}
inline float clamp01(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

}  // namespace sgl
