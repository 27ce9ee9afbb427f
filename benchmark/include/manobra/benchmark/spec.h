// A planner benchmark spec: problems (map, vehicle, start, action + parameters) × planners (with
// OMPL settings) × runs, under a time and memory limit per run. Read from YAML or JSON; every
// error names file:line:column (docs/bench.md).
//
// Thread-safety: plain values; parse_bench_spec/load_bench_spec keep no state.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <utility>
#include <vector>

#include "manobra/support/located.h"
#include "manobra/support/tree.h"

namespace manobra::benchmark {

/// One parameter of the problem's action (as in a mission: X, TARGET, LENGTH …).
struct ActionParam {
  std::string key;
  std::string value;
  support::Mark where;
};

/// How a problem's poses and motions are checked (`checker:` in a spec).
enum class Checker {
  Field,    ///< `field`: distance field, exact voxel test, FCL for what is left; clearance balls
  Fcl,      ///< `fcl`: FCL for every pose; every motion sampled with it every quarter voxel
  OmplFcl,  ///< `ompl-fcl`: FCL for every pose; OMPL's DiscreteMotionValidator every half voxel
};

/// The spec's word for a checker: field, fcl, ompl-fcl.
std::string_view to_string(Checker checker);

struct Problem {
  std::string name;                   ///< unique in the spec; [A-Za-z0-9_.-]+
  std::string map;                    ///< absolute path of the .bt map
  bool if_present = false;            ///< skip the problem (not an error) when the map is missing
  std::string vehicle{"multirotor"};  ///< a kind or an absolute path of a vehicle file
  std::string start;                  ///< "x,y,z[,yaw°]" or a named point of the map's sidecar
  std::string action{"goto"};         ///< goto, straight, curve or tunnel
  std::vector<ActionParam> params;
  Checker checker = Checker::Field;
  support::Mark where, map_where, start_where;
};

/// One OMPL planner setting (ompl::base::ParamSet name and value).
struct Setting {
  std::string key;
  std::string value;
  support::Mark where;
};

struct PlannerConfig {
  std::string planner;  ///< a planner_catalog() name or one a plugin provides
  std::string name;     ///< how it is reported ("geometric_" + name in the OMPL log)
  std::vector<Setting> settings;
  support::Mark where;
};

struct Spec {
  std::string file;  ///< as given
  std::string name;  ///< experiment name prefix (default: the file's stem)
  std::vector<Problem> problems;
  std::vector<PlannerConfig> planners;
  std::vector<std::string> plugins;  ///< absolute paths of planner plugins
  unsigned runs = 10;
  double time_limit = 1.0;           ///< s per run (OMPL's maxTime)
  double memory_limit_mib = 1024.0;  ///< per run (OMPL's maxMem; the child's address space too)
  std::uint64_t max_checks = 0;      ///< work budget per run; 0: time_limit × 100 000
  std::uint64_t max_iterations = 0;  ///< 0: time_limit × 5 000
  std::uint32_t seed = 1;
  bool simplify = true;
};

using SpecResult = tl::expected<Spec, support::LocatedErrors>;

/// Parses `text` as the spec `file`; relative paths resolve against `base_dir`.
SpecResult parse_bench_spec(std::string_view text, const std::string& file,
                            const std::filesystem::path& base_dir);
/// Reads and parses a spec file; relative paths resolve against its directory.
SpecResult load_bench_spec(const std::filesystem::path& file);

/// The actions a problem may name and the parameters each takes.
std::vector<std::pair<std::string, std::vector<std::string>>> bench_actions();

/// The name a problem's runs are seeded from: its name without a trailing `_field`, `_fcl` or
/// `_ompl_fcl` that names its own checker, so that twins differing only in checker get the same
/// seeds.
std::string seed_name(const Problem& problem);

/// The seed of one run: a hash of the spec's seed, the problem's seed_name(), the planner and
/// the run index (never 0), so that a run's result does not depend on which other runs the spec
/// lists.
std::uint32_t run_seed(std::uint32_t seed, std::string_view problem, std::string_view planner,
                       unsigned run);

}  // namespace manobra::benchmark
