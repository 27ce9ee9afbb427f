// The .log of a loaded mission: its diagnostics (the seed's codes), then, when it loaded, the
// mission graph's warnings (`warning:` lines). Shared by check and run.
#pragma once

#include <string>
#include <vector>

#include "manobra/mission/analysis.h"
#include "manobra/mission/loader.h"

namespace manobra::cli {

struct MissionLog {
  std::string lines;                       ///< every line, each ending in a newline
  std::vector<mission::Warning> warnings;  ///< empty when the mission did not load
};

MissionLog mission_log(const mission::LoadResult& loaded);

}  // namespace manobra::cli
