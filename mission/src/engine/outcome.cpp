// How a run ended, in words: the outcome's name and the failed actions it lists.
#include <string>

#include "manobra/mission/engine.h"

namespace manobra::mission {

std::string_view outcome_name(RunOutcome r) {
  switch (r) {
    case RunOutcome::Completed:
      return "completed";
    case RunOutcome::CompletedWithFailures:
      return "completed with failures";
    case RunOutcome::Aborted:
      return "aborted";
    case RunOutcome::Timeout:
      return "timeout";
    case RunOutcome::Failed:
      return "failed";
  }
  return "failed";
}

std::string failures_text(const RunResult& r) {
  std::string out;
  for (std::size_t i = 0; i < r.failures.size(); ++i) {
    const auto& f = r.failures[i];
    if (i > 0) out += ", ";
    out += f.action + " in " + f.maneuver + " at " + format_seconds(f.t) + " s";
  }
  if (r.failed_actions > r.failures.size())
    out += " and " + std::to_string(r.failed_actions - r.failures.size()) + " more";
  return out;
}

}  // namespace manobra::mission
