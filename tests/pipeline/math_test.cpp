// Matrix maths: products, inverse, GL's rotate/frustum/ortho formulas.
#include <gtest/gtest.h>

#include "main/vecmath.h"

using namespace sgl;

namespace {

void expect_mat_near(const Mat4& a, const Mat4& b, float eps = 1e-5f) {
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(a.m[i], b.m[i], eps) << "element " << i;
}

TEST(Math, IdentityAndProduct) {
  Mat4 t = mat_translate(1, 2, 3), s = mat_scale(2, 3, 4);
  Mat4 ts = mat_mul(t, s);
  Vec4 v = mat_apply(ts, vec4(1, 1, 1, 1));
  EXPECT_FLOAT_EQ(v[0], 3);
  EXPECT_FLOAT_EQ(v[1], 5);
  EXPECT_FLOAT_EQ(v[2], 7);
  EXPECT_FLOAT_EQ(v[3], 1);
  expect_mat_near(mat_mul(Mat4::identity(), ts), ts);
}

TEST(Math, ColumnMajorLayout) {
  Mat4 t = mat_translate(5, 6, 7);
  EXPECT_FLOAT_EQ(t.m[12], 5);
  EXPECT_FLOAT_EQ(t.m[13], 6);
  EXPECT_FLOAT_EQ(t.m[14], 7);
}

TEST(Math, RotateMatchesReferenceFormula) {
  Mat4 r = mat_rotate(90, 0, 0, 1);
  Vec4 v = mat_apply(r, vec4(1, 0, 0, 1));
  EXPECT_NEAR(v[0], 0, 1e-6);
  EXPECT_NEAR(v[1], 1, 1e-6);
  Mat4 r2 = mat_rotate(120, 1, 1, 1);  // cycles the axes
  Vec4 w = mat_apply(r2, vec4(1, 0, 0, 0));
  EXPECT_NEAR(w[0], 0, 1e-6);
  EXPECT_NEAR(w[1], 1, 1e-6);
  EXPECT_NEAR(w[2], 0, 1e-6);
}

TEST(Math, InverseOfProduct) {
  Mat4 m = mat_mul(mat_mul(mat_translate(1, -2, 3), mat_rotate(33, 1, 2, 3)), mat_scale(2, 0.5f, 3));
  Mat4 inv;
  ASSERT_TRUE(mat_inverse(m, &inv));
  expect_mat_near(mat_mul(m, inv), Mat4::identity());
  Mat4 singular = mat_scale(1, 0, 1);
  EXPECT_FALSE(mat_inverse(singular, &inv));
}

TEST(Math, FrustumMapsNearAndFar) {
  Mat4 f = mat_frustum(-1, 1, -1, 1, 1, 10);
  Vec4 n = mat_apply(f, vec4(0, 0, -1, 1));
  Vec4 fa = mat_apply(f, vec4(0, 0, -10, 1));
  EXPECT_NEAR(n[2] / n[3], -1, 1e-6);
  EXPECT_NEAR(fa[2] / fa[3], 1, 1e-6);
  Vec4 c = mat_apply(f, vec4(1, 1, -1, 1));
  EXPECT_NEAR(c[0] / c[3], 1, 1e-6);
}

TEST(Math, OrthoMapsBox) {
  Mat4 o = mat_ortho(0, 100, 0, 50, -1, 1);
  Vec4 a = mat_apply(o, vec4(100, 50, 1, 1));
  EXPECT_NEAR(a[0], 1, 1e-6);
  EXPECT_NEAR(a[1], 1, 1e-6);
  EXPECT_NEAR(a[2], -1, 1e-6);
}

}  // namespace
