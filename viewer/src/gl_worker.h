// One thread that owns every GL context of the viewer: the HTTP server's
// threads hand it jobs and wait for them, so each backend is driven by one
// thread only (replay/include/gltape/backend.h: not thread-safe).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace gltape::viewer {

class GlWorker {
 public:
  GlWorker();
  ~GlWorker();
  GlWorker(const GlWorker&) = delete;
  GlWorker& operator=(const GlWorker&) = delete;
  // Runs job on the worker thread and returns when it is done.
  void run(const std::function<void()>& job);

 private:
  void loop();
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace gltape::viewer
