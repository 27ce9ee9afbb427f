// Guarded calls: a call thread per guard, abandoned (detached, never joined) when a call overruns.
#include "guard.h"

#include <thread>
#include <utility>
#include <vector>

#include "run_impl.h"

namespace manobra::mission::detail {

namespace {

using SteadyClock = std::chrono::steady_clock;

/// The Context handed to a guarded call: forwards to the run's while open; once closed (its
/// call was abandoned) it answers neutrally and touches nothing of the run.
class ClosableContext final : public Context {
 public:
  explicit ClosableContext(RunContext& inner) : inner_(inner) {}
  /// Waits for a forwarded call in progress, then refuses every later one.
  void close() {
    std::lock_guard lock(mutex_);
    open_ = false;
  }

  Micros now() const override {
    return via(Micros{0}, [&] { return inner_.now(); });
  }
  Micros time_in_maneuver() const override {
    return via(Micros{0}, [&] { return inner_.time_in_maneuver(); });
  }
  Micros step_period() const override {
    return via(Micros{1}, [&] { return inner_.step_period(); });
  }
  std::uint64_t seed() const override {
    return via(std::uint64_t{0}, [&] { return inner_.seed(); });
  }
  std::string_view maneuver_path() const override {
    return via(std::string_view(), [&] { return inner_.maneuver_path(); });
  }
  bool has_param(std::string_view name) const override {
    return via(false, [&] { return inner_.has_param(name); });
  }
  std::optional<std::string> param_text(std::string_view name) const override {
    return via(std::optional<std::string>(), [&] { return inner_.param_text(name); });
  }
  std::optional<double> param_number(std::string_view name) const override {
    return via(std::optional<double>(), [&] { return inner_.param_number(name); });
  }
  std::optional<Scalar> variable(std::string_view name) const override {
    return via(std::optional<Scalar>(), [&] { return inner_.variable(name); });
  }
  std::optional<VarType> variable_type(std::string_view name) const override {
    return via(std::optional<VarType>(), [&] { return inner_.variable_type(name); });
  }
  SetStatus set_variable(std::string_view name, const Scalar& value) override {
    return via(SetStatus::UnknownVariable, [&] { return inner_.set_variable(name, value); });
  }
  std::optional<ActionStatus> action_status(std::string_view action) const override {
    return via(std::optional<ActionStatus>(), [&] { return inner_.action_status(action); });
  }
  bool all_actions_finished() const override {
    return via(false, [&] { return inner_.all_actions_finished(); });
  }
  bool any_action_failed() const override {
    return via(false, [&] { return inner_.any_action_failed(); });
  }
  bool sub_maneuvers_ended() const override {
    return via(false, [&] { return inner_.sub_maneuvers_ended(); });
  }
  void note(std::string_view event, std::string_view message) override {
    via(0, [&] {
      inner_.note(event, message);
      return 0;
    });
  }
  void emit(std::string_view event, std::string_view message,
            std::vector<EventField> fields) override {
    via(0, [&] {
      inner_.emit(event, message, std::move(fields));
      return 0;
    });
  }
  std::shared_ptr<Job> submit(std::function<void()> work, Micros cost_hint) override {
    return via(refused(), [&] { return inner_.submit(std::move(work), cost_hint); });
  }
  std::shared_ptr<Job> submit_stoppable(std::function<void(std::stop_token)> work,
                                        Micros cost_hint) override {
    return via(refused(), [&] { return inner_.submit_stoppable(std::move(work), cost_hint); });
  }

 protected:
  void* service_by_name(std::string_view name) const override {
    return via(static_cast<void*>(nullptr), [&] { return inner_.find_service(name); });
  }

 private:
  template <class R, class F>
  R via(R closed, F&& forward) const {
    std::lock_guard lock(mutex_);
    if (!open_) return closed;
    return forward();
  }
  static std::shared_ptr<Job> refused() {
    auto job = std::make_shared<JobImpl>(0);
    job->finish(true, "the call that submitted this job was abandoned");
    job->publish(true);
    return job;
  }

  RunContext& inner_;
  mutable std::mutex mutex_;
  bool open_ = true;
};

}  // namespace

struct GuardShared {
  std::mutex mutex;
  std::condition_variable done;  ///< the engine waits here for its call
  bool stopping = false;
  SteadyClock::time_point stop_at;
  std::atomic<std::uint64_t> abandoned_running{0};
};

struct CallThread {
  CallThread(RunContext& run, std::shared_ptr<GuardShared> s) : ctx(run), shared(std::move(s)) {}
  ClosableContext ctx;
  std::shared_ptr<GuardShared> shared;
  // Under shared->mutex:
  std::condition_variable wake;
  CallTask task;
  bool has_task = false;
  bool quit = false;
  bool done = false;
  bool abandoned = false;
  CallResult result;
  std::thread thread;  ///< joined when idle at the guard's end, detached when abandoned
};

namespace {

void serve(std::shared_ptr<CallThread> self) {
  GuardShared& s = *self->shared;
  std::unique_lock lock(s.mutex);
  for (;;) {
    self->wake.wait(lock, [&] { return self->has_task || self->quit; });
    if (!self->has_task) return;
    CallTask task = std::move(self->task);
    self->has_task = false;
    lock.unlock();
    CallResult r;
    try {
      r.value = task(self->ctx);
    } catch (...) {
      r.status = CallStatus::Threw;
      r.error = current_exception_message();
    }
    lock.lock();
    if (self->abandoned) {
      s.abandoned_running.fetch_sub(1);
      lock.unlock();
      CallGuard::keep(std::make_shared<CallTask>(std::move(task)));
      return;
    }
    self->result = std::move(r);
    self->done = true;
    s.done.notify_all();
  }
}

}  // namespace

CallGuard::CallGuard(RunContext& ctx, Micros limit, Micros grace)
    : ctx_(ctx), limit_(limit), grace_(grace), shared_(std::make_shared<GuardShared>()) {}

CallGuard::~CallGuard() {
  if (!thread_) return;
  {
    std::lock_guard lock(shared_->mutex);
    thread_->quit = true;
  }
  thread_->wake.notify_all();
  thread_->thread.join();
}

void CallGuard::keep(std::shared_ptr<void> what) {
  // Reachable from static storage for the whole process: never destroyed, never a leak.
  static auto* mutex = new std::mutex;
  static auto* kept = new std::vector<std::shared_ptr<void>>;
  std::lock_guard lock(*mutex);
  kept->push_back(std::move(what));
}

void CallGuard::interrupt() {
  {
    std::lock_guard lock(shared_->mutex);
    if (!shared_->stopping) {
      shared_->stopping = true;
      shared_->stop_at = SteadyClock::now();
    }
  }
  shared_->done.notify_all();
}

std::uint64_t CallGuard::running() const {
  return shared_->abandoned_running.load();
}

CallResult CallGuard::call(CallTask task) {
  if (!thread_) {
    thread_ = std::make_shared<CallThread>(ctx_, shared_);
    thread_->thread = std::thread(serve, thread_);
  }
  GuardShared& s = *shared_;
  CallThread& t = *thread_;
  std::unique_lock lock(s.mutex);
  t.task = std::move(task);
  t.has_task = true;
  t.done = false;
  t.wake.notify_all();
  const auto start = SteadyClock::now();
  const auto deadline = start + std::chrono::microseconds(limit_);
  while (!t.done) {
    auto until = deadline;
    bool stopped = false;
    if (s.stopping) {
      const auto grace = std::max(s.stop_at, start) + std::chrono::microseconds(grace_);
      if (grace < until) {
        until = grace;
        stopped = true;
      }
    }
    if (SteadyClock::now() >= until) {
      t.abandoned = true;
      s.abandoned_running.fetch_add(1);
      std::shared_ptr<CallThread> left = std::move(thread_);
      lock.unlock();
      left->ctx.close();
      left->thread.detach();
      CallResult r;
      r.status = stopped ? CallStatus::Stopped : CallStatus::Overran;
      return r;
    }
    s.done.wait_until(lock, until);
  }
  t.done = false;
  return std::move(t.result);
}

}  // namespace manobra::mission::detail
