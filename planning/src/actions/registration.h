// How an action or transition of planning registers itself: in its own file, in namespace
// manobra::planning::actions (or ::transitions), it defines its entry
//
//   MANOBRA_PLANNING_ACTION(straight) {         MANOBRA_PLANNING_TRANSITION(near) {
//     mission::ActionEntry e;                      mission::TransitionEntry e;
//     …                                            …
//     return e;                                    return e;
//   }                                            }
//
// where the name is the file's stem (actions/straight.cpp, transitions/near.cpp). The file is
// then added to planning_actions (or planning_transitions) in planning/src/CMakeLists.txt, and
// that is all: CMake writes the list of entries, in that order, to register_list.inc, which
// register.cpp includes to declare and call every entry function. No global registry and no
// static initialiser is involved (an object file of a static library that nothing references
// is left out by the linker, and its static registrar with it): register.cpp calls each entry
// function by name, so each file is linked, and a stem without its entry fails the link.
#pragma once

#include "manobra/mission/registry.h"

/// Defines the entry function of the action `stem` (a declaration of the same name is generated).
#define MANOBRA_PLANNING_ACTION(stem) ::manobra::mission::ActionEntry stem##_entry()
/// Defines the entry function of the transition `stem`.
#define MANOBRA_PLANNING_TRANSITION(stem) ::manobra::mission::TransitionEntry stem##_entry()
