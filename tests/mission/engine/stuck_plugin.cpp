// A plugin whose action never returns from step (for `manobra run` tests): blocks in pause()
// with the run's signals blocked, so nothing but the end of the process ends it.
#include <manobra/mission/plugin.h>
#include <unistd.h>

#include <memory>

namespace {

using namespace manobra::mission;

struct Stuck final : Action {
  void start(Context&) override {}
  ActionStatus step(Context&) override {
    for (;;) ::pause();
  }
  void halt(Context&) override {}
};

}  // namespace

MANOBRA_PLUGIN(registry) {
  ActionEntry e;
  e.name = "stuck";
  e.factory = [] { return std::make_unique<Stuck>(); };
  registry.add_action(e);
}
