// Charts of the bench report (box plots, bars, lines over time), drawn once with cairo onto any
// surface (SVG or PNG).
// Internal to benchmark/src.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <string>
#include <tl/expected.hpp>
#include <vector>

namespace manobra::benchmark::detail {

/// One planner's line in a Lines chart: at each time, the mean over the runs that have a value
/// by then, and its 95 % confidence band (mean ± 1.96 standard errors), as Planner Arena draws
/// progress properties.
struct Series {
  std::vector<double> t, mean, lo, hi;
};

struct Chart {
  enum class Kind { Box, Bar, Lines };
  Kind kind = Kind::Box;
  std::string title;
  std::string y_label;                      ///< with its unit, e.g. "solve time (s)"
  std::vector<std::string> names;           ///< one per planner (x axis)
  std::vector<std::vector<double>> values;  ///< Box: samples per planner; Bar: one value each
  std::vector<std::string> notes;           ///< under each name, e.g. "n=8"
  double y_max_hint = 0;                    ///< Bar: the axis top (100 for percentages)
  std::vector<Series> series;               ///< Lines: one per name
  std::string x_label;                      ///< Lines: the x axis, e.g. "time (s)"
};

constexpr double kChartWidth = 760;
constexpr double kChartHeight = 440;

/// Draws `chart` into a kChartWidth × kChartHeight area of `cr`.
void draw_chart(cairo_t* cr, const Chart& chart);

/// `stem`.svg and `stem`.png (the PNG at twice the size); error: what failed.
tl::expected<void, std::string> save_chart(const Chart& chart, const std::filesystem::path& stem);

}  // namespace manobra::benchmark::detail
