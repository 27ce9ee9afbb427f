// Box plots and bar charts with cairo: one drawing, SVG and PNG surfaces.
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

}  // namespace

void draw_chart(cairo_t* cr, const Chart& c) {
  const double w = kChartWidth, h = kChartHeight;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text_at(cr, c.title, w / 2, 14, 0.5, 0, 16, true);

  double top = c.y_max_hint, bottom = 0;
  for (const auto& v : c.values)
    for (const double x : v) {
      top = std::max(top, x);
      bottom = std::min(bottom, x);  // clearances may be negative (a lower bound)
    }
  if (!(top > bottom)) top = bottom + 1;
  const double step = nice_step(top - bottom);
  top = std::ceil(top / step - 1e-9) * step;
  bottom = std::floor(bottom / step + 1e-9) * step;
  const double x0 = kLeft, x1 = w - kRight, y0 = h - kBottom, y1 = kTop;
  const auto ymap = [&](double v) { return y0 - ((v - bottom) / (top - bottom)) * (y0 - y1); };

  // grid, ticks and y axis label
  cairo_set_line_width(cr, 1);
  for (double t = bottom; t <= top + step * 1e-6; t += step) {
    const double y = std::round(ymap(t)) + 0.5;
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text_at(cr, tick_text(std::abs(t) < step * 1e-6 ? 0.0 : t, step), x0 - 8, y, 1, 0.5, 12);
  }
  cairo_save(cr);
  cairo_translate(cr, 22, (y0 + y1) / 2);
  cairo_rotate(cr, -M_PI / 2);
  text_at(cr, c.y_label, 0, 0, 0.5, 0.5, 14);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, x0, y1);
  cairo_line_to(cr, x0, y0);
  cairo_line_to(cr, x1, y0);
  cairo_stroke(cr);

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
