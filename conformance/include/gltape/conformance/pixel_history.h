// Pixel history: everything that touched one pixel in one frame, call by
// call, on one backend, or on two side by side.
//
//   HistoryOptions o;
//   o.trace = "gears.gltape"; o.spec = "soft"; o.frame = 2; o.x = 120; o.y = 80;
//   PixelHistory h;
//   if (!pixel_history(o, &h, &err)) ...
//   fputs(format_history(h).c_str(), stdout);
//
// The frame is replayed call by call. After every call that can write the
// framebuffer (clears, draws, glEnd, display lists, glDrawPixels,
// glCopyPixels, glBitmap, glAccum, blits) outside glBegin/glEnd the pixel is
// read back; a call is listed when it changed the pixel or when the backend
// reported a fragment of it there. soft reports every fragment with what each
// per-fragment operation did to it (softgl_watch_pixel, softgl/softgl.h);
// other backends give the values read back only.
#pragma once

#include <softgl/softgl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gltape/backend.h"

namespace gltape::conformance {

struct HistoryOptions {
  std::string trace;
  std::string spec = "soft";  // a backend spec (NAME[:OPTION=VALUE,...])
  uint64_t frame = 0;
  int x = 0, y = 0;          // window coordinates, y from the bottom
  bool every_write = false;  // list every call that can write the framebuffer, changed or not
};

struct HistoryStep {
  uint64_t call = 0;
  std::string text;   // as `gltape dump` prints it
  bool read = false;  // `after` was read back (false inside glBegin/glEnd)
  replay::PixelValue after;
  std::vector<softgl_fragment> fragments;  // soft: the call's fragments at the pixel
};

struct PixelHistory {
  std::string backend;  // its description (renderer, version, options)
  uint64_t frame = 0;
  int x = 0, y = 0;
  bool fragments_reported = false;  // the backend reports fragments (soft)
  bool have_start = false;          // `start` was read (not before the first context)
  replay::PixelValue start;         // at the frame's start
  std::vector<HistoryStep> steps;
  bool frame_ended = false;  // the frame ended within the trace
  uint64_t last_call = 0;    // the frame's last call
  bool have_end = false;
  replay::PixelValue end;  // after the frame's last call
  std::string error;       // non-empty: the replay stopped early (damage, backend failure, a child's crash)
};

// The history in this process. False and *err (one line) when the trace or
// backend cannot be opened, or the pixel lies outside the frame's drawable.
bool pixel_history(const HistoryOptions& options, PixelHistory* out, std::string* err);
// The same in a child process (the backend's env.* options apply to it
// alone; a crash of the GL implementation ends only the child, and the
// history up to the call it crashed in comes back with error() saying so).
bool pixel_history_in_child(const HistoryOptions& options, PixelHistory* out, std::string* err);

// The history as text, one call after another, fragments indented below their call.
std::string format_history(const PixelHistory& h);
// Two histories of the same pixel side by side: every call either lists,
// the values after it on both sides, the first call after which they
// disagree (colour beyond color_tolerance in 1/255, depth beyond 2^-16,
// stencil at all) marked, with the fragments of that call on each side that
// reports them.
std::string format_histories(const PixelHistory& a, const PixelHistory& b, int color_tolerance = 2);
// The first call after which the two histories disagree; false when they never do.
bool first_disagreement(const PixelHistory& a, const PixelHistory& b, int color_tolerance, uint64_t* call);

}  // namespace gltape::conformance
