// libFuzzer target: replay of arbitrary bytes on the soft backend (our whole
// pipeline behind the reader). Every input must end in a replayed trace or a
// one-line error, never a crash, hang or unbounded allocation: the replay's
// limits (drawable size, contexts, output sizes) and softgl's (texel budget,
// objects per kind) hold whatever the trace says. Calls and frames are capped
// so that one input stays fast.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "gltape/backend.h"
#include "gltape/replayer.h"

namespace {
constexpr uint64_t kMaxCalls = 20000;
constexpr int kMaxFrames = 8;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("SOFTGL_THREADS", "1", 0);           // one thread: reproducible, no pool per input
  setenv("SOFTGL_MAX_TEXTURE_MB", "128", 0);  // far below libFuzzer's -rss_limit_mb
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The replayer opens a path: the input goes to an anonymous in-memory file.
  int fd = memfd_create("fuzz-trace", 0);
  if (fd < 0) return 0;
  size_t done = 0;
  while (done < size) {
    ssize_t n = write(fd, data + done, size - done);
    if (n <= 0) break;
    done += size_t(n);
  }
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  std::string err;
  std::unique_ptr<gltape::replay::Backend> backend = gltape::replay::make_backend("soft", &err);
  if (backend) {
    gltape::replay::Replayer r(*backend);
    if (r.open(path, &err)) {
      int frames = 0;
      while (frames < kMaxFrames && r.run_until(gltape::replay::StopAt::FrameEnd, kMaxCalls)) {
        if (r.at_frame_end()) ++frames;
        else break;  // the call cap
      }
    }
  }
  close(fd);
  return 0;
}
