// Jobs handed to the worker pool by actions: shared state between the engine and a worker thread.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>

#include "manobra/mission/behaviour.h"

namespace manobra::mission::detail {

/// Worker side (mutex-protected) and engine side (engine thread only) of one job.
class JobImpl final : public Job {
 public:
  explicit JobImpl(Micros visible_at) : visible_at_(visible_at) {}

  bool ready() const override { return visible_; }
  JobState state() const override {
    if (!visible_) return JobState::Pending;
    return failed_ ? JobState::Failed : JobState::Done;
  }
  std::string error() const override { return visible_ ? error_ : std::string(); }
  void request_stop() override { stop_.request_stop(); }

  std::stop_token token() const { return stop_.get_token(); }
  /// Stops this job as soon as `run` is stopped (at once if it already is). Call once.
  void follow(std::stop_token run) { follow_.emplace(std::move(run), Stopper{&stop_}); }
  Micros visible_at() const { return visible_at_; }

  /// Worker thread: the work has ended (`error` empty on success).
  void finish(bool failed, std::string error) {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
      worker_failed_ = failed;
      worker_error_ = std::move(error);
    }
    cv_.notify_all();
  }

  /// Engine thread. Makes the result visible if the work is done (or waits for it when `wait`).
  /// Returns whether it is visible now.
  bool publish(bool wait) {
    if (visible_) return true;
    std::unique_lock lock(mutex_);
    if (wait) cv_.wait(lock, [&] { return done_; });
    if (!done_) return false;
    failed_ = worker_failed_;
    error_ = worker_error_;
    visible_ = true;
    return true;
  }

 private:
  struct Stopper {
    std::stop_source* source;
    void operator()() const { source->request_stop(); }
  };
  std::stop_source stop_;
  std::optional<std::stop_callback<Stopper>> follow_;  ///< after stop_: destroyed before it
  Micros visible_at_ = 0;
  // worker side
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  bool worker_failed_ = false;
  std::string worker_error_;
  // engine side
  bool visible_ = false;
  bool failed_ = false;
  std::string error_;
};

}  // namespace manobra::mission::detail
