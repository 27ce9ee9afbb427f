// A fixed pool of std::threads running heavy work (planning) off the engine thread.
//
// Thread-safety contract: post() may be called from any thread. The destructor stops accepting
// work, lets the running tasks finish, drops the queued ones (after calling their `on_drop`), and
// joins every thread. A pool may be shared by several mission runs.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace manobra::mission {

class WorkerPool {
 public:
  struct Task {
    std::function<void()> run;      ///< runs on a worker thread; must not throw
    std::function<void()> on_drop;  ///< called instead when the pool shuts down first; may be empty
  };

  /// `threads` == 0 uses std::thread::hardware_concurrency() (at least 1).
  explicit WorkerPool(unsigned threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void post(Task task);
  unsigned size() const { return static_cast<unsigned>(threads_.size()); }
  /// Tasks queued and not yet started.
  std::size_t queued() const;

 private:
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Task> queue_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace manobra::mission
