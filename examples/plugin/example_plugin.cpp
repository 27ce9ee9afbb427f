// An example plugin. In a mission:
//   <MMAN="a"> <MAC="countdown" FROM="3"></MAC>
//              <TTRANS="odd_second" EXEC="1" TIME="1"> <TTRANS="done" JPM="END"> </MMAN>
// `countdown` counts FROM down to 0, one per engine step, tracing each number; it succeeds at 0.
// `odd_second` is true during odd whole seconds of mission time; its execute function traces
// a `tick` event.
#include <manobra/mission/plugin.h>

#include <memory>
#include <string>

namespace {

using namespace manobra::mission;

class Countdown final : public Action {
 public:
  void start(Context& ctx) override {
    left_ = static_cast<long>(ctx.param_number("FROM").value_or(3));
  }
  ActionStatus step(Context& ctx) override {
    ctx.emit("countdown", "", {{"left", static_cast<std::int64_t>(left_)}});
    return left_-- <= 0 ? ActionStatus::Succeeded : ActionStatus::Running;
  }
  void halt(Context& ctx) override { ctx.note("countdown", "halted"); }

 private:
  long left_ = 0;
};

class OddSecond final : public Condition {
 public:
  bool test(Context& ctx) override { return (ctx.now() / kMicrosPerSecond) % 2 == 1; }
};

}  // namespace

MANOBRA_PLUGIN(registry) {
  ActionEntry countdown;
  countdown.name = "countdown";
  countdown.aliases = {"contagem"};
  countdown.description = "counts FROM down to 0, one per step, then succeeds";
  ParamSpec from;
  from.name = "FROM";
  from.type = ParamType::Integer;
  from.default_value = "3";
  from.min = 0;
  from.description = "where to start";
  countdown.params = {from};
  countdown.factory = [] { return std::make_unique<Countdown>(); };
  registry.add_action(std::move(countdown));

  TransitionEntry odd;
  odd.name = "odd_second";
  odd.description = "true during odd whole seconds of mission time; EXEC traces a tick";
  odd.factory = [] { return std::make_unique<OddSecond>(); };
  odd.execute = [](Context& ctx) { ctx.note("tick", "odd second"); };
  registry.add_transition(std::move(odd));
}
