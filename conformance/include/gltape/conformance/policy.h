// Tolerance policies for comparing two renderings of the same frame.
// The reasoning behind each number is in conformance/POLICIES.md.
//
//   gltape::conformance::Policy p;
//   std::string err;
//   if (!gltape::conformance::parse_policy("color=3,deviation=1,max-deviating=0.5%", &p, &err)) ...
//   p.describe();   // "color=3,depth=1.52588e-05,stencil=0,deviation=1,max-deviating=0.5%,alpha=1,rounding=1,isolated=8"
#pragma once

#include <cstdint>
#include <string>

namespace gltape::conformance {

struct Policy {
  std::string base = "default";       // the named policy it started from: "exact" or "default"
  int color = 2;                      // per channel, in 1/255 units
  double depth = 1.0 / 65536.0;       // window z
  int stencil = 0;                    // absolute difference of stencil values
  int deviation = 1;                  // radius in pixels of the position-deviation search (0: off)
  double max_deviating = 1.0;         // cap on pixels accepted by the deviation search ...
  bool max_deviating_percent = true;  // ... as a percentage of the frame's pixels, else a count
  bool alpha = true;                  // compare the alpha channel
  // Extra colour tolerance, in 1/255 units, per fixed-point rounding step the
  // frame's draws go through (texture filtering and environment, blending,
  // fog: FrameOperations in image_compare.h). 0: the colour tolerance alone.
  int rounding = 1;
  // A buffer with at most this many failing pixels is accepted when each of
  // them is alone (no other mismatched pixel, failing or explained, among
  // its 8 neighbours): a sample point within the sub-pixel precision of a
  // vertex or a sliver covered by one implementation and not the other, a
  // pixel where two surfaces meet at equal depth (POLICIES.md). 0: off.
  int isolated = 8;

  static Policy exact();
  static Policy default_policy();
  // Pixels a frame of w x h may have accepted through position deviation.
  uint64_t deviating_cap(uint32_t w, uint32_t h) const;
  // Canonical text, accepted back by parse_policy.
  std::string describe() const;
};

// "exact", "default", or "[exact|default,]key=value,...": keys color, depth,
// stencil, deviation, max-deviating (N or N%), alpha (0 or 1), rounding, isolated. Items
// without a base start from "default". False, with *error, on bad text.
bool parse_policy(const std::string& text, Policy* out, std::string* error);

}  // namespace gltape::conformance
