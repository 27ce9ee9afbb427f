// write_picture: one drawing over a cairo PNG or SVG surface.
#include <cairo-svg.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "manobra/mission/trace.h"
#include "manobra/support/files.h"
#include "picture/canvas.h"
#include "picture/png.h"

namespace manobra::planning {
namespace {

using picture::Panel;
using picture::Rgb;

constexpr double kPageWidth = 1400, kPlotWidth = 1020, kLeft = 70, kTitle = 56;

struct Layout {
  Panel top, side;
  double height = 0;
  double exaggeration = 1.0;
};

struct Extent {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return (lo.array() > hi.array()).any(); }
};

Extent extent_of(const PictureInput& in) {
  Extent e;
  if (in.map && !in.map->bounds().empty()) {
    e.add(in.map->bounds().min);
    e.add(in.map->bounds().max);
    return e;
  }
  e.add(in.start.position);
  for (const auto* set : {&in.planned, &in.flown}) {
    for (const auto& p : *set) {
      for (const auto& q : p.points) e.add(q);
    }
  }
  e.lo -= Eigen::Vector3d::Constant(1.0);
  e.hi += Eigen::Vector3d::Constant(1.0);
  return e;
}

/// Distance along the spine of its vertices, and of any point (its nearest spine vertex, among
/// those flown by the same maneuver when there are any).
struct Spine {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> s;
  std::vector<const std::string*> maneuver;  ///< of the flown path each vertex came from
  Spine(std::vector<Eigen::Vector3d> p, const std::vector<PicturePath>& flown)
      : points(std::move(p)), s(points.size(), 0.0), maneuver(points.size(), nullptr) {
    for (std::size_t i = 1; i < points.size(); ++i) {
      s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
    }
    std::size_t k = 0;  // the spine is the flown paths' points in order, repeats dropped
    for (const PicturePath& f : flown) {
      for (const auto& q : f.points) {
        while (k + 1 < points.size() && (points[k] - q).norm() > 1e-6) ++k;
        if (k < points.size() && (points[k] - q).norm() <= 1e-6 && maneuver[k] == nullptr) {
          maneuver[k] = &f.maneuver;
        }
      }
    }
  }
  double length() const { return s.empty() ? 0.0 : s.back(); }
  std::size_t nearest(const Eigen::Vector3d& q, const std::string* by = nullptr) const {
    std::size_t best = 0;
    double d = 1e300;
    for (int pass = by != nullptr ? 0 : 1; pass < 2 && d == 1e300; ++pass) {
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (pass == 0 && (maneuver[i] == nullptr || *maneuver[i] != *by)) continue;
        const double di = (points[i] - q).squaredNorm();
        if (di < d) d = di, best = i;
      }
    }
    return best;
  }
};

Layout layout(const Extent& e, const Spine& spine) {
  Layout l;
  const Eigen::Vector3d size = e.hi - e.lo;
  const double k = std::min(kPlotWidth / std::max(size.x(), 1e-3), 760 / std::max(size.y(), 1e-3));
  l.top = Panel{kLeft, kTitle, size.x() * k, size.y() * k, e.lo.x(), e.lo.y(), k, k};
  const double length = std::max(spine.length(), 1.0);
  const double kx = kPlotWidth / length;
  const double height = std::clamp(size.z() * kx, 150.0, 260.0);
  const double kz = height / std::max(size.z(), 1e-3);
  l.exaggeration = kz / kx;
  l.side = Panel{kLeft, l.top.top + l.top.height + 80, kPlotWidth, height, 0.0, e.lo.z(), kx, kz};
  l.height = l.side.top + l.side.height + 60;
  return l;
}

std::string seconds(mission::Micros t) {
  return mission::format_seconds(t) + " s";
}

std::string obstacle_label(const PictureObstacle& o) {
  return o.removed ? fmt::format("{}–{}", seconds(o.added), seconds(*o.removed))
                   : "from " + seconds(o.added);
}

class Drawing {
 public:
  Drawing(cairo_t* cr, const PictureInput& in, const Spine& spine)
      : cr_(cr), in_(in), spine_(spine) {
    for (const auto* set : {&in.flown, &in.planned}) {
      for (const auto& p : *set) colour_index(p.maneuver);
    }
  }

  void draw(const Layout& l) {
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
    cairo_set_source_rgb(cr_, 0, 0, 0);
    picture::text(cr_, kLeft, 30, in_.title, 17, 0, true);
    top(l.top);
    side(l);
    legend();
  }

 private:
  std::size_t colour_index(const std::string& m) {
    const auto it = colours_.find(m);
    if (it != colours_.end()) return it->second;
    order_.push_back(m);
    return colours_[m] = order_.size() - 1;
  }
  Rgb colour(const std::string& m) const { return picture::maneuver_colour(colours_.at(m)); }

  void paths(const Panel& p, bool planned, bool along) {
    if (along && spine_.points.empty()) return;
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    const double dash[] = {7, 5};
    cairo_set_dash(cr_, dash, planned ? 2 : 0, 0);
    cairo_set_line_width(cr_, planned ? 1.6 : 2.8);
    std::size_t cursor = 0;  // flown samples are the spine's vertices, in order
    for (const PicturePath& path : planned ? in_.planned : in_.flown) {
      std::vector<Eigen::Vector2d> pts;
      for (const auto& q : path.points) {
        if (!along) {
          pts.emplace_back(q.x(), q.y());
          continue;
        }
        if (planned) {
          pts.emplace_back(spine_.s[spine_.nearest(q, &path.maneuver)], q.z());
          continue;
        }
        while (cursor + 1 < spine_.points.size() && (spine_.points[cursor] - q).norm() > 1e-6) {
          ++cursor;
        }
        pts.emplace_back(spine_.s[cursor], q.z());
      }
      picture::set_colour(cr_, colour(path.maneuver), planned ? 0.9 : 1.0);
      picture::polyline(cr_, p, pts);
    }
    cairo_set_dash(cr_, dash, 0, 0);
  }

  void obstacles_top(const Panel& p) {
    const Rgb orange{0.95, 0.45, 0.0};
    for (const PictureObstacle& o : in_.obstacles) {
      const auto& c = o.obstacle.center;
      if (o.obstacle.kind == world::Obstacle::Kind::Box) {
        const auto& s = o.obstacle.size;
        cairo_rectangle(cr_, p.px(c.x() - s.x() / 2), p.py(c.y() + s.y() / 2), s.x() * p.kx,
                        s.y() * p.ky);
      } else {
        cairo_arc(cr_, p.px(c.x()), p.py(c.y()), o.obstacle.radius * p.kx, 0, 2 * M_PI);
      }
      picture::set_colour(cr_, orange, 0.35);
      cairo_fill_preserve(cr_);
      picture::set_colour(cr_, orange);
      cairo_set_line_width(cr_, 2.0);
      cairo_stroke(cr_);
      const double half = o.obstacle.kind == world::Obstacle::Kind::Box ? o.obstacle.size.y() / 2
                                                                        : o.obstacle.radius;
      cairo_set_source_rgb(cr_, 0.55, 0.2, 0.0);
      picture::text(cr_, p.px(c.x()), p.py(c.y() + half) - 5, obstacle_label(o), 11, 0.5, true);
    }
  }

  void obstacles_side(const Panel& p) {
    for (const PictureObstacle& o : in_.obstacles) {
      const auto& ob = o.obstacle;
      const bool box = ob.kind == world::Obstacle::Kind::Box;
      const Eigen::Vector3d half =
          box ? Eigen::Vector3d(ob.size / 2) : Eigen::Vector3d::Constant(ob.radius);
      double lo = 1e300, hi = -1e300;
      for (std::size_t i = 0; i < spine_.points.size(); ++i) {
        const Eigen::Vector3d d = (spine_.points[i] - ob.center).cwiseAbs();
        if (d.x() <= half.x() + 1.5 && d.y() <= half.y() + 1.5) {
          lo = std::min(lo, spine_.s[i]);
          hi = std::max(hi, spine_.s[i]);
        }
      }
      if (lo > hi) continue;
      cairo_rectangle(cr_, p.px(lo), p.py(ob.center.z() + half.z()),
                      std::max(2.0, (hi - lo) * p.kx), 2 * half.z() * p.ky);
      cairo_set_source_rgba(cr_, 0.95, 0.45, 0.0, 0.3);
      cairo_fill_preserve(cr_);
      cairo_set_source_rgb(cr_, 0.95, 0.45, 0.0);
      cairo_set_line_width(cr_, 1.5);
      cairo_stroke(cr_);
    }
  }

  void marks(const Panel& p, bool along) {
    const auto at = [&](const Eigen::Vector3d& q) {
      return along ? Eigen::Vector2d(p.px(spine_.s[spine_.nearest(q)]), p.py(q.z()))
                   : Eigen::Vector2d(p.px(q.x()), p.py(q.y()));
    };
    if (!along) {
      for (const PictureMark& m : in_.points) {
        const Eigen::Vector2d xy = at(m.at);
        picture::point_mark(cr_, xy.x(), xy.y());
        cairo_set_source_rgb(cr_, 0.05, 0.05, 0.05);
        const bool right = xy.x() > p.left + p.width - 90;
        picture::text(cr_, xy.x() + (right ? -8 : 8), xy.y() + 4, m.label, 11, right ? 1.0 : 0.0);
      }
    }
    if (!along) {
      for (const PictureMark& m : in_.failed) {
        const Eigen::Vector2d xy = at(m.at);
        picture::failed_mark(cr_, xy.x(), xy.y());
        cairo_set_source_rgb(cr_, 0.7, 0.0, 0.0);
        const bool right = xy.x() > p.left + p.width - 200;
        picture::text(cr_, xy.x() + (right ? -10 : 10), xy.y() + 14, m.label, 11, right ? 1.0 : 0.0,
                      true);
      }
    }
    if (along && spine_.points.empty()) return;
    for (const PictureMark& m : in_.events) {
      const Eigen::Vector2d xy = at(m.at);
      picture::event_mark(cr_, xy.x(), xy.y() - 10);
      cairo_set_source_rgb(cr_, 0.35, 0.25, 0.0);
      picture::text(cr_, xy.x(), xy.y() - 22, m.label, 11, 0.5, true);
    }
    // Along the path the start is where it begins and the end where it ends.
    const Eigen::Vector3d& first = in_.start.position;
    const Eigen::Vector2d s = along ? Eigen::Vector2d(p.px(0.0), p.py(first.z())) : at(first);
    if (!in_.flown.empty() && !in_.flown.back().points.empty()) {
      const Eigen::Vector3d& last = in_.flown.back().points.back();
      const Eigen::Vector2d e =
          along ? Eigen::Vector2d(p.px(spine_.length()), p.py(last.z())) : at(last);
      picture::end_mark(cr_, e.x(), e.y());
    }
    picture::start_mark(cr_, s.x(), s.y());
  }

  void top(const Panel& p) {
    if (in_.map) {
      const Projection proj = project_top(in_, 900);
      cut_ = proj.cut;
      band_low_ = proj.band_low;
      picture::raster(cr_, p, proj);
    }
    cairo_save(cr_);
    cairo_rectangle(cr_, p.left, p.top, p.width, p.height);
    cairo_clip(cr_);
    obstacles_top(p);
    paths(p, true, false);
    paths(p, false, false);
    marks(p, false);
    cairo_restore(cr_);
    picture::scale_bar(cr_, p);
    picture::axes(cr_, p, "x (m)", "y (m)");
  }

  void side(const Layout& l) {
    const Panel& p = l.side;
    cairo_set_source_rgb(cr_, 0, 0, 0);
    std::string title =
        in_.flown.empty() ? "side view along the planned path" : "side view along the flown path";
    if (l.exaggeration > 1.05) title += fmt::format(" (vertical ×{:.1f})", l.exaggeration);
    picture::text(cr_, p.left, p.top - 12, title, 13, 0, true);
    if (in_.map && !spine_.points.empty()) {
      picture::raster(cr_, p, project_side(in_, spine_.points, 1000));
    }
    if (spine_.points.empty()) {
      cairo_set_source_rgb(cr_, 0.4, 0.4, 0.4);
      picture::text(cr_, p.left + p.width / 2, p.top + p.height / 2, "nothing was flown", 14, 0.5);
    }
    cairo_save(cr_);
    cairo_rectangle(cr_, p.left, p.top, p.width, p.height);
    cairo_clip(cr_);
    obstacles_side(p);
    paths(p, true, true);
    paths(p, false, true);
    marks(p, true);
    cairo_restore(cr_);
    picture::axes(cr_, p, "distance along the path (m)", "z (m)");
  }

  void legend() {
    double x = kLeft + kPlotWidth + 40, y = kTitle + 10;
    const auto row = [&](const std::string& s) {
      cairo_set_source_rgb(cr_, 0.05, 0.05, 0.05);
      picture::text(cr_, x + 34, y + 4, s, 12);
      y += 22;
    };
    cairo_set_source_rgb(cr_, 0, 0, 0);
    picture::text(cr_, x, y, "maneuvers", 13, 0, true);
    y += 22;
    for (const std::string& m : order_) {
      if (m.empty()) continue;  // the start pose before any maneuver moved the vehicle
      picture::set_colour(cr_, colour(m));
      cairo_rectangle(cr_, x, y - 5, 26, 10);
      cairo_fill(cr_);
      row(m.size() > 34 ? m.substr(0, 33) + "…" : m);
    }
    y += 8;
    const double dash[] = {7, 5};
    for (int planned = 0; planned < 2; ++planned) {
      cairo_set_source_rgb(cr_, 0.2, 0.2, 0.2);
      cairo_set_line_width(cr_, planned ? 1.6 : 2.8);
      cairo_set_dash(cr_, dash, planned ? 2 : 0, 0);
      cairo_move_to(cr_, x, y);
      cairo_line_to(cr_, x + 26, y);
      cairo_stroke(cr_);
      cairo_set_dash(cr_, dash, 0, 0);
      row(planned ? "planned path" : "flown path");
    }
    picture::start_mark(cr_, x + 13, y);
    row("start");
    picture::end_mark(cr_, x + 13, y);
    row("end (last flown pose)");
    picture::point_mark(cr_, x + 13, y);
    row("named point");
    picture::event_mark(cr_, x + 13, y);
    row("vehicle at an event");
    picture::failed_mark(cr_, x + 13, y);
    row("goal not reached (why)");
    cairo_rectangle(cr_, x + 3, y - 7, 20, 14);
    cairo_set_source_rgba(cr_, 0.95, 0.45, 0.0, 0.35);
    cairo_fill(cr_);
    row("obstacle from an event");
    if (!in_.map) return;
    y += 14;
    cairo_set_source_rgb(cr_, 0, 0, 0);
    picture::text(cr_, x, y, "top view: highest occupied", 12, 0, true);
    y += 16;
    picture::text(cr_, x, y, fmt::format("in z = {:.1f} to {:.1f} m", band_low_, cut_), 12, 0,
                  true);
    y += 10;
    Projection bar;
    bar.width = 100;
    bar.height = 1;
    bar.cell_x = 1.0;
    bar.cell_y = 1.0;
    for (int i = 0; i < 100; ++i) bar.value.push_back(static_cast<float>(i / 99.0));
    picture::raster(cr_, Panel{x, y, 200, 14, 0, 0, 2, 14}, bar);
    cairo_set_source_rgb(cr_, 0.1, 0.1, 0.1);
    picture::text(cr_, x, y + 28, "low", 11);
    picture::text(cr_, x + 200, y + 28, "high", 11, 1.0);
    y += 50;
    picture::text(cr_, x, y, "side view: occupied within", 12, 0, true);
    y += 16;
    picture::text(cr_, x, y, "1 m of the path (dark: on it)", 12, 0, true);
  }

  cairo_t* cr_;
  const PictureInput& in_;
  const Spine& spine_;
  double cut_ = 0.0;
  double band_low_ = 0.0;
  std::map<std::string, std::size_t> colours_;
  std::vector<std::string> order_;
};

}  // namespace

tl::expected<void, std::string> write_picture(const PictureInput& in,
                                              const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext != ".png" && ext != ".svg") {
    return tl::unexpected(file.string() + ": a picture is .png or .svg");
  }
  // Drawn into a temporary beside the file, renamed into place once complete.
  auto out = support::AtomicFile::create(file);
  if (!out) return tl::unexpected(support::format_file_error(out.error()));
  const std::string temp = out->temporary().string();
  const Spine spine(side_spine(in), in.flown);
  const Layout l = layout(extent_of(in), spine);
  const int width = static_cast<int>(kPageWidth);
  const int height = static_cast<int>(std::ceil(l.height));
  cairo_surface_t* surface = ext == ".svg"
                                 ? cairo_svg_surface_create(temp.c_str(), width, height)
                                 : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  if (const cairo_status_t bad = cairo_surface_status(surface); bad != CAIRO_STATUS_SUCCESS) {
    // An SVG surface on an unwritable path is an error surface: drawing on it would only leak.
    cairo_surface_destroy(surface);
    return tl::unexpected("cannot write " + file.string() + ": " + cairo_status_to_string(bad));
  }
  cairo_t* cr = cairo_create(surface);
  Drawing(cr, in, spine).draw(l);
  cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  std::string png_error;
  if (status == CAIRO_STATUS_SUCCESS && ext == ".png")
    png_error = picture::write_png(surface, temp);
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (!png_error.empty()) return tl::unexpected("cannot write " + file.string() + ": " + png_error);
  if (status != CAIRO_STATUS_SUCCESS) {
    return tl::unexpected("cannot write " + file.string() + ": " + cairo_status_to_string(status));
  }
  if (auto committed = out->commit(); !committed)
    return tl::unexpected(support::format_file_error(committed.error()));
  return {};
}

}  // namespace manobra::planning
