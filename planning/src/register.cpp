// Adds planning's actions and transitions to a registry, in the order of the source lists of
// planning/src/CMakeLists.txt. register_list.inc is generated from those lists: one
// MANOBRA_REGISTER_ACTION(stem) or MANOBRA_REGISTER_TRANSITION(stem) line per file, each file
// defining stem_entry() (actions/registration.h). Nothing here is edited to add an action.
#include "manobra/planning/register.h"

#include <initializer_list>

#include "actions/registration.h"

namespace manobra::planning {

namespace actions {
#define MANOBRA_REGISTER_ACTION(stem) mission::ActionEntry stem##_entry();
#define MANOBRA_REGISTER_TRANSITION(stem)
#include "register_list.inc"
#undef MANOBRA_REGISTER_ACTION
#undef MANOBRA_REGISTER_TRANSITION
}  // namespace actions

namespace transitions {
#define MANOBRA_REGISTER_ACTION(stem)
#define MANOBRA_REGISTER_TRANSITION(stem) mission::TransitionEntry stem##_entry();
#include "register_list.inc"
#undef MANOBRA_REGISTER_ACTION
#undef MANOBRA_REGISTER_TRANSITION
}  // namespace transitions

namespace {

using ActionMaker = mission::ActionEntry (*)();
using TransitionMaker = mission::TransitionEntry (*)();

#define MANOBRA_REGISTER_ACTION(stem) &actions::stem##_entry,
#define MANOBRA_REGISTER_TRANSITION(stem)
constexpr ActionMaker kActions[] = {
#include "register_list.inc"
};
#undef MANOBRA_REGISTER_ACTION
#undef MANOBRA_REGISTER_TRANSITION

#define MANOBRA_REGISTER_ACTION(stem)
#define MANOBRA_REGISTER_TRANSITION(stem) &transitions::stem##_entry,
constexpr TransitionMaker kTransitions[] = {
#include "register_list.inc"
};
#undef MANOBRA_REGISTER_ACTION
#undef MANOBRA_REGISTER_TRANSITION

}  // namespace

mission::RegisterStatus register_planning(mission::Registry& registry) {
  for (ActionMaker make : kActions) {
    if (auto s = registry.add_action(make()); s != mission::RegisterStatus::Ok) return s;
  }
  for (TransitionMaker make : kTransitions) {
    if (auto s = registry.add_transition(make()); s != mission::RegisterStatus::Ok) return s;
  }
  return mission::RegisterStatus::Ok;
}

}  // namespace manobra::planning
