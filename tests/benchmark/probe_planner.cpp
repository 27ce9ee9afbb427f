// A bench planner plugin that looks at the process it solves in: "ThreadProbe" counts the
// threads of its process (/proc/self/task) when it is made and while it solves, and reports
// how many more there were during the solve as a planner-data property (a run property of the
// bench: "solve threads started INTEGER"). It tests its termination condition as planners do,
// and stops when it says so.
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "threads.h"

namespace {

namespace ob = ompl::base;

using manobra::test::thread_count;

class ThreadProbe final : public ob::Planner {
 public:
  explicit ThreadProbe(const ob::SpaceInformationPtr& si)
      : ob::Planner(si, "ThreadProbe"), at_start_(thread_count()) {}
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    for (int i = 0; i < 100 && !ptc(); ++i) during_ = std::max(during_, thread_count());
    return ob::PlannerStatus::TIMEOUT;
  }
  void getPlannerData(ob::PlannerData& data) const override {
    ob::Planner::getPlannerData(data);
    data.properties["solve threads started INTEGER"] = std::to_string(during_ - at_start_);
  }

 private:
  long at_start_;
  long during_ = 0;
};

}  // namespace

extern "C" void manobra_bench_planner(const char* name, const ob::SpaceInformationPtr& si,
                                      ob::PlannerPtr& out) {
  if (std::strcmp(name, "ThreadProbe") == 0) out = std::make_shared<ThreadProbe>(si);
}
