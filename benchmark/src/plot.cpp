// Box plots, bar charts and lines over time with cairo: one drawing, SVG and PNG surfaces.
#include "plot.h"

#include <cairo-svg.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "manobra/support/files.h"

namespace manobra::benchmark::detail {

namespace {

constexpr double kLeft = 90, kRight = 24, kTop = 48, kBottom = 110;

void text_at(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay,
             double size, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_move_to(cr, x - ax * ext.width - ext.x_bearing, y - ay * ext.height - ext.y_bearing);
  cairo_show_text(cr, s.c_str());
}

/// A step of 1, 2 or 5 × 10^k giving about five ticks up to `top`.
double nice_step(double top) {
  const double raw = top / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

std::string tick_text(double v, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  return fmt::format("{:.{}f}", v, decimals);
}

double quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < sorted.size() ? sorted[i] * (1 - f) + sorted[i + 1] * f : sorted[i];
}

/// A value axis from `lo` to `hi` rounded out to ticks of a nice step.
struct Axis {
  double bottom, top, step;
  Axis(double lo, double hi) {
    if (!(hi > lo)) hi = lo + 1;
    step = nice_step(hi - lo);
    top = std::ceil(hi / step - 1e-9) * step;
    bottom = std::floor(lo / step + 1e-9) * step;
  }
};

constexpr double kX0 = kLeft, kX1 = kChartWidth - kRight, kY0 = kChartHeight - kBottom, kY1 = kTop;

/// The background, title, horizontal grid with its ticks, y label and the axes' lines.
void frame(cairo_t* cr, const Chart& c, const Axis& y) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, 0, 0, kChartWidth, kChartHeight);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text_at(cr, c.title, kChartWidth / 2, 14, 0.5, 0, 16, true);
  const auto ymap = [&](double v) {
    return kY0 - ((v - y.bottom) / (y.top - y.bottom)) * (kY0 - kY1);
  };
  cairo_set_line_width(cr, 1);
  for (double t = y.bottom; t <= y.top + y.step * 1e-6; t += y.step) {
    const double py = std::round(ymap(t)) + 0.5;
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, kX0, py);
    cairo_line_to(cr, kX1, py);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text_at(cr, tick_text(std::abs(t) < y.step * 1e-6 ? 0.0 : t, y.step), kX0 - 8, py, 1, 0.5, 12);
  }
  cairo_save(cr);
  cairo_translate(cr, 22, (kY0 + kY1) / 2);
  cairo_rotate(cr, -M_PI / 2);
  text_at(cr, c.y_label, 0, 0, 0.5, 0.5, 14);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, kX0, kY1);
  cairo_line_to(cr, kX0, kY0);
  cairo_line_to(cr, kX1, kY0);
  cairo_stroke(cr);
}

/// A colour per line (Planner Arena's palette order of hues).
void colour(cairo_t* cr, std::size_t i, double alpha) {
  static constexpr double kRgb[][3] = {{0.12, 0.47, 0.71}, {0.85, 0.33, 0.10}, {0.17, 0.63, 0.17},
                                       {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76},
                                       {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13}};
  const auto& c = kRgb[i % (sizeof kRgb / sizeof kRgb[0])];
  cairo_set_source_rgba(cr, c[0], c[1], c[2], alpha);
}

/// Lines over time: each series' mean and its band, a legend at the top right.
void draw_lines(cairo_t* cr, const Chart& c) {
  double lo = 0, hi = 0, t_max = 0;
  bool any = false;
  for (const Series& s : c.series)
    for (std::size_t k = 0; k < s.t.size(); ++k) {
      lo = any ? std::min(lo, s.lo[k]) : s.lo[k];
      hi = any ? std::max(hi, s.hi[k]) : s.hi[k];
      t_max = std::max(t_max, s.t[k]);
      any = true;
    }
  // The axis spans the values (a cost far from 0 would otherwise be a flat line at the top).
  const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(0.5, 0.05 * std::abs(hi));
  const Axis y(lo - pad, hi + pad);
  const Axis x(0, t_max);
  frame(cr, c, y);
  const auto ymap = [&](double v) {
    return kY0 - ((v - y.bottom) / (y.top - y.bottom)) * (kY0 - kY1);
  };
  const auto xmap = [&](double v) { return kX0 + (v / x.top) * (kX1 - kX0); };
  cairo_set_line_width(cr, 1);
  for (double t = 0; t <= x.top + x.step * 1e-6; t += x.step) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, std::round(xmap(t)) + 0.5, kY0);
    cairo_line_to(cr, std::round(xmap(t)) + 0.5, kY0 + 5);
    cairo_stroke(cr);
    text_at(cr, tick_text(t, x.step), xmap(t), kY0 + 8, 0.5, 0, 12);
  }
  text_at(cr, c.x_label, (kX0 + kX1) / 2, kChartHeight - 8, 0.5, 1, 13);
  if (!any) {
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
    text_at(cr, "no data", (kX0 + kX1) / 2, (kY0 + kY1) / 2, 0.5, 0.5, 12);
  }
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const Series& s = c.series[i];
    if (s.t.empty()) continue;
    // the band: along the upper edge and back along the lower one
    for (std::size_t k = 0; k < s.t.size(); ++k) cairo_line_to(cr, xmap(s.t[k]), ymap(s.hi[k]));
    for (std::size_t k = s.t.size(); k-- > 0;) cairo_line_to(cr, xmap(s.t[k]), ymap(s.lo[k]));
    cairo_close_path(cr);
    colour(cr, i, 0.2);
    cairo_fill(cr);
    for (std::size_t k = 0; k < s.t.size(); ++k) cairo_line_to(cr, xmap(s.t[k]), ymap(s.mean[k]));
    colour(cr, i, 1);
    cairo_set_line_width(cr, 2);
    cairo_stroke(cr);
  }
  // the legend under the axis, three names a row
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    const double lx = kX0 + 210 * static_cast<double>(i % 3);
    const double ly = kY0 + 42 + 17 * static_cast<double>(i / 3);
    colour(cr, i, 1);
    cairo_rectangle(cr, lx, ly - 5, 18, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    const std::string note = i < c.notes.size() ? " (" + c.notes[i] + ")" : "";
    text_at(cr, c.names[i] + note, lx + 24, ly, 0, 0.5, 12);
  }
}

}  // namespace

void draw_chart(cairo_t* cr, const Chart& c) {
  if (c.kind == Chart::Kind::Lines) {
    draw_lines(cr, c);
    return;
  }
  double top = c.y_max_hint, bottom = 0;
  for (const auto& v : c.values)
    for (const double x : v) {
      top = std::max(top, x);
      bottom = std::min(bottom, x);  // clearances may be negative (a lower bound)
    }
  const Axis axis(bottom, top);
  frame(cr, c, axis);
  top = axis.top;
  bottom = axis.bottom;
  const double h = kChartHeight;
  const double x0 = kX0, x1 = kX1, y0 = kY0, y1 = kY1;
  const auto ymap = [&](double v) { return y0 - ((v - bottom) / (top - bottom)) * (y0 - y1); };

  const std::size_t n = c.names.size();
  const double slot = n ? (x1 - x0) / static_cast<double>(n) : 1;
  const double half = std::min(slot * 0.3, 40.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double cx = x0 + slot * (static_cast<double>(i) + 0.5);
    std::vector<double> v = i < c.values.size() ? c.values[i] : std::vector<double>{};
    std::sort(v.begin(), v.end());
    cairo_set_line_width(cr, 1.5);
    if (v.empty()) {
      cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
      text_at(cr, "no data", cx, y0 - 12, 0.5, 1, 12);
    } else if (c.kind == Chart::Kind::Bar) {
      cairo_set_source_rgb(cr, 0.27, 0.51, 0.71);
      cairo_rectangle(cr, cx - half, ymap(v[0]), 2 * half, ymap(0) - ymap(v[0]));
      cairo_fill(cr);
      // the value inside the bar's top when it has room, above it otherwise
      const bool inside = ymap(0) - ymap(v[0]) > 24;
      if (inside)
        cairo_set_source_rgb(cr, 1, 1, 1);
      else
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      text_at(cr, fmt::format("{:.0f} %", v[0]), cx, ymap(v[0]) + (inside ? 6 : -4), 0.5,
              inside ? 0 : 1, 12, true);
    } else {
      const double q1 = quantile(v, 0.25), q2 = quantile(v, 0.5), q3 = quantile(v, 0.75);
      const double iqr = q3 - q1;
      double lo = q1, hi = q3;
      for (const double x : v) {
        if (x >= q1 - 1.5 * iqr) lo = std::min(lo, x);
        if (x <= q3 + 1.5 * iqr) hi = std::max(hi, x);
      }
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_move_to(cr, cx, ymap(lo));
      cairo_line_to(cr, cx, ymap(q1));
      cairo_move_to(cr, cx, ymap(q3));
      cairo_line_to(cr, cx, ymap(hi));
      cairo_move_to(cr, cx - half / 2, ymap(lo));
      cairo_line_to(cr, cx + half / 2, ymap(lo));
      cairo_move_to(cr, cx - half / 2, ymap(hi));
      cairo_line_to(cr, cx + half / 2, ymap(hi));
      cairo_stroke(cr);
      cairo_rectangle(cr, cx - half, ymap(q3), 2 * half, std::max(1.0, ymap(q1) - ymap(q3)));
      cairo_set_source_rgb(cr, 0.68, 0.80, 0.91);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.85, 0.33, 0.1);
      cairo_set_line_width(cr, 2.5);
      cairo_move_to(cr, cx - half, ymap(q2));
      cairo_line_to(cr, cx + half, ymap(q2));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_set_line_width(cr, 1);
      for (const double x : v)
        if (x < lo || x > hi) {
          cairo_new_sub_path(cr);
          cairo_arc(cr, cx, ymap(x), 2.5, 0, 2 * M_PI);
          cairo_stroke(cr);
        }
    }
    // planner name (slanted) and note below the axis
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_save(cr);
    cairo_translate(cr, cx, y0 + 10);
    cairo_rotate(cr, -M_PI / 6);
    text_at(cr, c.names[i], 0, 0, 1, 0, 12);
    cairo_restore(cr);
    if (i < c.notes.size()) {
      cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
      text_at(cr, c.notes[i], cx, y1 - 4, 0.5, 1, 10);
    }
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text_at(cr, "planner", (x0 + x1) / 2, h - 8, 0.5, 1, 13);
}

tl::expected<void, std::string> save_chart(const Chart& chart, const std::filesystem::path& stem) {
  const std::string svg = stem.string() + ".svg";
  const std::string png = stem.string() + ".png";
  // Both drawn into temporaries beside the files; each renamed into place once complete.
  auto svg_out = support::AtomicFile::create(svg);
  if (!svg_out) return tl::unexpected(support::format_file_error(svg_out.error()));
  auto png_out = support::AtomicFile::create(png);
  if (!png_out) return tl::unexpected(support::format_file_error(png_out.error()));
  const std::string svg_temp = svg_out->temporary().string();
  cairo_surface_t* s = cairo_svg_surface_create(svg_temp.c_str(), kChartWidth, kChartHeight);
  cairo_t* cr = cairo_create(s);
  draw_chart(cr, chart);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  const auto svg_status = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (svg_status != CAIRO_STATUS_SUCCESS)
    return tl::unexpected(svg + ": " + cairo_status_to_string(svg_status));
  {
    // cairo numbers its surfaces process-wide ("surface76"): one fixed id keeps the file the
    // same for the same data.
    const auto text = support::read_file(svg_temp);
    if (!text) return tl::unexpected(support::format_file_error(text.error()));
    const std::string fixed =
        std::regex_replace(*text, std::regex("id=\"surface[0-9]+\""), "id=\"surface1\"");
    if (auto w = support::write_file_atomic(svg, fixed); !w)
      return tl::unexpected(support::format_file_error(w.error()));
  }
  constexpr double kScale = 2;
  s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(kChartWidth * kScale),
                                 static_cast<int>(kChartHeight * kScale));
  cr = cairo_create(s);
  cairo_scale(cr, kScale, kScale);
  draw_chart(cr, chart);
  cairo_destroy(cr);
  const auto png_status = cairo_surface_write_to_png(s, png_out->temporary().c_str());
  cairo_surface_destroy(s);
  if (png_status != CAIRO_STATUS_SUCCESS)
    return tl::unexpected(png + ": " + cairo_status_to_string(png_status));
  if (auto w = png_out->commit(); !w) return tl::unexpected(support::format_file_error(w.error()));
  return {};
}

}  // namespace manobra::benchmark::detail
