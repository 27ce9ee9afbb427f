// The bench report: per problem, box plots of solve time, path length and clearance and the
// success rate per planner (SVG and PNG), and an HTML page showing them with a summary table.
#include <fmt/format.h>

#include <algorithm>
#include <fstream>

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
