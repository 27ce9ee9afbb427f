#include "engine_util.h"

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>

namespace manobra::mission::test {

namespace {

void bump(Context& ctx) {
  const auto n = ctx.variable("n");
  if (n) ctx.set_variable("n", Scalar(std::get<std::int64_t>(*n) + 1));
}

template <class F>
class FnCondition final : public Condition {
 public:
  explicit FnCondition(F f) : f_(f) {}
  bool test(Context& ctx) override { return f_(ctx); }

 private:
  F f_;
};

template <class F>
TransitionEntry transition(std::string name, F f, bool with_execute) {
  TransitionEntry e;
  e.name = std::move(name);
  e.factory = [f] { return std::make_unique<FnCondition<F>>(f); };
  if (with_execute) e.execute = bump;
  return e;
}

class BoomAction final : public Action {
 public:
  explicit BoomAction(bool in_start) : in_start_(in_start) {}
  void start(Context&) override {
    if (in_start_) throw std::runtime_error("boom in start");
  }
  ActionStatus step(Context& ctx) override {
    if (ctx.now() >= 500'000) throw std::runtime_error("boom in step");
    return ActionStatus::Running;
  }
  void halt(Context&) override {}

 private:
  bool in_start_;
};

/// CPU work (no sleep) until `wall` has passed: a planner's load on its core.
std::uint64_t spin_for(std::chrono::milliseconds wall) {
  const auto until = std::chrono::steady_clock::now() + wall;
  std::uint64_t x = 88172645463325252ULL;
  while (std::chrono::steady_clock::now() < until)
    for (int k = 0; k < 1000; ++k) x ^= x << 13, x ^= x >> 7, x ^= x << 17;
  return x;
}

/// Submits JOB seconds of virtual work that really computes for WALL_MS on a worker thread.
class SlowAction final : public Action {
 public:
  void start(Context& ctx) override {
    const auto cost = static_cast<Micros>(ctx.param_number("JOB").value_or(1) * 1e6);
    const auto wall =
        std::chrono::milliseconds(static_cast<int>(ctx.param_number("WALL_MS").value_or(20)));
    auto result = result_;
    const bool fail = ctx.param_number("THROW").value_or(0) != 0;
    job_ = ctx.submit(
        [result, wall, fail] {
          const std::uint64_t x = spin_for(wall);
          if (fail) throw std::runtime_error("planner exploded");
          result->store(x != 0 ? 42 : 41);  // x is never 0: xorshift keeps it so
        },
        cost);
  }
  ActionStatus step(Context& ctx) override {
    if (!job_->ready()) return ActionStatus::Running;
    if (job_->state() == JobState::Failed) {
      ctx.note("job_failed", job_->error());
      return ActionStatus::Failed;
    }
    ctx.note("job_done", "result " + std::to_string(result_->load()));
    return job_->state() == JobState::Done && result_->load() == 42 ? ActionStatus::Succeeded
                                                                    : ActionStatus::Failed;
  }
  void halt(Context&) override { job_->request_stop(); }

 private:
  std::shared_ptr<std::atomic<int>> result_ = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<Job> job_;
};

ParamSpec number(std::string name, std::string def) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = ParamType::Number;
  p.default_value = std::move(def);
  return p;
}

}  // namespace

Registry test_registry() {
  Registry r;
  EXPECT_EQ(register_builtins(r), RegisterStatus::Ok);
  r.add_transition(transition(
      "yes", [](Context&) { return true; }, true));
  r.add_transition(transition(
      "no", [](Context&) { return false; }, true));
  r.add_transition(transition(
      "boom", [](Context&) -> bool { throw std::runtime_error("boom in test"); }, false));
  {
    ActionEntry e;
    e.name = "boom";
    e.factory = [] { return std::make_unique<BoomAction>(false); };
    r.add_action(e);
    e.name = "boom_start";
    e.factory = [] { return std::make_unique<BoomAction>(true); };
    r.add_action(e);
  }
  {
    ActionEntry e;
    e.name = "slow";
    e.params = {number("JOB", "1"), number("WALL_MS", "20"), number("THROW", "0")};
    e.factory = [] { return std::make_unique<SlowAction>(); };
    r.add_action(e);
  }
  return r;
}

std::optional<MissionModel> load(const std::string& text, const Registry& registry) {
  auto loaded = load_mission_text(text, registry);
  if (loaded.status != LoadStatus::Ok) {
    std::string all;
    for (const auto& d : loaded.diagnostics) all += format_diagnostic(d) + "\n";
    ADD_FAILURE() << "mission does not load:\n" << all;
    return std::nullopt;
  }
  return std::move(loaded.mission);
}

Run run_text(const std::string& text, RunOptions options, const Registry* registry) {
  const Registry fallback = registry ? Registry() : test_registry();
  const auto model = load(text, registry ? *registry : fallback);
  Run out;
  if (!model) return out;
  MissionRun run(*model, options);
  RecordingSink recording;
  std::ostringstream jsonl;
  JsonlSink file(jsonl);
  run.add_sink(recording);
  run.add_sink(file);
  out.result = run.run();
  out.events = recording.events();
  out.jsonl = jsonl.str();
  return out;
}

std::vector<Micros> times(const std::vector<Event>& events, std::string_view kind,
                          std::string_view maneuver) {
  std::vector<Micros> out;
  for (const auto& e : events)
    if (e.event == kind && (maneuver.empty() || e.maneuver == maneuver)) out.push_back(e.t);
  return out;
}

std::vector<std::string> lines(const std::vector<Event>& events, Micros from, Micros to) {
  std::vector<std::string> out;
  for (const auto& e : events) {
    if (e.t < from || e.t > to) continue;
    std::string l = e.event;
    for (const auto* f : {&e.maneuver, &e.action, &e.transition, &e.target, &e.status})
      if (!f->empty()) l += " " + *f;
    out.push_back(l);
  }
  return out;
}

}  // namespace manobra::mission::test
