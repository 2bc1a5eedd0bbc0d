#include "gl_worker.h"

#include <future>

namespace gltape::viewer {

GlWorker::GlWorker() : thread_([this] { loop(); }) {}

GlWorker::~GlWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void GlWorker::run(const std::function<void()>& job) {
  std::promise<void> done;
  std::future<void> finished = done.get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back([&] {
      job();
      done.set_value();
    });
  }
  wake_.notify_one();
  finished.wait();
}

void GlWorker::loop() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    job();
  }
}

}  // namespace gltape::viewer
