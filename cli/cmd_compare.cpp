// gltape compare FILE...: replay each trace on two backends in lockstep (or
// one backend against the trace's snapshots) and compare every frame.
// Last line: "frames: N matched, M differed" (with --expect: ", E expected,
// F fixed"). Exit 0 when none differ (or only as expected), 1 when some do,
// 2 for usage errors (missing files, a malformed expectations file), 3 when a
// trace could not be read or replayed.
#include <unistd.h>

#include <cinttypes>
#include <cstdlib>
#include <string>

#include "cli_parse.h"
#include "range.h"

#if defined(GLTAPE_HAVE_COMPARE)
#include "gltape/conformance/compare.h"
#include "gltape/conformance/report.h"
#include "gltape/conformance/report_images.h"
#include "gltape/frames_file.h"
#endif

namespace gltape::cli {

#if defined(GLTAPE_HAVE_COMPARE)

namespace {

// "I/N" with 1 <= I <= N.
bool parse_shard(const std::string& text, uint64_t* index, uint64_t* count) {
  unsigned long long i = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%llu/%llu%c", &i, &n, &tail) != 2) return false;
  if (n == 0 || i == 0 || i > n) return false;
  *index = i;
  *count = n;
  return true;
}

// The log's "  frame N differs: ..." line of each expected frame becomes
// "  frame N expected (REASON): ..."; a fixed frame gets a line of its own.
std::string mark_expectations(const conformance::TraceResult& t, std::string log) {
  for (const conformance::FrameResult& f : t.frames) {
    const std::string frame = "  frame " + std::to_string(f.frame);
    if (f.expected) {
      const std::string differs = frame + " differs: ";
      size_t at = log.rfind("\n" + differs);
      if (at != std::string::npos) {
        log.replace(at + 1, differs.size(), frame + " expected (" + f.expected_reason + "): ");
      } else if (log.compare(0, differs.size(), differs) == 0) {
        log.replace(0, differs.size(), frame + " expected (" + f.expected_reason + "): ");
      } else {
        log += frame + " expected (" + f.expected_reason + ")\n";
      }
    } else if (f.fixed) {
      log += frame + " fixed (remove the line " + f.expected_where + ")\n";
    }
  }
  return log;
}

}  // namespace

int cmd_compare(int argc, char** argv) {
  CLI::App app{"Replay traces on two backends in lockstep and compare colour, depth and stencil of every frame.",
               argv[0]};
  std::vector<std::string> files;
  std::string a = "soft", b = "osmesa", tolerance = "default", frames_text, report_dir, junit, shard_text, expect;
  bool snapshots = false, bisect = false, verbose = false;
  int jobs = 1;
  app.add_option("FILE", files, "trace files")->required();
  app.add_option("--a", a,
                 "backend A: NAME[:OPTION=VALUE,...] (soft, osmesa, egl, window; `gltape replay --list-backends`), "
                 "or frames:FILE, the frames `gltape replay --save-frames FILE` stored")
      ->capture_default_str();
  app.add_option("--b", b, "backend B: NAME[:OPTION=VALUE,...] or frames:FILE, as --a")->capture_default_str();
  app.add_option("--expect", expect,
                 "expected differences: lines TRACE FRAMES REASON (FRAMES: N, A-B or *; # comments); a listed "
                 "difference does not fail, a listed frame that matches is reported fixed");
  app.add_flag("--against-snapshots", snapshots, "compare backend A with the snapshots recorded in the trace");
  app.add_option("--tolerance", tolerance,
                 "exact, default, or key=value,... (color, depth, stencil, deviation, max-deviating, alpha); "
                 "see conformance/POLICIES.md")
      ->capture_default_str();
  app.add_option("--frames", frames_text, "only frames A-B (from 0, inclusive)");
  app.add_flag("--bisect", bisect, "find the first call after which the buffers differ, in the first differing frame");
  app.add_option("--report", report_dir, "write an HTML report (index.html, images, results.json) into DIR");
  app.add_option("--junit", junit, "write a JUnit XML file");
  app.add_option("--shard", shard_text, "compare only the I-th of N slices of the file list (I from 1)");
  app.add_option("--jobs", jobs, "traces compared in parallel (one process each)")->check(CLI::Range(1, 256));
  app.add_flag("-v,--verbose", verbose, "also list frames that match");
  std::string golden;
  bool update_golden = false;
  app.add_option("--golden", golden,
                 "check backend A against the golden hashes in DIR/<trace>.hashes (a changed frame differs)");
  app.add_flag("--update-golden", update_golden, "with --golden: rewrite the hashes, printing the frames that changed");
  if (int rc = parse_or_exit(app, argc, argv); rc >= 0) return rc;

  conformance::CompareOptions opt;
  std::string err;
  if (!conformance::parse_policy(tolerance, &opt.policy, &err)) {
    std::fprintf(stderr, "gltape compare: %s\n", err.c_str());
    return kExitUsage;
  }
  Range frames;
  if (!frames_text.empty() && !parse_range(frames_text, &frames, &err)) {
    std::fprintf(stderr, "gltape compare: %s\n", err.c_str());
    return kExitUsage;
  }
  conformance::Expectations expectations;
  if (!expect.empty() && !conformance::read_expectations(expect, &expectations, &err)) {
    std::fprintf(stderr, "gltape compare: %s\n", err.c_str());
    return kExitUsage;
  }
  uint64_t shard = 1, shards = 1;
  if (!shard_text.empty() && !parse_shard(shard_text, &shard, &shards)) {
    std::fprintf(stderr, "gltape compare: --shard wants I/N with 1 <= I <= N, not '%s'\n", shard_text.c_str());
    return kExitUsage;
  }
  if (snapshots && bisect)
    std::fprintf(stderr, "gltape compare: warning: --bisect needs two backends; ignored with --against-snapshots\n");
  opt.backend_a = a;
  opt.backend_b = b;
  opt.against_snapshots = snapshots;
  opt.first_frame = frames.first;
  opt.last_frame = frames.last;
  opt.bisect = bisect && !snapshots;
  opt.verbose = verbose;
  opt.golden_dir = golden;
  opt.update_golden = update_golden;
  if (update_golden && golden.empty()) {
    std::fprintf(stderr, "gltape compare: --update-golden needs --golden DIR\n");
    return kExitUsage;
  }
  opt.report_dir = report_dir;
  // Test hook (tests/conformance): perturb the compared backend after this call.
  // GLTAPE_TEST_PERTURB=K or K@X,Y (the square's corner; default: centred).
  if (const char* p = std::getenv("GLTAPE_TEST_PERTURB"); p && *p) {
    char* end = nullptr;
    opt.perturb_call = std::strtoull(p, &end, 10);
    if (end && *end == '@') std::sscanf(end + 1, "%d,%d", &opt.perturb_x, &opt.perturb_y);
  }
  const std::vector<std::string> sides = snapshots ? std::vector<std::string>{a} : std::vector<std::string>{a, b};
  std::string stored;  // the first side that is stored frames
  for (const std::string& name : sides) {
    if (name.rfind("frames:", 0) == 0) {
      // Stored frames: the file must be readable now; no backend is made for it.
      frames::FramesReader reader;
      if (!reader.open(name.substr(7), &err)) {
        std::fprintf(stderr, "gltape compare: %s\n", err.c_str());
        return kExitUsage;
      }
      if (stored.empty()) stored = name;
      continue;
    }
    if (!conformance::backend_available(name, &err)) {
      std::fprintf(stderr, "gltape compare: backend %s: %s\n", name.c_str(), err.c_str());
      return kExitUsage;
    }
  }
  if (opt.bisect && !stored.empty()) {
    std::fprintf(stderr,
                 "gltape compare: warning: --bisect needs two live sides (%s is stored frames); comparing without it\n",
                 stored.c_str());
    opt.bisect = false;
  }
  if (!report_dir.empty() && !conformance::make_dirs(report_dir, &err)) {
    std::fprintf(stderr, "gltape compare: %s\n", err.c_str());
    return kExitUsage;
  }

  // Contiguous slices, so the shards' reports keep the file order when merged.
  std::vector<std::string> mine;
  std::vector<uint64_t> indices;
  const uint64_t n = files.size();
  for (uint64_t i = (shard - 1) * n / shards; i < shard * n / shards; ++i) {
    mine.push_back(files[i]);
    indices.push_back(i);
  }

  conformance::RunOptions run;
  run.jobs = jobs;
  run.progress = ::isatty(STDERR_FILENO) && mine.size() > 1;
  int status = kExitOk;
  run.on_trace = [&](const conformance::TraceResult& result, const std::string& log) {
    conformance::TraceResult t = result;
    std::string text = log;
    if (!expect.empty()) {
      conformance::apply_expectations(expectations, &t);
      text = mark_expectations(t, log);
    }
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    status = std::max(status, t.exit_status);
  };
  conformance::RunResults results = conformance::run_compare(mine, indices, opt, run);
  if (!expect.empty())
    for (conformance::TraceResult& t : results.traces) conformance::apply_expectations(expectations, &t);
  if (!report_dir.empty()) {
    if (!conformance::write_results_json(report_dir, results, &err) ||
        !conformance::write_html_report(report_dir, results, &err)) {
      std::fprintf(stderr, "gltape compare: %s\n", err.c_str());
      status = std::max(status, kExitUsage);
    }
  }
  if (!junit.empty() && !conformance::write_junit(junit, results, &err)) {
    std::fprintf(stderr, "gltape compare: %s\n", err.c_str());
    status = std::max(status, kExitUsage);
  }
  if (expect.empty())
    std::printf("frames: %" PRIu64 " matched, %" PRIu64 " differed\n", results.frames_matched(),
                results.frames_differed());
  else
    std::printf("frames: %" PRIu64 " matched, %" PRIu64 " differed, %" PRIu64 " expected, %" PRIu64 " fixed\n",
                results.frames_matched(), results.frames_differed(), results.frames_expected(), results.frames_fixed());
  if (status == kExitOk && results.frames_differed() > 0) status = kExitDiffer;
  return status;
}

#else

int cmd_compare(int, char**) {
  std::fprintf(stderr, "gltape compare: not available in this build (no replay layer)\n");
  return kExitUsage;
}

#endif

}  // namespace gltape::cli
