#include "main/vecmath.h"

namespace sgl {

bool mat_inverse(const Mat4& a, Mat4* out) {
  double m[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      m[r][c] = a.at(r, c);
      m[r][c + 4] = (r == c) ? 1.0 : 0.0;
    }
  for (int c = 0; c < 4; ++c) {
    int piv = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[piv][c])) piv = r;
    if (m[piv][c] == 0.0) {
      *out = Mat4::identity();
      return false;
    }
    if (piv != c)
      for (int k = 0; k < 8; ++k) std::swap(m[c][k], m[piv][k]);
    double inv = 1.0 / m[c][c];
    for (int k = 0; k < 8; ++k) m[c][k] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      double f = m[r][c];
      if (f == 0.0) continue;
      for (int k = 0; k < 8; ++k) m[r][k] -= f * m[c][k];
    }
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out->at(r, c) = static_cast<float>(m[r][c + 4]);
  return true;
}

Mat4 mat_rotate(float angle_deg, float x, float y, float z) {
  Mat4 r = Mat4::identity();
  double len = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
  if (len == 0.0) return r;
  double ux = x / len, uy = y / len, uz = z / len;
  double a = angle_deg * 3.14159265358979323846 / 180.0;
  double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
  r.at(0, 0) = float(ux * ux * t + c);
  r.at(0, 1) = float(ux * uy * t - uz * s);
  r.at(0, 2) = float(ux * uz * t + uy * s);
  r.at(1, 0) = float(uy * ux * t + uz * s);
  r.at(1, 1) = float(uy * uy * t + c);
  r.at(1, 2) = float(uy * uz * t - ux * s);
  r.at(2, 0) = float(uz * ux * t - uy * s);
  r.at(2, 1) = float(uz * uy * t + ux * s);
  r.at(2, 2) = float(uz * uz * t + c);
  return r;
}

Mat4 mat_translate(float x, float y, float z) {
  Mat4 r = Mat4::identity();
  r.at(0, 3) = x;
  r.at(1, 3) = y;
  r.at(2, 3) = z;
  return r;
}

Mat4 mat_scale(float x, float y, float z) {
  Mat4 r = Mat4::identity();
  r.at(0, 0) = x;
  r.at(1, 1) = y;
  r.at(2, 2) = z;
  return r;
}

Mat4 mat_frustum(double l, double r, double b, double t, double n, double f) {
  Mat4 m{};
  m.at(0, 0) = float(2 * n / (r - l));
  m.at(0, 2) = float((r + l) / (r - l));
  m.at(1, 1) = float(2 * n / (t - b));
  m.at(1, 2) = float((t + b) / (t - b));
  m.at(2, 2) = float(-(f + n) / (f - n));
  m.at(2, 3) = float(-2 * f * n / (f - n));
  m.at(3, 2) = -1.0f;
  return m;
}

Mat4 mat_ortho(double l, double r, double b, double t, double n, double f) {
  Mat4 m = Mat4::identity();
  m.at(0, 0) = float(2 / (r - l));
  m.at(0, 3) = float(-(r + l) / (r - l));
  m.at(1, 1) = float(2 / (t - b));
  m.at(1, 3) = float(-(t + b) / (t - b));
  m.at(2, 2) = float(-2 / (f - n));
  m.at(2, 3) = float(-(f + n) / (f - n));
  return m;
}

}  // namespace sgl
