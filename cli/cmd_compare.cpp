// gltape compare FILE...: replay each trace on two backends in lockstep (or
// one backend against the trace's snapshots) and compare every frame.
// Last line: "frames: N matched, M differed". Exit 0 when none differ, 1 when
// some do, 2 for usage errors (and missing files), 3 when a trace could not
// be read or replayed.
#include <unistd.h>

#include <cinttypes>
#include <cstdlib>

#include "cli_parse.h"
#include "range.h"

#if defined(GLTAPE_HAVE_COMPARE)
#include "gltape/conformance/compare.h"
#include "gltape/conformance/report.h"
#include "gltape/conformance/report_images.h"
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

}  // namespace

int cmd_compare(int argc, char** argv) {
  CLI::App app{"Replay traces on two backends in lockstep and compare colour, depth and stencil of every frame.",
               argv[0]};
  std::vector<std::string> files;
  std::string a = "soft", b = "osmesa", tolerance = "default", frames_text, report_dir, junit, shard_text;
  bool snapshots = false, bisect = false, verbose = false;
  int jobs = 1;
  app.add_option("FILE", files, "trace files")->required();
  app.add_option("--a", a, "backend A (soft, osmesa, egl, window)")->capture_default_str();
  app.add_option("--b", b, "backend B")->capture_default_str();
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
  for (const std::string& name : snapshots ? std::vector<std::string>{a} : std::vector<std::string>{a, b}) {
    if (!conformance::backend_available(name, &err)) {
      std::fprintf(stderr, "gltape compare: backend %s: %s\n", name.c_str(), err.c_str());
      return kExitUsage;
    }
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
  run.on_trace = [&](const conformance::TraceResult& t, const std::string& log) {
    std::fwrite(log.data(), 1, log.size(), stdout);
    std::fflush(stdout);
    status = std::max(status, t.exit_status);
  };
  conformance::RunResults results = conformance::run_compare(mine, indices, opt, run);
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
  std::printf("frames: %" PRIu64 " matched, %" PRIu64 " differed\n", results.frames_matched(),
              results.frames_differed());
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
