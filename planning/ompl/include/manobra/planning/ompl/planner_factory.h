// Creates an OMPL planner by its name. Internal to planning/.
#pragma once

#include <ompl/base/Planner.h>

#include <string_view>

namespace manobra::planning::detail {

/// nullptr when the name is not in planner_catalog().
ompl::base::PlannerPtr make_planner(std::string_view name,
                                    const ompl::base::SpaceInformationPtr& si);

}  // namespace manobra::planning::detail
