// Buffer comparison under a tolerance policy (conformance/POLICIES.md).
//
// Every pixel is first compared with the pixel at the same position in the
// other image. One outside tolerance there may still be accepted by the
// position-deviation search: A's pixel must match some B pixel within the
// radius AND B's pixel must match some A pixel within the radius (both
// directions, so a primitive edge that moved by a pixel passes while a pixel
// missing from one image does not). Accepted pixels count against a cap.
#include "gltape/conformance/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>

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

// match(ia, ib): A's pixel ia within tolerance of B's pixel ib.
// diff(i): difference of the two pixels at position i.
template <class Match, class Diff>
void compare_plane(uint32_t w, uint32_t h, const Policy& policy, bool keep, Match match, Diff diff,
                   BufferCompare* out) {
  out->compared = true;
  out->deviating_cap = policy.deviating_cap(w, h);
  if (keep) out->classes.assign(static_cast<size_t>(w) * h, kPixelOk);
  const int r = policy.deviation;
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      size_t i = static_cast<size_t>(y) * w + x;
      double d = diff(i);
      if (d > out->max_diff) out->max_diff = d;
      if (match(i, i)) continue;
      ++out->mismatched;
      out->bbox.add(static_cast<int32_t>(x), static_cast<int32_t>(y));
      bool a_found = false, b_found = false;
      if (r > 0) {
        int y0 = std::max(0, static_cast<int>(y) - r), y1 = std::min(static_cast<int>(h) - 1, static_cast<int>(y) + r);
        int x0 = std::max(0, static_cast<int>(x) - r), x1 = std::min(static_cast<int>(w) - 1, static_cast<int>(x) + r);
        for (int yy = y0; yy <= y1 && !(a_found && b_found); ++yy) {
          for (int xx = x0; xx <= x1; ++xx) {
            size_t j = static_cast<size_t>(yy) * w + static_cast<size_t>(xx);
            if (!a_found && match(i, j)) a_found = true;
            if (!b_found && match(j, i)) b_found = true;
            if (a_found && b_found) break;
          }
        }
      }
      if (a_found && b_found) {
        ++out->deviating;
        if (keep) out->classes[i] = kPixelDeviating;
      } else {
        ++out->failing;
        if (keep) out->classes[i] = kPixelFailing;
      }
    }
  }
  out->matched = out->failing == 0 && out->deviating <= out->deviating_cap;
}

std::string format_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

FrameCompare compare_frame(const FrameView& a, const FrameView& b, const Policy& policy, bool keep_classes) {
  FrameCompare r;
  r.width = a.width;
  r.height = a.height;
  if (a.width != b.width || a.height != b.height) {
    r.size_differs = true;
    r.matched = false;
    return r;
  }
  const uint32_t w = a.width, h = a.height;
  if (a.color && b.color) {
    const uint8_t* ca = a.color;
    const uint8_t* cb = b.color;
    const int tol = policy.color;
    const int channels = policy.alpha ? 4 : 3;
    auto match = [=](size_t ia, size_t ib) {
      const uint8_t* pa = ca + ia * 4;
      const uint8_t* pb = cb + ib * 4;
      for (int c = 0; c < channels; ++c)
        if (std::abs(static_cast<int>(pa[c]) - static_cast<int>(pb[c])) > tol) return false;
      return true;
    };
    auto diff = [=](size_t i) {
      int m = 0;
      for (int c = 0; c < channels; ++c)
        m = std::max(m, std::abs(static_cast<int>(ca[i * 4 + c]) - static_cast<int>(cb[i * 4 + c])));
      return static_cast<double>(m);
    };
    compare_plane(w, h, policy, keep_classes, match, diff, &r.buffers[0]);
  }
  if (a.depth && b.depth) {
    const float* da = a.depth;
    const float* db = b.depth;
    const double tol = policy.depth;
    auto match = [=](size_t ia, size_t ib) {
      if (tol == 0) return std::memcmp(&da[ia], &db[ib], sizeof(float)) == 0;
      return std::fabs(static_cast<double>(da[ia]) - static_cast<double>(db[ib])) <= tol;
    };
    auto diff = [=](size_t i) {
      double d = std::fabs(static_cast<double>(da[i]) - static_cast<double>(db[i]));
      return std::isnan(d) ? 1.0 : d;
    };
    compare_plane(w, h, policy, keep_classes, match, diff, &r.buffers[1]);
  }
  if (a.stencil && b.stencil) {
    const uint8_t* sa = a.stencil;
    const uint8_t* sb = b.stencil;
    const int tol = policy.stencil;
    auto match = [=](size_t ia, size_t ib) {
      return std::abs(static_cast<int>(sa[ia]) - static_cast<int>(sb[ib])) <= tol;
    };
    auto diff = [=](size_t i) {
      return static_cast<double>(std::abs(static_cast<int>(sa[i]) - static_cast<int>(sb[i])));
    };
    compare_plane(w, h, policy, keep_classes, match, diff, &r.buffers[2]);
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
      s += " (" + std::to_string(b.deviating) + " accepted as moved by a pixel, cap " +
           std::to_string(b.deviating_cap) + ")";
    s += ", max " + format_number(b.max_diff);
    s += ", box " + std::to_string(b.bbox.x0) + "," + std::to_string(b.bbox.y0) + "-" + std::to_string(b.bbox.x1) +
         "," + std::to_string(b.bbox.y1);
  }
  if (s.empty()) s = "match";
  return s;
}

}  // namespace gltape::conformance
