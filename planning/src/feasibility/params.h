// An action's parameters as written in the mission, for the feasibility check: literal values
// only (a `$var` is the run's: its value is not known before the run).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "manobra/mission/model.h"

namespace manobra::planning::feasibility {

class Params {
 public:
  Params(const mission::MissionModel& model, const mission::ActionNode& action)
      : model_(model), action_(action) {}

  /// Given in the file (not only the schema's default).
  bool written(std::string_view name) const;
  /// Given as `$var`.
  bool dynamic(std::string_view name) const;
  /// The literal text (the default when not written); nullopt when absent or a `$var`.
  std::optional<std::string_view> text(std::string_view name) const;
  /// The literal as a finite number; nullopt when absent, a `$var` or not a number.
  std::optional<double> number(std::string_view name) const;

 private:
  const mission::ParamBinding* find(std::string_view name) const;
  const mission::MissionModel& model_;
  const mission::ActionNode& action_;
};

}  // namespace manobra::planning::feasibility
