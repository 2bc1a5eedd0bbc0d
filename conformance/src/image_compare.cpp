// Buffer comparison under a tolerance policy (conformance/POLICIES.md).
//
// Every pixel is first compared with the pixel at the same position in the
// other image. One outside tolerance there may still be accepted when it is
// explained by the other image's neighbourhood, in both directions: A's
// pixel by B's neighbourhood AND B's pixel by A's (so a primitive edge that
// moved by a pixel passes while a pixel missing from one image does not).
// Explained means: colour within tolerance of a neighbour or of a blend of
// two neighbours; depth within tolerance of a neighbour continued along its
// own slope, or between two neighbours; stencil equal to a neighbour.
// Accepted pixels count against a cap.
#include "gltape/conformance/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <utility>
#include <vector>

namespace gltape::conformance {

const char* buffer_name(BufferKind k) {
  switch (k) {
    case BufferKind::Color: return "color";
    case BufferKind::Depth: return "depth";
    case BufferKind::Stencil: return "stencil";
  }
  return "?";
}

void BBox::add(int32_t x, int32_t y) {
  if (empty()) {
    x0 = x1 = x;
    y0 = y1 = y;
    return;
  }
  x0 = std::min(x0, x);
  x1 = std::max(x1, x);
  y0 = std::min(y0, y);
  y1 = std::max(y1, y);
}

namespace {

// The pixels of a (2r+1)^2 window around (x, y), clipped to the image.
struct Window {
  int x0, y0, x1, y1;
  Window(uint32_t w, uint32_t h, uint32_t x, uint32_t y, int r)
      : x0(std::max(0, static_cast<int>(x) - r)),
        y0(std::max(0, static_cast<int>(y) - r)),
        x1(std::min(static_cast<int>(w) - 1, static_cast<int>(x) + r)),
        y1(std::min(static_cast<int>(h) - 1, static_cast<int>(y) + r)) {}
};

// same(i): A's and B's pixels at position i are within tolerance.
// a_explained(x, y): A's pixel at (x, y) is explained by B's neighbourhood
// of (x, y) (b_explained the other way round); diff(i): their difference.
template <class Same, class AExplained, class BExplained, class Diff>
void compare_plane(uint32_t w, uint32_t h, const Policy& policy, int isolated, bool keep, Same same,
                   AExplained a_explained, BExplained b_explained, Diff diff, BufferCompare* out) {
  out->compared = true;
  out->deviating_cap = policy.deviating_cap(w, h);
  std::vector<std::pair<uint32_t, uint32_t>> failing_at;  // the first policy.isolated + 1 failing pixels
  if (keep) out->classes.assign(static_cast<size_t>(w) * h, kPixelOk);
  double worst = -1;
  bool worst_failing = false;
  auto note_worst = [&](uint32_t x, uint32_t y, double d, bool failing) {
    if ((failing && !worst_failing) || (failing == worst_failing && d > worst)) {
      worst = d;
      worst_failing = failing;
      out->worst_x = static_cast<int32_t>(x);
      out->worst_y = static_cast<int32_t>(y);
    }
  };
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      size_t i = static_cast<size_t>(y) * w + x;
      double d = diff(i);
      if (d > out->max_diff) out->max_diff = d;
      if (same(i)) continue;
      ++out->mismatched;
      out->bbox.add(static_cast<int32_t>(x), static_cast<int32_t>(y));
      if (policy.deviation > 0 && a_explained(x, y) && b_explained(x, y)) {
        ++out->deviating;
        if (keep) out->classes[i] = kPixelDeviating;
        note_worst(x, y, d, false);
      } else {
        ++out->failing;
        note_worst(x, y, d, true);
        if (keep) out->classes[i] = kPixelFailing;
        if (failing_at.size() <= static_cast<size_t>(isolated)) failing_at.push_back({x, y});
      }
    }
  }
  // A buffer with at most `isolated` failing pixels, each alone: no other
  // mismatched pixel (failing, or explained by the neighbourhood) among its
  // 8 neighbours: accepted. A changed region of several pixels always has
  // mismatched neighbours, so it is never accepted this way, however many of
  // its pixels the neighbourhood explains.
  if (out->failing > 0 && out->failing <= static_cast<uint64_t>(isolated)) {
    bool alone = true;
    for (size_t k = 0; k < failing_at.size() && alone; ++k) {
      const auto [x, y] = failing_at[k];
      for (int dy = -1; dy <= 1 && alone; ++dy)
        for (int dx = -1; dx <= 1 && alone; ++dx) {
          const int64_t nx = int64_t(x) + dx, ny = int64_t(y) + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= int64_t(w) || ny >= int64_t(h)) continue;
          alone = same(static_cast<size_t>(ny) * w + static_cast<size_t>(nx));
        }
    }
    if (alone) {
      out->isolated = out->failing;
      out->failing = 0;
      if (keep)
        for (const auto& [x, y] : failing_at) out->classes[static_cast<size_t>(y) * w + x] = kPixelDeviating;
    }
  }
  out->matched = out->failing == 0 && out->deviating <= out->deviating_cap;
}

// Whether colour v lies within tol (per channel) of the segment from p to q:
// some t in [0, 1] with |v - (p + t (q - p))| <= tol in every channel. Where
// an edge or a filtered texel boundary moved, the other image's pixel is such
// a blend of two of this image's neighbours.
bool on_segment(const uint8_t* v, const uint8_t* p, const uint8_t* q, int channels, int tol) {
  double lo = 0, hi = 1;
  for (int c = 0; c < channels; ++c) {
    double dv = static_cast<double>(v[c]) - p[c], dq = static_cast<double>(q[c]) - p[c];
    if (dq == 0) {
      if (std::fabs(dv) > tol) return false;
      continue;
    }
    double t0 = (dv - tol) / dq, t1 = (dv + tol) / dq;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

// Colour v (a pixel of one image) explained by image `img` around (x, y):
// within tol of a pixel within the deviation radius, or of a blend of two
// pixels of the 3x3 neighbourhood.
bool color_explained(const uint8_t* v, const uint8_t* img, uint32_t w, uint32_t h, uint32_t x, uint32_t y, int r,
                     int channels, int tol) {
  Window win(w, h, x, y, r);
  for (int yy = win.y0; yy <= win.y1; ++yy)
    for (int xx = win.x0; xx <= win.x1; ++xx) {
      const uint8_t* q = img + (static_cast<size_t>(yy) * w + static_cast<size_t>(xx)) * 4;
      bool ok = true;
      for (int c = 0; c < channels && ok; ++c) ok = std::abs(static_cast<int>(v[c]) - static_cast<int>(q[c])) <= tol;
      if (ok) return true;
    }
  Window n(w, h, x, y, 1);
  const uint8_t* px[9];
  int count = 0;
  for (int yy = n.y0; yy <= n.y1; ++yy)
    for (int xx = n.x0; xx <= n.x1; ++xx)
      px[count++] = img + (static_cast<size_t>(yy) * w + static_cast<size_t>(xx)) * 4;
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j)
      if (on_segment(v, px[i], px[j], channels, tol)) return true;
  return false;
}

// Depth gradient of `img` at (x, y): per axis the smaller of the two
// one-sided differences (so that at a silhouette the surface's own slope is
// taken, not the jump to the background), the larger of the two axes.
double depth_slope(const float* img, uint32_t w, uint32_t h, uint32_t x, uint32_t y) {
  auto at = [&](uint32_t xx, uint32_t yy) { return static_cast<double>(img[static_cast<size_t>(yy) * w + xx]); };
  double c = at(x, y);
  auto axis = [&](bool has_lo, double lo, bool has_hi, double hi) {
    double a = has_lo ? std::fabs(c - lo) : HUGE_VAL, b = has_hi ? std::fabs(hi - c) : HUGE_VAL;
    double m = std::min(a, b);
    return m == HUGE_VAL ? 0.0 : m;
  };
  double sx = axis(x > 0, x > 0 ? at(x - 1, y) : 0, x + 1 < w, x + 1 < w ? at(x + 1, y) : 0);
  double sy = axis(y > 0, y > 0 ? at(x, y - 1) : 0, y + 1 < h, y + 1 < h ? at(x, y + 1) : 0);
  double s = std::max(sx, sy);
  return std::isfinite(s) ? s : 0.0;
}

// Depth v explained by image `img` around (x, y): within tol of a pixel q of
// the deviation radius after following q's own slope for the distance from q
// to (x, y) (a surface whose edge moved by a pixel continues with its slope),
// or between two pixels of the 3x3 neighbourhood.
bool depth_explained(float v, const float* img, uint32_t w, uint32_t h, uint32_t x, uint32_t y, int r, double tol) {
  if (std::isnan(v)) return false;
  Window win(w, h, x, y, r);
  for (int yy = win.y0; yy <= win.y1; ++yy)
    for (int xx = win.x0; xx <= win.x1; ++xx) {
      double q = img[static_cast<size_t>(yy) * w + static_cast<size_t>(xx)];
      double dist = std::max(std::abs(xx - static_cast<int>(x)), std::abs(yy - static_cast<int>(y)));
      double allow =
          tol + (dist > 0 ? dist * depth_slope(img, w, h, static_cast<uint32_t>(xx), static_cast<uint32_t>(yy)) : 0);
      if (std::fabs(static_cast<double>(v) - q) <= allow) return true;
    }
  Window n(w, h, x, y, 1);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (int yy = n.y0; yy <= n.y1; ++yy)
    for (int xx = n.x0; xx <= n.x1; ++xx) {
      double q = img[static_cast<size_t>(yy) * w + static_cast<size_t>(xx)];
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
  return v >= lo - tol && v <= hi + tol;
}

bool stencil_explained(uint8_t v, const uint8_t* img, uint32_t w, uint32_t h, uint32_t x, uint32_t y, int r, int tol) {
  Window win(w, h, x, y, r);
  for (int yy = win.y0; yy <= win.y1; ++yy)
    for (int xx = win.x0; xx <= win.x1; ++xx)
      if (std::abs(static_cast<int>(v) -
                   static_cast<int>(img[static_cast<size_t>(yy) * w + static_cast<size_t>(xx)])) <= tol)
        return true;
  return false;
}

std::string format_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

int FrameOperations::rounding_steps() const {
  // A program's texture lookups take the place of the fixed texture stage:
  // the two never add up (at most four steps, 6/255 with the default policy).
  int n = (mask & (kOpTexture | kOpProgram)) ? 2 : 0;
  if (mask & kOpBlend) n += 1;
  if (mask & kOpFog) n += 1;
  return n;
}

std::string FrameOperations::describe() const {
  std::string s;
  auto add = [&](uint32_t bit, const char* name) {
    if (!(mask & bit)) return;
    if (!s.empty()) s += "+";
    s += name;
  };
  add(kOpTexture, "texture");
  add(kOpBlend, "blend");
  add(kOpFog, "fog");
  add(kOpProgram, "program");
  return s;
}

FrameCompare compare_frame(const FrameView& a, const FrameView& b, const Policy& policy, bool keep_classes,
                           FrameOperations ops) {
  FrameCompare r;
  r.width = a.width;
  r.height = a.height;
  r.color_tolerance = std::min(255, policy.color + policy.rounding * ops.rounding_steps());
  if (a.width != b.width || a.height != b.height) {
    r.size_differs = true;
    r.matched = false;
    return r;
  }
  const uint32_t w = a.width, h = a.height;
  const int radius = policy.deviation;
  if (a.color && b.color) {
    const uint8_t* ca = a.color;
    const uint8_t* cb = b.color;
    const int tol = r.color_tolerance;
    const int channels = policy.alpha ? 4 : 3;
    auto same = [=](size_t i) {
      for (int c = 0; c < channels; ++c)
        if (std::abs(static_cast<int>(ca[i * 4 + c]) - static_cast<int>(cb[i * 4 + c])) > tol) return false;
      return true;
    };
    auto a_explained = [=](uint32_t x, uint32_t y) {
      return color_explained(ca + (static_cast<size_t>(y) * w + x) * 4, cb, w, h, x, y, radius, channels, tol);
    };
    auto b_explained = [=](uint32_t x, uint32_t y) {
      return color_explained(cb + (static_cast<size_t>(y) * w + x) * 4, ca, w, h, x, y, radius, channels, tol);
    };
    auto diff = [=](size_t i) {
      int m = 0;
      for (int c = 0; c < channels; ++c)
        m = std::max(m, std::abs(static_cast<int>(ca[i * 4 + c]) - static_cast<int>(cb[i * 4 + c])));
      return static_cast<double>(m);
    };
    compare_plane(w, h, policy, policy.isolated, keep_classes, same, a_explained, b_explained, diff, &r.buffers[0]);
  }
  if (a.depth && b.depth) {
    const float* da = a.depth;
    const float* db = b.depth;
    const double tol = policy.depth;
    auto same = [=](size_t i) {
      if (tol == 0) return std::memcmp(&da[i], &db[i], sizeof(float)) == 0;
      return std::fabs(static_cast<double>(da[i]) - static_cast<double>(db[i])) <= tol;
    };
    auto a_explained = [=](uint32_t x, uint32_t y) {
      return depth_explained(da[static_cast<size_t>(y) * w + x], db, w, h, x, y, radius, tol);
    };
    auto b_explained = [=](uint32_t x, uint32_t y) {
      return depth_explained(db[static_cast<size_t>(y) * w + x], da, w, h, x, y, radius, tol);
    };
    auto diff = [=](size_t i) {
      double d = std::fabs(static_cast<double>(da[i]) - static_cast<double>(db[i]));
      return std::isnan(d) ? 1.0 : d;
    };
    compare_plane(w, h, policy, policy.isolated, keep_classes, same, a_explained, b_explained, diff, &r.buffers[1]);
  }
  if (a.stencil && b.stencil) {
    const uint8_t* sa = a.stencil;
    const uint8_t* sb = b.stencil;
    const int tol = policy.stencil;
    auto same = [=](size_t i) { return std::abs(static_cast<int>(sa[i]) - static_cast<int>(sb[i])) <= tol; };
    auto a_explained = [=](uint32_t x, uint32_t y) {
      return stencil_explained(sa[static_cast<size_t>(y) * w + x], sb, w, h, x, y, radius, tol);
    };
    auto b_explained = [=](uint32_t x, uint32_t y) {
      return stencil_explained(sb[static_cast<size_t>(y) * w + x], sa, w, h, x, y, radius, tol);
    };
    auto diff = [=](size_t i) {
      return static_cast<double>(std::abs(static_cast<int>(sa[i]) - static_cast<int>(sb[i])));
    };
    compare_plane(w, h, policy, 0, keep_classes, same, a_explained, b_explained, diff, &r.buffers[2]);
  }
  for (const BufferCompare& b : r.buffers)
    if (b.compared && !b.matched) r.matched = false;
  return r;
}

std::string FrameCompare::summary() const {
  if (size_differs) return "size differs";
  std::string s;
  for (int k = 0; k < 3; ++k) {
    const BufferCompare& b = buffers[k];
    if (!b.compared || b.mismatched == 0) continue;
    if (!s.empty()) s += "; ";
    s += buffer_name(static_cast<BufferKind>(k));
    s += b.matched ? " within tolerance: " : ": ";
    s += std::to_string(b.mismatched) + " px differ";
    if (b.deviating)
      s += " (" + std::to_string(b.deviating) + " explained by the neighbourhood, cap " +
           std::to_string(b.deviating_cap) + ")";
    if (b.isolated) s += " (" + std::to_string(b.isolated) + " isolated)";
    s += ", max " + format_number(b.max_diff);
    s += ", box " + std::to_string(b.bbox.x0) + "," + std::to_string(b.bbox.y0) + "-" + std::to_string(b.bbox.x1) +
         "," + std::to_string(b.bbox.y1);
  }
  if (s.empty()) s = "match";
  return s;
}

}  // namespace gltape::conformance
