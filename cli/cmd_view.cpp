// gltape view FILE: browse a trace in a web browser (viewer/README.md).
#include "cli_parse.h"
#include "gltape/backend.h"
#ifdef GLTAPE_HAVE_VIEWER
#include "gltape/viewer.h"
#endif

namespace gltape::cli {

int cmd_view(int argc, char** argv) {
  CLI::App app{
      "Serve a local web page (127.0.0.1 only, with a random token) to browse a trace: frames, calls, the buffers "
      "and GL state after any call; with --b two backends side by side and their differences.",
      argv[0]};
  std::string path, backend_a = "soft", backend_b;
  int port = 0;
  app.add_option("FILE", path, "trace file")->required();
  app.add_option("--backend", backend_a, "backend replaying the trace: soft, osmesa or egl (NAME[:OPTIONS])");
  app.add_option("--b", backend_b, "a second backend shown side by side, with a difference heatmap");
  app.add_option("--port", port, "port to listen on (default: any free one)")->check(CLI::Range(0, 65535));
  size_t snapshot_mb = 1024;
  app.add_option(
      "--snapshot-mb", snapshot_mb,
      "memory for the soft backend's context snapshots that make seeks fast, in MiB (0: none; default 1024)");
  if (int rc = parse_or_exit(app, argc, argv); rc >= 0) return rc;
  for (const std::string* spec : {&backend_a, &backend_b}) {
    if (spec->empty()) continue;
    replay::BackendSpec parsed;
    std::string err;
    if (!replay::parse_backend_spec(*spec, &parsed, &err)) {
      std::fprintf(stderr, "gltape view: %s\n", err.c_str());
      return kExitUsage;
    }
    if (parsed.name == "window") {
      std::fprintf(stderr, "gltape view: the window backend cannot be viewed (use soft, osmesa or egl)\n");
      return kExitUsage;
    }
  }
#ifdef GLTAPE_HAVE_VIEWER
  viewer::ViewerOptions opt;
  opt.trace = path;
  opt.backend_a = backend_a;
  opt.backend_b = backend_b;
  opt.port = port;
  opt.snapshot_mb = snapshot_mb;
  return viewer::run_viewer(opt);
#else
  std::fprintf(stderr, "gltape view: this gltape was built without cpp-httplib (apt-get install libcpp-httplib-dev)\n");
  return kExitUsage;
#endif
}

}  // namespace gltape::cli
