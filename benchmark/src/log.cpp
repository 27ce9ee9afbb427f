// OMPL's benchmark log, written by ompl::tools::Benchmark::saveResultsToStream from the runs the
// children recorded.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <sstream>

#include "internal.h"
#include "manobra/support/text.h"

namespace manobra::benchmark {

namespace ot = ompl::tools;

namespace {

/// A Benchmark that holds recorded data instead of running: the children ran the planners.
class Recorded final : public ot::Benchmark {
 public:
  Recorded(ompl::geometric::SimpleSetup& ss, const Experiment& e) : ot::Benchmark(ss, e.name) {
    exp_.maxTime = e.max_time;
    exp_.maxMem = e.max_mem;
    exp_.runCount = e.run_count;
    exp_.startTime = e.start;
    exp_.totalDuration = e.total_duration;
    exp_.setupInfo = e.setup_info;
    exp_.seed = e.seed;
    exp_.host = e.host;
    exp_.cpuInfo = e.cpu_info;
    exp_.parameters = e.parameters;
    for (const PlannerResults& p : e.planners) {
      ot::Benchmark::PlannerExperiment pe;
      pe.name = p.name;
      pe.common = p.common;
      pe.runs = p.runs;
      pe.runsProgressData = detail::progress_of(p);
      if (!pe.runsProgressData.empty())
        for (const auto& [key, _] : pe.runsProgressData.front().front())
          pe.progressPropertyNames.push_back(key);
      exp_.planners.push_back(std::move(pe));
    }
  }
};

}  // namespace

namespace detail {

std::vector<std::vector<Properties>> progress_of(const PlannerResults& p) {
  // OMPL writes progress data only when every run has some, with the names of the first
  // sample: runs without samples (crashed) get one sample at time 0 with nothing known.
  const Properties* names = nullptr;
  for (const auto& samples : p.progress)
    if (!samples.empty()) {
      names = &samples.front();
      break;
    }
  std::vector<std::vector<Properties>> out;
  if (names == nullptr) return out;
  for (const auto& samples : p.progress) {
    if (!samples.empty()) {
      out.push_back(samples);
      continue;
    }
    Properties filler;
    for (const auto& [key, _] : *names) filler[key] = key == "time REAL" ? "0" : "nan";
    out.push_back({filler});
  }
  return out;
}

}  // namespace detail

namespace {
std::string version_number() {
  std::string v = OMPL_VERSION;
  if (v.empty())
    v = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
        std::to_string(OMPL_PATCH_VERSION);
  return v;
}
}  // namespace

std::string ompl_version() {
  return "OMPL " + version_number();
}

std::string ompl_log(const Experiment& e) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
  ompl::geometric::SimpleSetup ss(space);  // the constructor needs one; saving never uses it
  const Recorded recorded(ss, e);
  std::ostringstream out;
  recorded.saveResultsToStream(out);
  std::string text = out.str();
  // Debian's OMPL is built with an empty OMPL_VERSION: complete the first line.
  const std::string empty = "OMPL version \n";
  if (text.rfind(empty, 0) == 0)
    text.replace(0, empty.size(), "OMPL version " + version_number() + "\n");
  return support::escape_non_utf8(text);
}

}  // namespace manobra::benchmark
