// Actions that misbehave on purpose (for batch tests): crash, hang, run out of memory, and
// report planning-like trace events (clearance, collision) without a world.
#include <manobra/mission/plugin.h>
#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <memory>
#include <vector>

namespace {

using namespace manobra::mission;

struct Crash final : Action {
  void start(Context&) override {}
  ActionStatus step(Context&) override {
    // Die of the signal as an uninstrumented plugin would: under AddressSanitizer its own
    // handler would otherwise report the fault and exit 1.
    ::signal(SIGSEGV, SIG_DFL);
    ::raise(SIGSEGV);
    return ActionStatus::Failed;
  }
  void halt(Context&) override {}
};

// Never returns from step. Without a call limit (simulated runs by default) SIGTERM cannot stop
// the run, only SIGKILL ends it; with --call-limit the engine abandons the step and goes on.
struct Hang final : Action {
  void start(Context&) override {}
  ActionStatus step(Context&) override {
    for (;;) ::pause();
  }
  void halt(Context&) override {}
};

// Allocates memory and uses it until it runs out, where nothing can catch it.
void exhaust() noexcept {
  std::vector<std::unique_ptr<char[]>> blocks;
  for (int i = 0; i < 1024; ++i) {  // 64 GiB at most
    blocks.emplace_back(new char[64 << 20]);
    std::memset(blocks.back().get(), i, 64 << 20);
  }
}
struct Hog final : Action {
  void start(Context&) override {}
  ActionStatus step(Context&) override {
    exhaust();
    return ActionStatus::Failed;
  }
  void halt(Context&) override {}
};

// A `plan` event with min_clearance = CLEARANCE + 0.1 × (seed mod 10), as planning reports it.
struct Report final : Action {
  void start(Context& ctx) override {
    const double base = ctx.param_number("CLEARANCE").value_or(0);
    ctx.emit(
        "plan", "",
        {{"min_clearance", base + 0.1 * static_cast<double>(ctx.seed() % 10)}, {"length", 12.5}});
  }
  ActionStatus step(Context&) override { return ActionStatus::Succeeded; }
  void halt(Context&) override {}
};

struct Collide final : Action {
  void start(Context& ctx) override { ctx.note("collision", "hit a box"); }
  ActionStatus step(Context&) override { return ActionStatus::Succeeded; }
  void halt(Context&) override {}
};

template <typename T>
ActionEntry entry(const char* name) {
  ActionEntry e;
  e.name = name;
  e.factory = [] { return std::make_unique<T>(); };
  return e;
}

}  // namespace

MANOBRA_PLUGIN(registry) {
  registry.add_action(entry<Crash>("crash"));
  registry.add_action(entry<Hang>("hang"));
  registry.add_action(entry<Hog>("hog"));
  auto report = entry<Report>("report");
  ParamSpec clearance;
  clearance.name = "CLEARANCE";
  clearance.type = ParamType::Number;
  report.params.push_back(clearance);
  registry.add_action(report);
  registry.add_action(entry<Collide>("collide"));
}
