// The bench report: per problem, box plots of solve time, path length and clearance, the
// success rate per planner, and the optimising planners' best cost over time (OMPL's progress
// properties, as Planner Arena plots them), each as SVG and PNG, and an HTML page showing them
// with a summary table.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include "internal.h"
#include "manobra/support/files.h"
#include "manobra/support/text.h"
#include "plot.h"

namespace manobra::benchmark {

namespace fs = std::filesystem;

namespace {

std::optional<double> number(const Properties& run, const std::string& key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty()) return std::nullopt;
  try {
    const double v = std::stod(it->second);
    if (std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// Text for the page: the same escaping as batch's JUnit XML (valid HTML as well).
std::string html_escape(const std::string& s) {
  return support::xml_escape(s);
}

std::string short_name(const std::string& planner) {
  const std::string prefix = "geometric_";
  return planner.rfind(prefix, 0) == 0 ? planner.substr(prefix.size()) : planner;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Column {
  std::string metric, title, label, key;
  bool solved_only;
};

/// The progress property Planner Arena plots for the optimising planners.
constexpr const char* kBestCost = "best cost REAL";
constexpr std::size_t kProgressPoints = 100;

/// Whether any run of the planner reported a value of `key` among its progress properties.
bool has_progress(const PlannerResults& p, const std::string& key) {
  for (const auto& samples : p.progress)
    for (const Properties& s : samples)
      if (number(s, key)) return true;
  return false;
}

bool has_progress(const Experiment& e, const std::string& key) {
  return std::any_of(e.planners.begin(), e.planners.end(),
                     [&](const PlannerResults& p) { return has_progress(p, key); });
}

/// One planner's progress in `key` over [0, t_max]: at each of kProgressPoints times, the mean
/// and 95 % confidence band over the runs that have a value by then (each run's latest sample
/// at or before the time, as Planner Arena interpolates). Times with no run are left out.
detail::Series progress_series(const PlannerResults& p, const std::string& key, double t_max) {
  detail::Series out;
  for (std::size_t i = 0; i <= kProgressPoints; ++i) {
    const double t = t_max * static_cast<double>(i) / static_cast<double>(kProgressPoints);
    double sum = 0, sq = 0;
    std::size_t n = 0;
    for (const auto& samples : p.progress) {
      std::optional<double> latest;
      for (const Properties& s : samples) {
        const auto at = number(s, "time REAL");
        if (!at || *at > t) continue;
        if (const auto v = number(s, key)) latest = *v;
      }
      if (!latest) continue;
      sum += *latest;
      sq += *latest * *latest;
      ++n;
    }
    if (n == 0) continue;
    const double mean = sum / static_cast<double>(n);
    const double var = n > 1 ? std::max(0.0, (sq - sum * mean) / static_cast<double>(n - 1)) : 0.0;
    const double half = 1.96 * std::sqrt(var / static_cast<double>(n));
    out.t.push_back(t);
    out.mean.push_back(mean);
    out.lo.push_back(mean - half);
    out.hi.push_back(mean + half);
  }
  return out;
}

/// The best cost over time of every planner that reports it (the others are left out).
detail::Chart progress_chart(const Experiment& e) {
  detail::Chart chart;
  chart.kind = detail::Chart::Kind::Lines;
  chart.title = e.problem + ": best cost over time (mean, 95 % confidence)";
  chart.y_label = "best cost";
  chart.x_label = "time (s)";
  double t_max = 0;
  for (const PlannerResults& p : e.planners)
    for (const auto& samples : p.progress)
      for (const Properties& s : samples)
        t_max = std::max(t_max, number(s, "time REAL").value_or(0));
  for (const PlannerResults& p : e.planners) {
    if (!has_progress(p, kBestCost)) continue;
    chart.names.push_back(short_name(p.name));
    chart.notes.push_back(fmt::format("n={}", p.runs.size()));
    chart.series.push_back(progress_series(p, kBestCost, t_max));
  }
  return chart;
}

}  // namespace

tl::expected<std::vector<fs::path>, std::string> write_report(
    const std::vector<Experiment>& experiments, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return tl::unexpected("cannot create " + dir.string() + ": " + ec.message());
  std::vector<fs::path> files;
  const std::vector<Column> columns{{"time", "solve time", "solve time (s)", "time REAL", false},
                                    {"length", "path length (solved runs)", "path length (m)",
                                     "simplified solution length REAL", true},
                                    {"clearance", "minimum clearance along the path (solved runs)",
                                     "min clearance (m)", "min clearance REAL", true}};
  std::string html = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>manobra bench report</title>
<style>body{font-family:sans-serif;margin:2em;max-width:1600px}table{border-collapse:collapse}
td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}
td:first-child{text-align:left}img{width:760px;margin:4px;border:1px solid #ddd}</style>
</head><body><h1>manobra bench report</h1>
)";
  for (const Experiment& e : experiments) {
    std::vector<std::string> names, notes;
    std::vector<double> success;
    std::string rows;
    std::vector<std::vector<std::vector<double>>> samples(columns.size());
    for (const PlannerResults& p : e.planners) {
      names.push_back(short_name(p.name));
      std::size_t solved = 0, crashed = 0;
      for (std::size_t k = 0; k < columns.size(); ++k) samples[k].emplace_back();
      for (const Properties& run : p.runs) {
        const bool ok = number(run, "solved BOOLEAN").value_or(0) == 1;
        solved += ok;
        crashed += run.count("crash STRING");
        for (std::size_t k = 0; k < columns.size(); ++k)
          if (!columns[k].solved_only || ok)
            if (auto v = k == 1 && !run.count(columns[k].key)
                             ? number(run, "solution length REAL")  // not simplified
                             : number(run, columns[k].key))
              samples[k].back().push_back(*v);
      }
      const double rate =
          p.runs.empty() ? 0
                         : 100.0 * static_cast<double>(solved) / static_cast<double>(p.runs.size());
      success.push_back(rate);
      notes.push_back(fmt::format("n={}", p.runs.size()));
      rows += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.0f} %</td><td>{}</td><td>{:.4f}</td>"
          "<td>{:.2f}</td><td>{:.3f}</td></tr>\n",
          html_escape(names.back()), p.runs.size(), solved, rate, crashed,
          median(samples[0].back()), median(samples[1].back()), median(samples[2].back()));
    }
    const std::string stem = e.problem.empty() ? e.name : e.problem;
    std::string images;
    for (std::size_t k = 0; k <= columns.size(); ++k) {
      detail::Chart chart;
      chart.names = names;
      chart.notes = notes;
      std::string metric;
      if (k < columns.size()) {
        metric = columns[k].metric;
        chart.title = e.problem + ": " + columns[k].title;
        chart.y_label = columns[k].label;
        chart.values = samples[k];
      } else {
        metric = "success";
        chart.kind = detail::Chart::Kind::Bar;
        chart.title = e.problem + ": success rate";
        chart.y_label = "solved runs (%)";
        chart.y_max_hint = 100;
        for (const double r : success) chart.values.push_back({r});
      }
      const fs::path base = dir / (stem + "." + metric);
      if (auto s = detail::save_chart(chart, base); !s) return tl::unexpected(s.error());
      files.push_back(base.string() + ".svg");
      files.push_back(base.string() + ".png");
      const std::string file = stem + "." + metric;
      images += fmt::format("<a href=\"{0}.png\"><img src=\"{0}.svg\" alt=\"{1}\"></a>\n",
                            html_escape(file), html_escape(chart.title));
    }
    if (has_progress(e, kBestCost)) {
      const detail::Chart chart = progress_chart(e);
      const std::string file = stem + ".progress";
      if (auto s = detail::save_chart(chart, dir / file); !s) return tl::unexpected(s.error());
      files.push_back((dir / file).string() + ".svg");
      files.push_back((dir / file).string() + ".png");
      images += fmt::format("<a href=\"{0}.png\"><img src=\"{0}.svg\" alt=\"{1}\"></a>\n",
                            html_escape(file), html_escape(chart.title));
    }
    const auto param = [&](const char* key) {
      const auto it = e.parameters.find(key);
      return it == e.parameters.end() ? std::string() : it->second;
    };
    html += fmt::format(
        "<h2>{}</h2>\n<p>map {}, vehicle {}, action {}; {} run(s) per planner, time limit {:g} s, "
        "memory limit {:g} MiB, seed {}, {:.1f} s in all.</p>\n"
        "<table><tr><th>planner</th><th>runs</th><th>solved</th><th>success</th><th>crashed</th>"
        "<th>median time (s)</th><th>median length (m)</th><th>median clearance (m)</th></tr>\n"
        "{}</table>\n<div>\n{}</div>\n",
        html_escape(e.problem), html_escape(param("map STRING")),
        html_escape(param("vehicle STRING")), html_escape(param("action STRING")), e.run_count,
        e.max_time, e.max_mem, e.seed, e.total_duration, rows, images);
  }
  html += "</body></html>\n";
  const fs::path index = dir / "index.html";
  if (auto w = support::write_file_atomic(index, html); !w)
    return tl::unexpected(support::format_file_error(w.error()));
  files.push_back(index);
  return files;
}

}  // namespace manobra::benchmark
