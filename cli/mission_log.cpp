#include "mission_log.h"

namespace manobra::cli {

MissionLog mission_log(const mission::LoadResult& loaded) {
  MissionLog log;
  for (const auto& d : loaded.diagnostics) log.lines += mission::format_diagnostic(d) + '\n';
  if (loaded.status == mission::LoadStatus::Ok && loaded.mission) {
    log.warnings = mission::analyse(*loaded.mission).warnings;
    for (const auto& w : log.warnings) log.lines += mission::format_warning(w) + '\n';
  }
  return log;
}

}  // namespace manobra::cli
