// The side-by-side table of missions/bench/checkers.yaml from `manobra bench --db`: for every
// problem run twice (NAME_field and NAME_fcl), per planner, the median solve time (OMPL's wall
// `time`) and the median CPU time of the solving thread of each checker, their ratio, and the
// median ratio over every problem and planner. Markdown on stdout.
//   checkers_table DB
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
  if (argc != 2) {
    std::fprintf(stderr, "usage: checkers_table DB\n");
    return 2;
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(argv[1], &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "%s: %s\n", argv[1], sqlite3_errmsg(db));
    return 1;
  }
  const char* sql =
      "SELECT e.name, p.name, r.time, r.cpu_time, r.solved FROM runs r "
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
    const auto us = experiment.rfind('_');
    if (us == std::string::npos) continue;
    const std::string problem = experiment.substr(0, us), checker = experiment.substr(us + 1);
    if (checker != "field" && checker != "fcl") continue;
    if (std::find(problems.begin(), problems.end(), problem) == problems.end())
      problems.push_back(problem);
    if (std::find(planners.begin(), planners.end(), planner) == planners.end())
      planners.push_back(planner);
    Runs& r = cells[{problem, planner}][checker];
    r.wall.push_back(sqlite3_column_double(st, 2));
    r.cpu.push_back(sqlite3_column_type(st, 3) == SQLITE_NULL ? sqlite3_column_double(st, 2)
                                                              : sqlite3_column_double(st, 3));
    r.solved += sqlite3_column_int(st, 4);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);

  std::printf("| problem |");
  for (const auto& p : planners) std::printf(" %s field / FCL (CPU ms) |", p.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < planners.size(); ++i) std::printf("---|");
  std::printf("\n");
  std::vector<double> cpu_ratios, wall_ratios;
  for (const auto& problem : problems) {
    std::printf("| %s |", problem.c_str());
    for (const auto& planner : planners) {
      const auto it = cells.find({problem, planner});
      if (it == cells.end() || !it->second.count("field") || !it->second.count("fcl")) {
        std::printf(" — |");
        continue;
      }
      const Runs& f = it->second.at("field");
      const Runs& x = it->second.at("fcl");
      const double cf = median(f.cpu), cx = median(x.cpu);
      const double wf = median(f.wall), wx = median(x.wall);
      const double r = cf > 0 ? cx / cf : 0.0;
      cpu_ratios.push_back(r);
      if (wf > 0) wall_ratios.push_back(wx / wf);
      std::printf(" %s / %s (%s)", ms(cf).c_str(), ms(cx).c_str(), ratio(r).c_str());
      if (f.solved != static_cast<int>(f.cpu.size()) || x.solved != static_cast<int>(x.cpu.size()))
        std::printf(" solved %d/%zu, %d/%zu", f.solved, f.cpu.size(), x.solved, x.cpu.size());
      std::printf(" |");
    }
    std::printf("\n");
  }
  std::printf(
      "\nmedian ratio over %zu problem × planner cells: CPU %s, wall %s; range %s – %s\n",
      cpu_ratios.size(), ratio(median(cpu_ratios)).c_str(), ratio(median(wall_ratios)).c_str(),
      cpu_ratios.empty() ? "-"
                         : ratio(*std::min_element(cpu_ratios.begin(), cpu_ratios.end())).c_str(),
      cpu_ratios.empty() ? "-"
                         : ratio(*std::max_element(cpu_ratios.begin(), cpu_ratios.end())).c_str());
  return 0;
}
