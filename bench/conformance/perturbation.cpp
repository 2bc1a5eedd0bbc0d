// Detection power of the default tolerance policy: random single-call
// perturbations of traces, each replayed against the unperturbed trace.
//
//   bench-conformance-perturbation [--backend soft] [--per-kind N] [--seed S] TRACE...
//
// For every trace, N calls of each kind are picked at random (fixed seed):
//   colour   a glColor* call's red component off by 8/255
//   vertex   a glVertex* call (inside glBegin/glEnd) moved by 2 pixels in
//            window coordinates (along the object axis that moves it most)
//   draw     one draw skipped (a whole glBegin/glEnd, or a glDraw*/glCallList)
//   enable   one glEnable/glDisable turned into the other
// The frame holding the call is replayed with and without the change on the
// same backend. A perturbation is significant when it changes at least 16
// pixels by at least 8/255 in a colour channel; it is detected when
// compare_frame under the default policy (with the frame's operations, as
// `gltape compare` uses them) says the frames differ. Prints one line per
// perturbation, a table per kind and the total, the figure
// conformance/README.md quotes (goal: at least 95% of the significant ones).
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "gltape/backend.h"
#include "gltape/conformance/frame_operations.h"
#include "gltape/conformance/image_compare.h"
#include "gltape/conformance/policy.h"
#include "gltape/replayer.h"
#include "gltape/trace_reader.h"

namespace {

using namespace gltape;
using conformance::FrameImage;

enum Kind { kColour, kVertex, kDraw, kEnable, kKinds };
const char* const kKindName[kKinds] = {"colour", "vertex", "draw", "enable"};

struct Candidate {
  Kind kind;
  uint64_t call = 0, frame = 0;
  uint64_t begin = 0, end = 0;  // vertex: its glBegin; draw: the calls skipped
};

bool is_vertex(std::string_view n) { return n.size() >= 10 && n.starts_with("glVertex") && n[8] >= '2' && n[8] <= '4'; }
bool is_colour(std::string_view n) { return n.size() >= 9 && n.starts_with("glColor") && (n[7] == '3' || n[7] == '4'); }

bool scan(const std::string& path, std::vector<Candidate>* out, std::string* err) {
  trace::TraceReader reader;
  if (!reader.open(path)) {
    *err = reader.error();
    return false;
  }
  trace::Record rec;
  uint64_t frame = 0, begin = 0;
  bool in_begin = false, compiling = false;
  while (reader.next(rec)) {
    if (rec.type == trace::RecordType::FrameEnd) {
      ++frame;
      continue;
    }
    if (rec.type != trace::RecordType::Call || !rec.call.fn) continue;
    std::string_view n = rec.call.fn->name;
    uint64_t c = rec.call.number;
    if (n == "glNewList") compiling = true;
    if (n == "glEndList") compiling = false;
    if (compiling) continue;  // a change inside a list shows only where it is called
    if (n == "glBegin") {
      in_begin = true;
      begin = c;
    } else if (n == "glEnd" && in_begin) {
      in_begin = false;
      out->push_back({kDraw, begin, frame, begin, c});
    } else if (is_vertex(n) && in_begin) {
      out->push_back({kVertex, c, frame, begin, c});
    } else if (is_colour(n)) {
      out->push_back({kColour, c, frame, c, c});
    } else if (n == "glEnable" || n == "glDisable") {
      out->push_back({kEnable, c, frame, c, c});
    } else if (!in_begin && (n == "glDrawArrays" || n == "glDrawElements" || n == "glDrawRangeElements" ||
                             n == "glCallList" || n == "glCallLists")) {
      out->push_back({kDraw, c, frame, c, c});
    }
  }
  return true;
}

// The element type of a glColor*/glVertex* name ("f", "d", "ub", ...), after
// the component count.
std::string element_type(std::string_view n, size_t digit_at) {
  std::string t(n.substr(digit_at + 1));
  if (!t.empty() && t.back() == 'v') t.pop_back();
  return t;
}

double type_max(const std::string& t) {
  if (t == "b") return 127;
  if (t == "ub") return 255;
  if (t == "s") return 32767;
  if (t == "us") return 65535;
  if (t == "i") return 2147483647.0;
  if (t == "ui") return 4294967295.0;
  return 1;  // f, d
}

// Reads/writes component k of a glColor*/glVertex* call (scalar arguments
// or the array of a *v form, copied to `own` so the trace's bytes stay).
struct Components {
  trace::Call& c;
  std::string type;
  bool vector;
  std::vector<uint8_t>& own;
  size_t width() const {
    if (type == "b" || type == "ub") return 1;
    if (type == "s" || type == "us") return 2;
    if (type == "d") return 8;
    return 4;
  }
  double get(int k) const {
    if (!vector) {
      const trace::Value& v = c.args[k];
      if (type == "f") return v.f;
      if (type == "d") return v.d;
      if (type == "ub" || type == "us" || type == "ui") return static_cast<double>(v.u);
      return static_cast<double>(v.i);
    }
    const uint8_t* p = c.args[0].data + k * width();
    if (type == "f") {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    if (type == "d") {
      double d;
      std::memcpy(&d, p, 8);
      return d;
    }
    if (type == "b") return static_cast<int8_t>(p[0]);
    if (type == "ub") return p[0];
    if (type == "s") {
      int16_t s;
      std::memcpy(&s, p, 2);
      return s;
    }
    if (type == "us") {
      uint16_t s;
      std::memcpy(&s, p, 2);
      return s;
    }
    if (type == "i") {
      int32_t i;
      std::memcpy(&i, p, 4);
      return i;
    }
    uint32_t u;
    std::memcpy(&u, p, 4);
    return u;
  }
  void set(int k, double value) {
    const bool integer = type != "f" && type != "d";
    if (integer) value = std::round(value);
    if (!vector) {
      trace::Value& v = c.args[k];
      if (type == "f") {
        v.f = static_cast<float>(value);
        v.d = v.f;
      } else if (type == "d") {
        v.d = value;
      } else if (type == "ub" || type == "us" || type == "ui") {
        v.u = static_cast<uint64_t>(value);
      } else {
        v.i = static_cast<int64_t>(value);
      }
      return;
    }
    if (own.empty()) {
      own.assign(c.args[0].data, c.args[0].data + c.args[0].size);
      c.args[0].data = own.data();
    }
    uint8_t* p = own.data() + k * width();
    if (type == "f") {
      float f = static_cast<float>(value);
      std::memcpy(p, &f, 4);
    } else if (type == "d") {
      std::memcpy(p, &value, 8);
    } else if (type == "b") {
      p[0] = static_cast<uint8_t>(static_cast<int8_t>(value));
    } else if (type == "ub") {
      p[0] = static_cast<uint8_t>(value);
    } else if (type == "s") {
      int16_t s = static_cast<int16_t>(value);
      std::memcpy(p, &s, 2);
    } else if (type == "us") {
      uint16_t s = static_cast<uint16_t>(value);
      std::memcpy(p, &s, 2);
    } else if (type == "i") {
      int32_t i = static_cast<int32_t>(value);
      std::memcpy(p, &i, 4);
    } else {
      uint32_t u = static_cast<uint32_t>(value);
      std::memcpy(p, &u, 4);
    }
  }
};

struct Transform {
  double mv[16], proj[16];
  int vp[4];
  bool window(const double v[4], double* x, double* y) const {
    double e[4], c[4];
    for (int r = 0; r < 4; ++r) e[r] = mv[r] * v[0] + mv[4 + r] * v[1] + mv[8 + r] * v[2] + mv[12 + r] * v[3];
    for (int r = 0; r < 4; ++r) c[r] = proj[r] * e[0] + proj[4 + r] * e[1] + proj[8 + r] * e[2] + proj[12 + r] * e[3];
    if (!(c[3] > 1e-9)) return false;
    *x = vp[0] + (c[0] / c[3] + 1) * vp[2] / 2;
    *y = vp[1] + (c[1] / c[3] + 1) * vp[3] / 2;
    return std::isfinite(*x) && std::isfinite(*y);
  }
};

struct Replayed {
  bool ok = false;
  bool applied = false;  // the change could be made (a vertex in front of the eye, ...)
  FrameImage frame;
  std::string error;
};

FrameImage to_image(const replay::Buffers& b) {
  FrameImage f;
  f.width = b.width;
  f.height = b.height;
  f.color = b.color;
  f.depth = b.depth;
  f.stencil = b.stencil;
  return f;
}

// Replays `path` on a fresh backend to the end of frame `frame`, with the
// perturbation `p` (nullptr: none).
Replayed replay_frame(const std::string& backend_name, const std::string& path, uint64_t frame, const Candidate* p) {
  Replayed out;
  std::unique_ptr<replay::Backend> be = replay::make_backend(backend_name, &out.error);
  if (!be) return out;
  replay::ReplayOptions options;
  replay::Replayer* rp = nullptr;
  std::vector<uint8_t> own;
  Transform xf{};
  bool have_xf = false;
  out.applied = p == nullptr;
  if (p) {
    options.call_filter = [&](trace::Call& c) {
      if (c.number < p->begin || c.number > p->end) return true;
      std::string_view n = c.fn->name;
      switch (p->kind) {
        case kDraw: out.applied = true; return false;
        case kEnable: {
          out.applied = true;
          std::string other = n == "glEnable" ? "glDisable" : "glEnable";
          for (const trace::TraceFunction& f : rp->reader().functions())
            if (f.name == other) {
              c.fn = &f;
              return true;
            }
          return false;  // the trace never calls the other one: leave the cap as it was
        }
        case kColour: {
          Components comp{c, element_type(n, 7), n.back() == 'v', own};
          double max = type_max(comp.type), v = comp.get(0);
          double step = std::max(1.0, max * 8.0 / 255.0);
          if (comp.type == "f" || comp.type == "d") step = 8.0 / 255.0;
          comp.set(0, v + step <= max ? v + step : v - step);
          out.applied = true;
          return true;
        }
        case kVertex: {
          if (c.number == p->begin) {  // the glBegin: the transformation of the vertex
            auto getd = reinterpret_cast<void (*)(GLenum, GLdouble*)>(be->get_proc_address("glGetDoublev"));
            auto geti = reinterpret_cast<void (*)(GLenum, GLint*)>(be->get_proc_address("glGetIntegerv"));
            if (getd && geti) {
              getd(GL_MODELVIEW_MATRIX, xf.mv);
              getd(GL_PROJECTION_MATRIX, xf.proj);
              geti(GL_VIEWPORT, xf.vp);
              have_xf = true;
            }
            return true;
          }
          if (c.number != p->call || !have_xf) return true;
          int count = n[8] - '0';
          Components comp{c, element_type(n, 8), n.back() == 'v', own};
          double v[4] = {0, 0, 0, 1};
          for (int k = 0; k < count; ++k) v[k] = comp.get(k);
          double x0, y0;
          if (!xf.window(v, &x0, &y0)) return true;
          int best = -1;
          double best_rate = 0;
          for (int k = 0; k < std::min(count, 3); ++k) {
            double h = 1e-3 * std::max(1.0, std::fabs(v[k]));
            double w[4] = {v[0], v[1], v[2], v[3]};
            w[k] += h;
            double x1, y1;
            if (!xf.window(w, &x1, &y1)) continue;
            double rate = std::hypot(x1 - x0, y1 - y0) / h;
            if (rate > best_rate) {
              best_rate = rate;
              best = k;
            }
          }
          if (best < 0 || best_rate <= 0) return true;
          comp.set(best, v[best] + 2.0 / best_rate);
          out.applied = true;
          return true;
        }
        default: return true;
      }
    };
  }
  replay::Replayer r(*be, options);
  rp = &r;
  if (!r.open(path, &out.error)) return out;
  while (r.run_until(replay::StopAt::FrameEnd)) {
    if (r.frame_count() == frame + 1) {
      replay::Buffers b;
      if (!r.read_buffers(&b, &out.error)) return out;
      out.frame = to_image(b);
      out.ok = true;
      return out;
    }
  }
  out.error = r.error().empty() ? "the trace ended before frame " + std::to_string(frame) : r.error();
  return out;
}

uint64_t changed_pixels(const FrameImage& a, const FrameImage& b, int threshold) {
  if (a.width != b.width || a.height != b.height) return static_cast<uint64_t>(a.width) * a.height;
  uint64_t n = 0;
  for (size_t i = 0; i < static_cast<size_t>(a.width) * a.height; ++i) {
    int m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(a.color[i * 4 + c]) - int(b.color[i * 4 + c])));
    if (m >= threshold) ++n;
  }
  return n;
}

struct Tally {
  int picked = 0, not_applied = 0, significant = 0, detected = 0, minor = 0, minor_detected = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string backend = "soft";
  int per_kind = 5;
  uint64_t seed = 1;
  std::vector<std::string> traces;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if ((a == "--backend" || a == "--per-kind" || a == "--seed") && i + 1 < argc) {
      std::string v = argv[++i];
      if (a == "--backend") backend = v;
      else if (a == "--per-kind") per_kind = std::max(1, std::atoi(v.c_str()));
      else seed = std::strtoull(v.c_str(), nullptr, 10);
    } else if (a.starts_with("--")) {
      std::fprintf(stderr, "usage: %s [--backend B] [--per-kind N] [--seed S] TRACE...\n", argv[0]);
      return 2;
    } else {
      traces.push_back(a);
    }
  }
  if (traces.empty()) {
    std::fprintf(stderr, "usage: %s [--backend B] [--per-kind N] [--seed S] TRACE...\n", argv[0]);
    return 2;
  }
  const conformance::Policy policy = conformance::Policy::default_policy();
  Tally total[kKinds];
  std::printf(
      "| trace | kind | call | frame | pixels changed by >= 8/255 | significant | detected "
      "|\n|---|---|---|---|---|---|---|\n");
  for (const std::string& path : traces) {
    std::string err;
    std::vector<Candidate> cands;
    std::vector<conformance::FrameOperations> ops;
    if (!scan(path, &cands, &err) || !conformance::scan_frame_operations(path, &ops, &err)) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), err.c_str());
      continue;
    }
    std::string name = path.substr(path.find_last_of('/') + 1);
    std::mt19937_64 rng(seed ^ std::hash<std::string>{}(name));
    std::map<uint64_t, FrameImage> reference;
    for (int k = 0; k < kKinds; ++k) {
      std::vector<const Candidate*> pool;
      for (const Candidate& c : cands)
        if (c.kind == k) pool.push_back(&c);
      std::shuffle(pool.begin(), pool.end(), rng);
      int taken = 0;
      for (const Candidate* c : pool) {
        if (taken >= per_kind) break;
        ++taken;
        Tally& t = total[k];
        ++t.picked;
        auto ref = reference.find(c->frame);
        if (ref == reference.end()) {
          Replayed r = replay_frame(backend, path, c->frame, nullptr);
          if (!r.ok) {
            std::fprintf(stderr, "%s: frame %llu: %s\n", name.c_str(), (unsigned long long)c->frame, r.error.c_str());
            --t.picked;
            break;
          }
          ref = reference.emplace(c->frame, std::move(r.frame)).first;
        }
        Replayed p = replay_frame(backend, path, c->frame, c);
        if (!p.ok || !p.applied) {
          ++t.not_applied;
          continue;
        }
        uint64_t changed = changed_pixels(ref->second, p.frame, 8);
        bool significant = changed >= 16;
        conformance::FrameCompare cmp = conformance::compare_frame(ref->second.view(), p.frame.view(), policy, false,
                                                                   conformance::frame_operations_at(ops, c->frame));
        bool detected = !cmp.matched;
        if (significant) {
          ++t.significant;
          t.detected += detected;
        } else {
          ++t.minor;
          t.minor_detected += detected;
        }
        std::printf("| %s | %s | %llu | %llu | %llu | %s | %s |\n", name.c_str(), kKindName[k],
                    (unsigned long long)c->call, (unsigned long long)c->frame, (unsigned long long)changed,
                    significant ? "yes" : "no", detected ? "yes" : "NO");
        std::fflush(stdout);
      }
    }
  }
  std::printf(
      "\n| kind | picked | not applicable | significant | detected | changed less | of those detected |\n"
      "|---|---|---|---|---|---|---|\n");
  Tally all;
  for (int k = 0; k < kKinds; ++k) {
    const Tally& t = total[k];
    std::printf("| %s | %d | %d | %d | %d | %d | %d |\n", kKindName[k], t.picked, t.not_applied, t.significant,
                t.detected, t.minor, t.minor_detected);
    all.picked += t.picked;
    all.not_applied += t.not_applied;
    all.significant += t.significant;
    all.detected += t.detected;
    all.minor += t.minor;
    all.minor_detected += t.minor_detected;
  }
  std::printf("| all | %d | %d | %d | %d | %d | %d |\n", all.picked, all.not_applied, all.significant, all.detected,
              all.minor, all.minor_detected);
  std::printf("\nperturbation: %d of %d significant perturbations detected (%.1f%%) on %s under the default policy\n",
              all.detected, all.significant, all.significant ? 100.0 * all.detected / all.significant : 0.0,
              backend.c_str());
  return 0;
}
