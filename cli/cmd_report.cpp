// gltape report merge OUT_DIR JSON...: joins the results.json files of
// sharded `gltape compare --report` runs into one report (their images are
// copied into OUT_DIR). Last line and exit status as for compare.
#include <algorithm>
#include <cinttypes>
#include <filesystem>
#include <map>

#include "cli_parse.h"
#include "gltape/conformance/report.h"

namespace gltape::cli {

namespace {

int merge(const std::string& out_dir, const std::vector<std::string>& inputs, const std::string& junit) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "gltape report merge: cannot create %s: %s\n", out_dir.c_str(), ec.message().c_str());
    return kExitUsage;
  }
  conformance::RunResults merged;
  std::vector<std::string> policies;
  std::map<uint64_t, size_t> seen;  // trace index -> position in merged
  for (const std::string& in : inputs) {
    conformance::RunResults part;
    std::string err;
    if (!conformance::read_results_json(in, &part, &err)) {
      std::fprintf(stderr, "gltape report merge: %s\n", err.c_str());
      return kExitBadTrace;
    }
    if (std::find(policies.begin(), policies.end(), part.policy) == policies.end()) policies.push_back(part.policy);
    fs::path src_dir = fs::path(in).parent_path();
    for (conformance::TraceResult& t : part.traces) {
      for (auto& f : t.frames)
        for (auto& [role, rel] : f.images) {
          // Only our own relative names under img/: a results file cannot make us copy anything else.
          fs::path relp(rel);
          bool safe = rel.rfind("img/", 0) == 0 && rel.find("..") == std::string::npos && !relp.is_absolute();
          if (!safe) {
            rel.clear();
            continue;
          }
          fs::path from = src_dir / relp, to = fs::path(out_dir) / relp;
          if (fs::exists(to, ec) && fs::equivalent(from, to, ec)) continue;
          fs::create_directories(to.parent_path(), ec);
          fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
          if (ec) std::fprintf(stderr, "gltape report merge: warning: %s: %s\n", from.c_str(), ec.message().c_str());
        }
      for (auto& f : t.frames)
        for (auto it = f.images.begin(); it != f.images.end();)
          it = it->second.empty() ? f.images.erase(it) : std::next(it);
      auto dup = seen.find(t.index);
      if (dup != seen.end()) {
        std::fprintf(stderr, "gltape report merge: warning: trace %" PRIu64 " (%s) appears twice; keeping the last\n",
                     t.index, t.path.c_str());
        merged.traces[dup->second] = std::move(t);
      } else {
        seen[t.index] = merged.traces.size();
        merged.traces.push_back(std::move(t));
      }
    }
  }
  std::stable_sort(merged.traces.begin(), merged.traces.end(),
                   [](const auto& x, const auto& y) { return x.index < y.index; });
  for (size_t i = 0; i < policies.size(); ++i) merged.policy += (i ? " | " : "") + policies[i];
  std::string err;
  if (!conformance::write_results_json(out_dir, merged, &err) ||
      !conformance::write_html_report(out_dir, merged, &err) ||
      (!junit.empty() && !conformance::write_junit(junit, merged, &err))) {
    std::fprintf(stderr, "gltape report merge: %s\n", err.c_str());
    return kExitUsage;
  }
  int status = kExitOk;
  for (const auto& t : merged.traces) status = std::max(status, t.exit_status);
  std::printf("%zu traces merged into %s/index.html\n", merged.traces.size(), out_dir.c_str());
  std::printf("frames: %" PRIu64 " matched, %" PRIu64 " differed\n", merged.frames_matched(), merged.frames_differed());
  if (status == kExitOk && merged.frames_differed() > 0) status = kExitDiffer;
  return status;
}

}  // namespace

int cmd_report(int argc, char** argv) {
  CLI::App app{"Work with the results of gltape compare.", argv[0]};
  app.require_subcommand(1);
  CLI::App* m = app.add_subcommand("merge", "join sharded compare results (results.json) into one report");
  std::string out_dir, junit;
  std::vector<std::string> inputs;
  m->add_option("OUT_DIR", out_dir, "folder for the merged report")->required();
  m->add_option("JSON", inputs, "results.json files of the shards")->required();
  m->add_option("--junit", junit, "also write a JUnit XML file");
  if (int rc = parse_or_exit(app, argc, argv); rc >= 0) return rc;
  return merge(out_dir, inputs, junit);
}

}  // namespace gltape::cli
