#include "picture/canvas.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "manobra/support/text.h"

namespace manobra::planning::picture {

Rgb maneuver_colour(std::size_t n) {
  static const Rgb palette[] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17},
                                {0.58, 0.40, 0.74}, {1.00, 0.50, 0.05}, {0.55, 0.34, 0.29},
                                {0.89, 0.47, 0.76}, {0.09, 0.75, 0.81}, {0.74, 0.74, 0.13},
                                {0.25, 0.25, 0.25}};
  return palette[n % (sizeof palette / sizeof palette[0])];
}

void set_colour(cairo_t* cr, Rgb c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void text(cairo_t* cr, double x, double y, const std::string& raw, double size, double align,
          bool bold) {
  // cairo takes UTF-8 only (anything else puts the surface in an error state and ends the
  // drawing): other bytes as \xHH, as in every text output.
  const std::string s = support::escape_non_utf8(raw);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);
}

void raster(cairo_t* cr, const Panel& panel, const Projection& p) {
  if (p.width <= 0 || p.height <= 0) return;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, p.width, p.height);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  const Rgb light{0.86, 0.87, 0.84}, dark{0.16, 0.19, 0.27};
  for (int j = 0; j < p.height; ++j) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(p.height - 1 - j) *
                                                            static_cast<std::size_t>(stride));
    for (int i = 0; i < p.width; ++i) {
      const float v = p.at(i, j);
      if (v < 0) {
        row[i] = 0;  // transparent
        continue;
      }
      const auto mix = [v](double a, double b) {
        return static_cast<std::uint32_t>(std::lround(255.0 * (a + (b - a) * v)));
      };
      row[i] = 0xff000000u | (mix(light.r, dark.r) << 16) | (mix(light.g, dark.g) << 8) |
               mix(light.b, dark.b);
    }
  }
  cairo_surface_mark_dirty(img);
  cairo_save(cr);
  cairo_rectangle(cr, panel.left, panel.top, panel.width, panel.height);
  cairo_clip(cr);
  cairo_translate(cr, panel.px(p.x0), panel.py(p.y0 + p.height * p.cell_y));
  cairo_scale(cr, p.cell_x * panel.kx, p.cell_y * panel.ky);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

double nice_step(double span, double wanted) {
  if (!(span > 0) || !(wanted > 0)) return 1.0;
  const double raw = span / wanted;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10.0 * mag;
}

namespace {
std::string metres(double v, double step) {
  return step >= 1.0 ? fmt::format("{:.0f}", v) : fmt::format("{:.1f}", v);
}
}  // namespace

void axes(cairo_t* cr, const Panel& panel, const std::string& xlabel, const std::string& ylabel) {
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, panel.left, panel.top, panel.width, panel.height);
  cairo_stroke(cr);
  const double x1 = panel.x0 + panel.width / panel.kx, y1 = panel.y0 + panel.height / panel.ky;
  const double sx = nice_step(x1 - panel.x0, std::max(2.0, panel.width / 90));
  for (double x = std::ceil(panel.x0 / sx) * sx; x <= x1 + 1e-9; x += sx) {
    const double px = panel.px(x);
    cairo_move_to(cr, px, panel.top + panel.height);
    cairo_line_to(cr, px, panel.top + panel.height + 5);
    cairo_stroke(cr);
    text(cr, px, panel.top + panel.height + 17, metres(x, sx), 11, 0.5);
  }
  const double sy = nice_step(y1 - panel.y0, std::max(2.0, panel.height / 45));
  for (double y = std::ceil(panel.y0 / sy) * sy; y <= y1 + 1e-9; y += sy) {
    const double py = panel.py(y);
    cairo_move_to(cr, panel.left - 5, py);
    cairo_line_to(cr, panel.left, py);
    cairo_stroke(cr);
    text(cr, panel.left - 8, py + 4, metres(y, sy), 11, 1.0);
  }
  text(cr, panel.left + panel.width / 2, panel.top + panel.height + 33, xlabel, 12, 0.5);
  cairo_save(cr);
  cairo_translate(cr, panel.left - 42, panel.top + panel.height / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, ylabel, 12, 0.5);
  cairo_restore(cr);
}

void scale_bar(cairo_t* cr, const Panel& panel) {
  const double metres_wide = panel.width / panel.kx;
  const double len = nice_step(metres_wide, 5.0);
  const double w = len * panel.kx;
  const double x = panel.left + panel.width - w, y = panel.top - 10;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, x, y, w / 2, 5);
  cairo_fill(cr);
  cairo_rectangle(cr, x, y, w, 5);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  text(cr, x + w / 2, y - 5, fmt::format("{:g} m", len), 11, 0.5);
}

void polyline(cairo_t* cr, const Panel& panel, const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) return;
  cairo_move_to(cr, panel.px(points[0].x()), panel.py(points[0].y()));
  for (std::size_t i = 1; i < points.size(); ++i) {
    cairo_line_to(cr, panel.px(points[i].x()), panel.py(points[i].y()));
  }
  cairo_stroke(cr);
}

void start_mark(cairo_t* cr, double x, double y) {
  cairo_arc(cr, x, y, 6, 0, 2 * M_PI);
  cairo_set_source_rgb(cr, 0.1, 0.75, 0.2);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
}

void end_mark(cairo_t* cr, double x, double y) {
  cairo_rectangle(cr, x - 8, y - 8, 16, 16);
  cairo_set_source_rgb(cr, 0.9, 0.1, 0.1);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
}

void point_mark(cairo_t* cr, double x, double y) {
  cairo_move_to(cr, x, y - 5);
  cairo_line_to(cr, x + 5, y);
  cairo_line_to(cr, x, y + 5);
  cairo_line_to(cr, x - 5, y);
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
}

void event_mark(cairo_t* cr, double x, double y) {
  cairo_move_to(cr, x, y - 8);
  cairo_line_to(cr, x + 7, y + 5);
  cairo_line_to(cr, x - 7, y + 5);
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, 1.0, 0.85, 0.1);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
}

void failed_mark(cairo_t* cr, double x, double y) {
  for (const double width : {4.5, 2.5}) {
    cairo_move_to(cr, x - 6, y - 6);
    cairo_line_to(cr, x + 6, y + 6);
    cairo_move_to(cr, x + 6, y - 6);
    cairo_line_to(cr, x - 6, y + 6);
    if (width > 3)
      cairo_set_source_rgb(cr, 1, 1, 1);
    else
      cairo_set_source_rgb(cr, 0.8, 0.0, 0.0);
    cairo_set_line_width(cr, width);
    cairo_stroke(cr);
  }
}

}  // namespace manobra::planning::picture
