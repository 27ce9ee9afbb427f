// Registers an action in code, loads the example plugin, runs a mission using both.
#include <manobra/mission/engine.h>
#include <manobra/mission/loader.h>
#include <manobra/mission/plugin.h>

#include <iostream>
#include <memory>

namespace mm = manobra::mission;

namespace {

class Hello final : public mm::Action {
 public:
  void start(mm::Context& ctx) override { ctx.note("hello", "from outside"); }
  mm::ActionStatus step(mm::Context&) override { return mm::ActionStatus::Succeeded; }
  void halt(mm::Context&) override {}
};

int fail(const std::string& why) {
  std::cerr << "consumer: " << why << '\n';
  return 1;
}

}  // namespace

int main() {
  mm::Registry registry;
  if (mm::register_builtins(registry) != mm::RegisterStatus::Ok) return fail("built-ins");
  mm::ActionEntry hello;
  hello.name = "hello";
  hello.factory = [] { return std::make_unique<Hello>(); };
  if (registry.add_action(hello) != mm::RegisterStatus::Ok) return fail("add_action");
  const auto plugin = mm::load_plugin(EXAMPLE_PLUGIN, registry);
  if (plugin.status != mm::PluginStatus::Ok) return fail(plugin.message);

  const auto loaded = mm::load_mission_text(R"(
    <MMAN="a"> <MAC="hello"></MAC> <MAC="countdown" FROM="2"></MAC>
               <TTRANS="done" JPM="b"> </MMAN>
    <MMAN="b"> <TTRANS="odd_second" EXEC="1" JPM="END" TIME="0.5"> </MMAN>)",
                                            registry);
  if (loaded.status != mm::LoadStatus::Ok) {
    for (const auto& d : loaded.diagnostics) std::cerr << mm::format_diagnostic(d) << '\n';
    return fail("load");
  }
  mm::MissionRun run(*loaded.mission, {.step = 100'000});
  mm::RecordingSink rec;
  run.add_sink(rec);
  const auto result = run.run();
  int hellos = 0, countdowns = 0, ticks = 0;
  for (const auto& e : rec.events()) {
    hellos += e.event == "hello";
    countdowns += e.event == "countdown";
    ticks += e.event == "tick";
  }
  // countdown 2, 1, 0 at 0.1, 0.2, 0.3; b entered at 0.3; odd_second true first at 1.3.
  if (result.outcome != mm::RunOutcome::Completed) return fail("outcome " + result.message);
  if (hellos != 1 || countdowns != 3 || ticks != 1) return fail("unexpected events");
  if (result.mission_time != 1'300'000)
    return fail("ended at " + std::to_string(result.mission_time));
  std::cout << "consumer: ok\n";
  return 0;
}
