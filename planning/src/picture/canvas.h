// Drawing helpers of the run picture over one cairo context (PNG and SVG surfaces alike).
#pragma once

#include <cairo.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "manobra/planning/picture.h"

namespace manobra::planning::picture {

struct Rgb {
  double r, g, b;
};

/// The colour of the n-th maneuver (a fixed palette, repeating).
Rgb maneuver_colour(std::size_t n);

/// A rectangle on the page and the metres it shows (x right, y up), with separate scales.
struct Panel {
  double left = 0, top = 0, width = 0, height = 0;
  double x0 = 0, y0 = 0;  ///< metres at the panel's bottom-left corner
  double kx = 1, ky = 1;  ///< pixels per metre
  double px(double x) const { return left + (x - x0) * kx; }
  double py(double y) const { return top + height - (y - y0) * ky; }
};

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0);
/// Text with its left edge (align 0), centre (0.5) or right edge (1) at x, baseline at y.
void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0,
          bool bold = false);
/// The projection as grey-blue cells, light low, dark high; empty cells stay as the page.
void raster(cairo_t* cr, const Panel& panel, const Projection& p);
/// Frame, ticks and labels in metres on both axes.
void axes(cairo_t* cr, const Panel& panel, const std::string& xlabel, const std::string& ylabel);
/// A scale bar of a round length above the panel's top-right corner (x scale).
void scale_bar(cairo_t* cr, const Panel& panel);
/// A round step near `span / wanted` (1, 2 or 5 times a power of ten).
double nice_step(double span, double wanted);

void polyline(cairo_t* cr, const Panel& panel, const std::vector<Eigen::Vector2d>& points);
void start_mark(cairo_t* cr, double x, double y);
void end_mark(cairo_t* cr, double x, double y);
void point_mark(cairo_t* cr, double x, double y);
void event_mark(cairo_t* cr, double x, double y);
/// A red cross: a goal the run could not reach.
void failed_mark(cairo_t* cr, double x, double y);

}  // namespace manobra::planning::picture
