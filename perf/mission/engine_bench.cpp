// Engine overhead with trivial functions: ns per transition check and per action step, for 1, 100
// and 10 000 parallel sequences. One iteration = one engine step (all sequences).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "manobra/mission/engine.h"
#include "manobra/mission/loader.h"
#include "manobra/mission/registry.h"

namespace {

using namespace manobra::mission;

class Spin final : public Action {
 public:
  void start(Context&) override {}
  ActionStatus step(Context&) override { return ActionStatus::Running; }
  void halt(Context&) override {}
};

class Never final : public Condition {
 public:
  bool test(Context&) override { return false; }
};

Registry bench_registry() {
  Registry r;
  if (register_builtins(r) != RegisterStatus::Ok) std::abort();
  ActionEntry spin;
  spin.name = "spin";
  spin.factory = [] { return std::make_unique<Spin>(); };
  r.add_action(spin);
  TransitionEntry never;
  never.name = "never";
  never.factory = [] { return std::make_unique<Never>(); };
  r.add_transition(never);
  return r;
}

/// `sequences` parallel sequences, each one maneuver with `actions` spin actions and
/// `transitions` never-true transitions checked at every step.
std::string mission(int sequences, int actions, int transitions) {
  std::string s;
  for (int i = 0; i < sequences; ++i) {
    const std::string m = "m" + std::to_string(i);
    s += "<MSEQ=\"s" + std::to_string(i) + "\"><MMAN=\"" + m + "\">";
    for (int a = 0; a < actions; ++a) s += "<MAC=\"spin\"></MAC>";
    for (int t = 0; t < transitions; ++t) s += "<TTRANS=\"never\" JPM=\"" + m + "\">";
    s += "</MMAN></MSEQ>\n";
  }
  return s;
}

void run_steps(benchmark::State& state, int actions, int transitions) {
  const int sequences = static_cast<int>(state.range(0));
  const Registry registry = bench_registry();
  auto loaded = load_mission_text(mission(sequences, actions, transitions), registry);
  if (loaded.status != LoadStatus::Ok) {
    state.SkipWithError("mission does not load");
    return;
  }
  MissionRun run(*loaded.mission, {.step = 10'000});
  run.start();
  for (auto _ : state) benchmark::DoNotOptimize(run.step_once());
  const auto r = run.result();
  // CPU time per check or step (shown with an SI prefix: "6.1n" is 6.1 ns).
  state.counters["per_call"] = benchmark::Counter(
      static_cast<double>(sequences) * (actions + transitions),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["checks"] = static_cast<double>(r.transition_checks);
  state.counters["steps"] = static_cast<double>(r.action_steps);
}

// 4 transitions per maneuver, no action: every call is a transition check.
void BM_TransitionCheck(benchmark::State& state) {
  run_steps(state, 0, 4);
}
// 4 actions per maneuver, no transition: every call is an action step.
void BM_ActionStep(benchmark::State& state) {
  run_steps(state, 4, 0);
}
// 1 action and 1 transition per maneuver: the mix of a typical step.
void BM_Mixed(benchmark::State& state) {
  run_steps(state, 1, 1);
}

BENCHMARK(BM_TransitionCheck)->Arg(1)->Arg(100)->Arg(10'000);
BENCHMARK(BM_ActionStep)->Arg(1)->Arg(100)->Arg(10'000);
BENCHMARK(BM_Mixed)->Arg(1)->Arg(100)->Arg(10'000);

}  // namespace

BENCHMARK_MAIN();
