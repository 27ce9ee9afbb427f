// The side-by-side table of a field-against-baseline bench (missions/bench/checkers.yaml:
// NAME_field and NAME_fcl; missions/bench/baseline.yaml: NAME_field and NAME_ompl_fcl) from
// `manobra bench --db`: per problem and planner, the median solve time (OMPL's wall `time`) and
// the median CPU time of the solving thread of each checker and their ratios; per planner, the
// median over the problems of the wall ratio; the paths that fail the FCL re-check as flown.
// Markdown on stdout.
//   checkers_table DB [BASELINE]       (BASELINE: fcl, the default, or ompl_fcl)
#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Runs {
  std::vector<double> wall, cpu;
  int solved = 0;
  int unverified = 0;  ///< solved runs whose path as flown fails the FCL re-check
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string ms(double seconds) {
  char buf[32];
  const double m = 1e3 * seconds;
  std::snprintf(buf, sizeof buf, m < 10 ? "%.2f" : m < 100 ? "%.1f" : "%.0f", m);
  return buf;
}

std::string ratio(double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, r < 10 ? "%.1f×" : "%.0f×", r);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: checkers_table DB [fcl|ompl_fcl]\n");
    return 2;
  }
  const std::string baseline = argc == 3 ? argv[2] : "fcl";
  if (baseline != "fcl" && baseline != "ompl_fcl") {
    std::fprintf(stderr, "checkers_table: unknown baseline \"%s\" (known: fcl, ompl_fcl)\n",
                 baseline.c_str());
    return 2;
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(argv[1], &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "%s: %s\n", argv[1], sqlite3_errmsg(db));
    return 1;
  }
  const char* sql =
      "SELECT e.name, p.name, r.time, r.cpu_time, r.solved, r.fcl_verified FROM runs r "
      "JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id";
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "%s: %s\n", argv[1], sqlite3_errmsg(db));
    return 1;
  }
  // problem -> planner -> checker -> runs, in the order the spec lists them
  std::vector<std::string> problems, planners;
  std::map<std::pair<std::string, std::string>, std::map<std::string, Runs>> cells;
  while (sqlite3_step(st) == SQLITE_ROW) {
    std::string experiment = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
    std::string planner = reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
    if (planner.rfind("geometric_", 0) == 0) planner = planner.substr(10);
    const auto dot = experiment.rfind('.');
    if (dot != std::string::npos) experiment = experiment.substr(dot + 1);
    std::string checker;
    for (const std::string c : {"_ompl_fcl", "_fcl", "_field"}) {
      if (experiment.size() > c.size() &&
          experiment.compare(experiment.size() - c.size(), c.size(), c) == 0) {
        checker = c.substr(1);
        break;
      }
    }
    if (checker != "field" && checker != baseline) continue;
    const std::string problem = experiment.substr(0, experiment.size() - checker.size() - 1);
    if (std::find(problems.begin(), problems.end(), problem) == problems.end())
      problems.push_back(problem);
    if (std::find(planners.begin(), planners.end(), planner) == planners.end())
      planners.push_back(planner);
    Runs& r = cells[{problem, planner}][checker];
    r.wall.push_back(sqlite3_column_double(st, 2));
    r.cpu.push_back(sqlite3_column_type(st, 3) == SQLITE_NULL ? sqlite3_column_double(st, 2)
                                                              : sqlite3_column_double(st, 3));
    const int solved = sqlite3_column_int(st, 4);
    r.solved += solved;
    if (solved != 0 && sqlite3_column_type(st, 5) != SQLITE_NULL && sqlite3_column_int(st, 5) == 0)
      r.unverified++;
  }
  sqlite3_finalize(st);
  sqlite3_close(db);

  const char* other = baseline == "fcl" ? "FCL" : "OMPL + FCL";
  std::printf("| problem |");
  for (const auto& p : planners)
    std::printf(" %s field / %s, wall ms (ratio); CPU ratio |", p.c_str(), other);
  std::printf("\n|---|");
  for (std::size_t i = 0; i < planners.size(); ++i) std::printf("---|");
  std::printf("\n");
  std::vector<double> cpu_ratios, wall_ratios;
  std::map<std::string, std::vector<double>> planner_wall, planner_cpu;
  int unverified_field = 0, unverified_other = 0;
  for (const auto& problem : problems) {
    std::printf("| %s |", problem.c_str());
    for (const auto& planner : planners) {
      const auto it = cells.find({problem, planner});
      if (it == cells.end() || !it->second.count("field") || !it->second.count(baseline)) {
        std::printf(" — |");
        continue;
      }
      const Runs& f = it->second.at("field");
      const Runs& x = it->second.at(baseline);
      const double cf = median(f.cpu), cx = median(x.cpu);
      const double wf = median(f.wall), wx = median(x.wall);
      const double r = cf > 0 ? cx / cf : 0.0;
      const double w = wf > 0 ? wx / wf : 0.0;
      cpu_ratios.push_back(r);
      wall_ratios.push_back(w);
      planner_wall[planner].push_back(w);
      planner_cpu[planner].push_back(r);
      unverified_field += f.unverified;
      unverified_other += x.unverified;
      std::printf(" %s / %s (%s); %s", ms(wf).c_str(), ms(wx).c_str(), ratio(w).c_str(),
                  ratio(r).c_str());
      if (f.solved != static_cast<int>(f.cpu.size()) || x.solved != static_cast<int>(x.cpu.size()))
        std::printf(" solved %d/%zu, %d/%zu", f.solved, f.cpu.size(), x.solved, x.cpu.size());
      std::printf(" |");
    }
    std::printf("\n");
  }
  const auto range = [](const std::vector<double>& v) {
    if (v.empty()) return std::string("-");
    return ratio(*std::min_element(v.begin(), v.end())) + " – " +
           ratio(*std::max_element(v.begin(), v.end()));
  };
  std::printf("\nmedian ratio over %zu problem × planner cells: wall %s (range %s), CPU %s\n",
              wall_ratios.size(), ratio(median(wall_ratios)).c_str(), range(wall_ratios).c_str(),
              ratio(median(cpu_ratios)).c_str());
  for (const auto& planner : planners) {
    const auto& v = planner_wall[planner];
    const auto& u = planner_cpu[planner];
    const auto at_least_15 = [](const std::vector<double>& x) {
      return std::count_if(x.begin(), x.end(), [](double y) { return y >= 15.0; });
    };
    std::printf(
        "%s over %zu problems: median wall ratio %s (range %s, 15× or more on %td), "
        "CPU %s (range %s, 15× or more on %td)\n",
        planner.c_str(), v.size(), ratio(median(v)).c_str(), range(v).c_str(), at_least_15(v),
        ratio(median(u)).c_str(), range(u).c_str(), at_least_15(u));
  }
  std::printf("solved paths failing the FCL re-check as flown: field %d, %s %d\n", unverified_field,
              other, unverified_other);
  return 0;
}
