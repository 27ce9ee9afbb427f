// The map generators. Each fills a dense grid of voxel classes (free where it knows the space is
// empty, occupied for surfaces a sensor would see, unknown elsewhere), then builds the octree.
#include <fmt/format.h>

#include <cmath>

#include "detail/map_impl.h"
#include "detail/voxel_grid.h"
#include "manobra/world/generate.h"

namespace manobra::world {
namespace {

using detail::kFree;
using detail::kOccupied;
using detail::kUnknown;
using detail::Rng;
using detail::VoxelGrid;
constexpr double kTwoPi = 6.283185307179586;

using Points = std::vector<NamedPoint>;

// ---- tunnel: a curving horseshoe tunnel with a graded floor, rough walls and side niches ----
Points tunnel(VoxelGrid& g, Rng& rng) {
  const Eigen::Vector3d size = g.size();
  const double a1 = rng.uniform(0.15, 0.25) * size.y(), l1 = rng.uniform(0.6, 0.9) * size.x(),
               p1 = rng.uniform(0, kTwoPi);
  const double a2 = rng.uniform(0.5, 1.2), l2 = rng.uniform(15, 25), p2 = rng.uniform(0, kTwoPi);
  const double p3 = rng.uniform(0, kTwoPi), p4 = rng.uniform(0, kTwoPi);
  const double floor_base = 0.2 * size.z();
  const auto yc = [&](double x) {
    return size.y() / 2 + a1 * std::sin(kTwoPi * x / l1 + p1) + a2 * std::sin(kTwoPi * x / l2 + p2);
  };
  const auto slope = [&](double x) {
    return a1 * kTwoPi / l1 * std::cos(kTwoPi * x / l1 + p1) +
           a2 * kTwoPi / l2 * std::cos(kTwoPi * x / l2 + p2);
  };
  const auto zf = [&](double x) { return floor_base + 0.6 * std::sin(kTwoPi * x / size.x() + p3); };
  const auto half_width = [&](double x) {
    return 2.3 + 0.15 * std::sin(kTwoPi * x / 7.3 + p4) + 0.1 * std::sin(kTwoPi * x / 2.9);
  };
  const double h1 = 2.4, height = 4.6, wall = 2.0 * g.res;
  struct Niche {
    double x, side, width, depth, height;
  };
  std::vector<Niche> niches;
  for (int tries = 0; tries < 200 && niches.size() < 6; ++tries) {
    const double x = rng.uniform(10, size.x() - 10);
    bool ok = true;
    for (const auto& n : niches) ok = ok && std::abs(n.x - x) > 8;
    const double side = rng.chance(0.5) ? 1.0 : -1.0;
    const double w = rng.uniform(2.0, 3.0), d = rng.uniform(1.2, 2.0), h = rng.uniform(2.0, 2.4);
    if (ok) niches.push_back({x, side, w, d, h});
  }
  const auto in_section = [&](double u, double v, double hw, double t) {
    if (v < -t) return false;
    if (v <= h1) return std::abs(u) <= hw;
    const double a = u / hw, b = (v - h1) / (height - h1 + t);
    return a * a + b * b <= 1.0;
  };
  for (int x = 0; x < g.n.x(); ++x) {
    const double px = (x + 0.5) * g.res;
    const double c = yc(px), f = zf(px), hw = half_width(px),
                 cosine = 1.0 / std::sqrt(1.0 + slope(px) * slope(px));
    for (int z = 0; z < g.n.z(); ++z)
      for (int y = 0; y < g.n.y(); ++y) {
        const double u = ((y + 0.5) * g.res - c) * cosine, v = (z + 0.5) * g.res - f;
        bool inside = in_section(u, v, hw, 0.0), shell = in_section(u, v, hw + wall, wall);
        for (const auto& n : niches) {
          if (std::abs(px - n.x) > n.width / 2 + wall) continue;
          const double s = u * n.side;
          const bool core = std::abs(px - n.x) <= n.width / 2 && s >= hw - 0.5 &&
                            s <= hw + n.depth && v >= 0 && v <= n.height;
          const bool grown =
              s >= hw - 0.5 && s <= hw + n.depth + wall && v >= -wall && v <= n.height + wall;
          inside = inside || core;
          shell = shell || grown;
        }
        g.at(x, y, z) = inside ? kFree : shell ? kOccupied : kUnknown;
      }
  }
  const auto on_axis = [&](double x) { return Point(x, yc(x), zf(x) + 1.5); };
  Points pts{{"home", on_axis(1.0)},
             {"tunnel_entry", on_axis(3.0)},
             {"tunnel_mid", on_axis(size.x() / 2)},
             {"tunnel_exit", on_axis(size.x() - 3.0)}};
  for (std::size_t i = 0; i < niches.size(); ++i) {
    const auto& n = niches[i];
    const double cosine = 1.0 / std::sqrt(1.0 + slope(n.x) * slope(n.x));
    const double off = (half_width(n.x) + n.depth / 2 - 0.25) / cosine * n.side;
    pts.push_back({fmt::format("niche_{}", i + 1), Point(n.x, yc(n.x) + off, zf(n.x) + 1.2)});
  }
  return pts;
}

// ---- warehouse: a hall with racks in rows, aisles, a cross aisle and a loading bay ----
Points warehouse(VoxelGrid& g, Rng& rng) {
  const Eigen::Vector3d s = g.size();
  const double apron = 4.0, wall = 0.4, roof_z = s.z() - 1.2;
  const Aabb hall{Point(0, apron, 0), Point(s.x(), s.y(), roof_z + 0.4)};
  g.set_box(Aabb{Point(0, 0, 0), Point(s.x(), s.y(), 0.2)}, kOccupied);  // ground
  g.set_box(Aabb{Point(0, 0, 0.2), Point(s.x(), apron, 5.0)}, kFree);    // apron
  g.set_box(Aabb{hall.min + Point(0, 0, 0.2), hall.max}, kOccupied);     // shell
  g.set_box(Aabb{Point(wall, apron + wall, 0.2), Point(s.x() - wall, s.y() - wall, roof_z)}, kFree);
  std::vector<double> doors;
  for (double x = 8; x + 6 < s.x(); x += 14) {
    doors.push_back(x + 2);
    g.set_box(Aabb{Point(x, apron - 0.1, 0.2), Point(x + 4, apron + wall + 0.1, 4.5)}, kFree);
  }
  const double staging_end = apron + 10;
  for (int i = 0; i < 6; ++i) {  // pallets in the staging area
    const double x = rng.uniform(3, s.x() - 5), y = rng.uniform(apron + 3, staging_end - 2);
    g.set_box(Aabb{Point(x, y, 0.2), Point(x + 1.2, y + 1.0, 0.2 + rng.uniform(0.5, 1.5))},
              kOccupied);
  }
  const double depth = 1.2, aisle = 3.0, bay = 2.7, cross_lo = s.x() / 2 - 1.5,
               cross_hi = s.x() / 2 + 1.5;
  const std::vector<double> levels{0.2, 1.8, 3.4, 5.0, 6.6};
  std::vector<double> aisles;
  int row = 0;
  for (double y = staging_end + aisle; y + depth < s.y() - wall - aisle;
       y += depth + aisle, ++row) {
    aisles.push_back(y - aisle / 2);
    for (double x = 4; x + bay <= s.x() - 4; x += bay) {
      if (x + bay > cross_lo && x < cross_hi) continue;
      for (double px : {x, x + bay - 0.2})
        for (double py : {y, y + depth - 0.2})
          g.set_box(Aabb{Point(px, py, 0.2), Point(px + 0.2, py + 0.2, 7.4)}, kOccupied);
      for (std::size_t l = 0; l < levels.size(); ++l) {
        const double z = levels[l];
        if (l > 0) g.set_box(Aabb{Point(x, y, z), Point(x + bay, y + depth, z + 0.2)}, kOccupied);
        if (l + 1 < levels.size() && rng.chance(0.7)) {
          const double w = rng.uniform(0.6, 1.0) * (bay - 0.6), h = rng.uniform(0.5, 1.2);
          const double x0 = x + 0.3 + rng.uniform(0, bay - 0.6 - w);
          g.set_box(Aabb{Point(x0, y + 0.1, z + 0.2), Point(x0 + w, y + depth - 0.1, z + 0.2 + h)},
                    kOccupied);
        }
      }
    }
  }
  aisles.push_back(aisles.empty() ? staging_end + aisle / 2 : aisles.back() + depth + aisle);
  Points pts{{"home", Point(s.x() / 2, apron + 5, 1.5)},
             {"cross_aisle", Point(s.x() / 2, s.y() - 3, 2.0)}};
  for (std::size_t i = 0; i < doors.size(); ++i)
    pts.push_back({fmt::format("dock_{}", i + 1), Point(doors[i], apron / 2, 1.5)});
  for (std::size_t i = 0; i < aisles.size(); ++i) {
    pts.push_back({fmt::format("aisle_{}_start", i + 1), Point(2.0, aisles[i], 2.0)});
    pts.push_back({fmt::format("aisle_{}_end", i + 1), Point(s.x() - 2.0, aisles[i], 2.0)});
  }
  return pts;
}

// ---- forest: trunks and crowns on uneven ground, with a clearing ----
Points forest(VoxelGrid& g, Rng& rng) {
  const Eigen::Vector3d s = g.size();
  double amp[3], kx[3], ky[3], ph[3];
  for (int i = 0; i < 3; ++i) {
    amp[i] = rng.uniform(0.3, 1.0), ph[i] = rng.uniform(0, kTwoPi);
    kx[i] = rng.uniform(-1, 1) * kTwoPi / rng.uniform(15, 40),
    ky[i] = rng.uniform(-1, 1) * kTwoPi / rng.uniform(15, 40);
  }
  const auto ground = [&](double x, double y) {
    double h = 2.0;
    for (int i = 0; i < 3; ++i) h += amp[i] * std::sin(kx[i] * x + ky[i] * y + ph[i]);
    return h;
  };
  for (int y = 0; y < g.n.y(); ++y)
    for (int x = 0; x < g.n.x(); ++x) {
      const double h = ground((x + 0.5) * g.res, (y + 0.5) * g.res);
      for (int z = 0; z < g.n.z(); ++z) {
        const double pz = (z + 0.5) * g.res;
        g.at(x, y, z) = pz > h ? kFree : pz > h - 0.4 ? kOccupied : kUnknown;
      }
    }
  const Point home2(5, 5, 0), goal2(s.x() - 5, s.y() - 5, 0), clearing2(s.x() / 2, s.y() / 2, 0);
  std::vector<Eigen::Vector2d> trees;
  const int wanted = static_cast<int>(s.x() * s.y() / 30.0);
  for (int tries = 0; tries < wanted * 20 && static_cast<int>(trees.size()) < wanted; ++tries) {
    const Eigen::Vector2d p(rng.uniform(1, s.x() - 1), rng.uniform(1, s.y() - 1));
    bool ok = (p - home2.head<2>()).norm() > 5 && (p - goal2.head<2>()).norm() > 5 &&
              (p - clearing2.head<2>()).norm() > 7;
    for (const auto& t : trees) ok = ok && (t - p).norm() > 3.0;
    if (!ok) continue;
    trees.push_back(p);
    const double r = rng.uniform(0.15, 0.35), height = std::min(rng.uniform(8, 16), s.z() - 3.0);
    const double base = ground(p.x(), p.y()), crown_low = base + height * rng.uniform(0.35, 0.55);
    const double rx = rng.uniform(1.5, 3.0), rz = (base + height - crown_low) / 2,
                 cz = crown_low + rz;
    g.for_box(Aabb{Point(p.x() - r, p.y() - r, base - 0.4), Point(p.x() + r, p.y() + r, cz)},
              [&](int x, int y, int z, const Point& c) {
                if ((c.head<2>() - p).norm() <= r) g.at(x, y, z) = kOccupied;
              });
    g.for_box(
        Aabb{Point(p.x() - rx, p.y() - rx, crown_low), Point(p.x() + rx, p.y() + rx, cz + rz)},
        [&](int x, int y, int z, const Point& c) {
          const double e =
              (c.head<2>() - p).squaredNorm() / (rx * rx) + (c.z() - cz) * (c.z() - cz) / (rz * rz);
          const double inner = 1.0 - 0.5 / std::min(rx, rz);
          if (e <= 1.0) g.at(x, y, z) = e >= inner * inner ? kOccupied : kUnknown;
        });
  }
  const auto above = [&](const Point& p) {
    return Point(p.x(), p.y(), ground(p.x(), p.y()) + 1.5);
  };
  return {{"home", above(home2)}, {"clearing", above(clearing2)}, {"goal", above(goal2)}};
}

// ---- urban: blocks of buildings of varied height, streets between them ----
Points urban(VoxelGrid& g, Rng& rng) {
  const Eigen::Vector3d s = g.size();
  const double street = 10.0, block = 22.0, wall = std::max(0.4, g.res);
  g.set_box(Aabb{Point(0, 0, 0), Point(s.x(), s.y(), 0.4)}, kOccupied);
  g.set_box(Aabb{Point(0, 0, 0.4), Point(s.x(), s.y(), s.z())}, kFree);
  Point tallest(0, 0, 0);
  for (double bx = street; bx + block <= s.x(); bx += block + street)
    for (double by = street; by + block <= s.y(); by += block + street) {
      const int split = rng.integer(1, 2);
      const double lot = block / split;
      for (int i = 0; i < split; ++i)
        for (int j = 0; j < split; ++j) {
          const double x0 = bx + i * lot + 1.0, y0 = by + j * lot + 1.0,
                       x1 = bx + (i + 1) * lot - 1.0, y1 = by + (j + 1) * lot - 1.0;
          const double h = std::min(s.z() - 4.0, rng.uniform(6, 35));
          g.set_box(Aabb{Point(x0, y0, 0.4), Point(x1, y1, h)}, kOccupied);
          g.set_box(Aabb{Point(x0 + wall, y0 + wall, 0.4), Point(x1 - wall, y1 - wall, h - wall)},
                    kUnknown);
          if (rng.chance(0.4)) {  // a rooftop plant room
            const double cx = rng.uniform(x0 + 2, x1 - 5), cy = rng.uniform(y0 + 2, y1 - 5);
            g.set_box(Aabb{Point(cx, cy, h), Point(cx + 3, cy + 3, h + 2.5)}, kOccupied);
          }
          if (h > tallest.z()) tallest = Point((x0 + x1) / 2, (y0 + y1) / 2, h);
        }
    }
  const double mid = street + block + street / 2;
  return {{"home", Point(street / 2, street / 2, 2.0)},
          {"crossroads", Point(mid, mid, 5.0)},
          {"far_corner", Point(s.x() - street / 2, s.y() - street / 2, 5.0)},
          {"rooftop", tallest + Point(0, 0, 3.5)}};
}

// ---- cave: winding passages of varying width with chambers and side branches ----
Points cave(VoxelGrid& g, Rng& rng) {
  const Eigen::Vector3d s = g.size();
  struct Ball {
    Point c;
    double r;
  };
  std::vector<Ball> balls;
  Points pts;
  const auto walk = [&](Point p, double yaw, double steps, bool main) {
    double pitch = 0.0;
    for (int i = 0; i < steps; ++i) {
      yaw += rng.uniform(-0.35, 0.35);
      pitch = std::clamp(pitch + rng.uniform(-0.15, 0.15), -0.3, 0.3);
      const Eigen::Vector3d d(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                              std::sin(pitch));
      Point next = p + d;
      for (int a = 0; a < 3; ++a) {
        const double margin = a == 2 ? 3.5 : 4.5;
        if (next[a] < margin || next[a] > s[a] - margin) {
          if (a < 2)
            yaw += M_PI / 2 * (rng.chance(0.5) ? 1 : -1);
          else
            pitch = -pitch;
          next[a] = std::clamp(next[a], margin, s[a] - margin);
        }
      }
      p = next;
      double r = rng.uniform(1.4, 2.2);
      if (main && i > 0 && i % 25 == 0) {
        r = std::min(rng.uniform(3.5, 5.0), std::min(p.z() - 0.5, s.z() - p.z() - 0.5));
        pts.push_back({fmt::format("chamber_{}", i / 25), p});
      }
      balls.push_back({p, r});
    }
    return p;
  };
  const Point entrance(0.5, s.y() / 2, s.z() / 2);
  for (double x = 0.0; x < 4.5; x += 0.5)
    balls.push_back({Point(x, entrance.y(), entrance.z()), 1.8});
  const Point end =
      walk(Point(4.5, entrance.y(), entrance.z()), 0.0, std::floor(s.x() * 2.2), true);
  const std::size_t main_balls = balls.size();
  for (int b = 0; b < 3; ++b) {
    const Ball& from = balls[static_cast<std::size_t>(
        rng.integer(static_cast<int>(main_balls / 4), static_cast<int>(main_balls - 1)))];
    walk(from.c, rng.uniform(0, kTwoPi), rng.uniform(20, 40), false);
  }
  const double shell = 3.0 * g.res;
  for (const auto& b : balls)
    g.for_box(Aabb{b.c.array() - (b.r + shell), b.c.array() + (b.r + shell)},
              [&](int x, int y, int z, const Point& c) {
                if ((c - b.c).norm() <= b.r + shell && g.at(x, y, z) == kUnknown)
                  g.at(x, y, z) = kOccupied;
              });
  for (const auto& b : balls)
    g.for_box(Aabb{b.c.array() - b.r, b.c.array() + b.r}, [&](int x, int y, int z, const Point& c) {
      if ((c - b.c).norm() <= b.r) g.at(x, y, z) = kFree;
    });
  pts.insert(pts.begin(), {{"home", Point(1.0, entrance.y(), entrance.z())},
                           {"cave_entry", Point(4.5, entrance.y(), entrance.z())}});
  pts.push_back({"deep_end", end});
  return pts;
}

// ---- maze: a perfect maze (recursive backtracker) of 2 m corridors, open to the sky ----
Points maze(VoxelGrid& g, Rng& rng) {
  const double cell = 2.4, wall = 0.4, wall_top = 3.2;
  const int cx = std::max(2, static_cast<int>((g.size().x() - wall) / cell));
  const int cy = std::max(2, static_cast<int>((g.size().y() - wall) / cell));
  g.set_box(Aabb{Point(0, 0, 0), Point(g.size().x(), g.size().y(), 0.2)}, kOccupied);
  g.set_box(Aabb{Point(0, 0, 0.2), g.size()}, kFree);
  std::vector<std::uint8_t> open(static_cast<std::size_t>(cx * cy),
                                 0);  // bit 0: east, bit 1: north
  std::vector<std::uint8_t> seen(open.size(), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int c = stack.back(), x = c % cx, y = c / cx;
    int options[4], count = 0;
    if (x + 1 < cx && !seen[static_cast<std::size_t>(c + 1)]) options[count++] = 0;
    if (y + 1 < cy && !seen[static_cast<std::size_t>(c + cx)]) options[count++] = 1;
    if (x > 0 && !seen[static_cast<std::size_t>(c - 1)]) options[count++] = 2;
    if (y > 0 && !seen[static_cast<std::size_t>(c - cx)]) options[count++] = 3;
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int dir = options[rng.integer(0, count - 1)];
    const int next = dir == 0 ? c + 1 : dir == 1 ? c + cx : dir == 2 ? c - 1 : c - cx;
    if (dir == 0) open[static_cast<std::size_t>(c)] |= 1;
    if (dir == 1) open[static_cast<std::size_t>(c)] |= 2;
    if (dir == 2) open[static_cast<std::size_t>(next)] |= 1;
    if (dir == 3) open[static_cast<std::size_t>(next)] |= 2;
    seen[static_cast<std::size_t>(next)] = 1;
    stack.push_back(next);
  }
  const auto wall_box = [&](double x0, double y0, double x1, double y1) {
    g.set_box(Aabb{Point(x0, y0, 0.2), Point(x1, y1, wall_top)}, kOccupied);
  };
  for (int y = 0; y <= cy; ++y)
    for (int x = 0; x <= cx; ++x) {
      const double px = x * cell, py = y * cell;
      wall_box(px, py, px + wall, py + wall);  // posts
      const int c = y * cx + x;
      if (x < cx && (y == 0 || y == cy || !(open[static_cast<std::size_t>(c - cx)] & 2)))
        wall_box(px, py, px + cell + wall, py + wall);
      if (y < cy && (x == 0 || x == cx || !(open[static_cast<std::size_t>(c - 1)] & 1)))
        wall_box(px, py, px + wall, py + cell + wall);
    }
  const auto centre = [&](int x, int y) {
    return Point(x * cell + wall + (cell - wall) / 2, y * cell + wall + (cell - wall) / 2, 1.5);
  };
  return {{"home", centre(0, 0)},
          {"maze_centre", centre(cx / 2, cy / 2)},
          {"goal", centre(cx - 1, cy - 1)}};
}

}  // namespace

std::string_view to_string(MapKind kind) {
  switch (kind) {
    case MapKind::Tunnel:
      return "tunnel";
    case MapKind::Warehouse:
      return "warehouse";
    case MapKind::Forest:
      return "forest";
    case MapKind::Urban:
      return "urban";
    case MapKind::Cave:
      return "cave";
    case MapKind::Maze:
      return "maze";
  }
  return "tunnel";
}

std::optional<MapKind> parse_map_kind(std::string_view t) {
  for (MapKind k : {MapKind::Tunnel, MapKind::Warehouse, MapKind::Forest, MapKind::Urban,
                    MapKind::Cave, MapKind::Maze})
    if (t == to_string(k)) return k;
  return std::nullopt;
}

GeneratorOptions with_defaults(MapKind kind, GeneratorOptions o) {
  Eigen::Vector3d size;
  double res = 0.2;
  switch (kind) {
    case MapKind::Tunnel:
      size = {100, 40, 10};
      break;
    case MapKind::Warehouse:
      size = {60, 46, 10};
      break;
    case MapKind::Forest:
      size = {60, 60, 20};
      break;
    case MapKind::Urban:
      size = {100, 100, 40}, res = 0.4;
      break;
    case MapKind::Cave:
      size = {50, 50, 20};
      break;
    case MapKind::Maze:
      size = {39, 39, 4};
      break;
  }
  if (o.resolution <= 0.0) o.resolution = res;
  for (int i = 0; i < 3; ++i)
    if (o.size[i] <= 0.0) o.size[i] = size[i];
  return o;
}

tl::expected<GeneratedMap, std::string> generate_map(MapKind kind,
                                                     const GeneratorOptions& options) {
  const GeneratorOptions o = with_defaults(kind, options);
  if (!std::isfinite(o.resolution) || o.resolution < 0.05 || o.resolution > 2.0)
    return tl::unexpected(fmt::format("resolution {} m is outside 0.05 to 2 m", o.resolution));
  const Eigen::Vector3d min_size =
      kind == MapKind::Maze ? Eigen::Vector3d(6, 6, 4) : Eigen::Vector3d(20, 20, 8);
  if (!o.size.allFinite() || (o.size.array() < min_size.array()).any() ||
      (o.size.array() > 1000.0).any())
    return tl::unexpected(fmt::format("size {}x{}x{} m is outside {}x{}x{} to 1000 m per side",
                                      o.size.x(), o.size.y(), o.size.z(), min_size.x(),
                                      min_size.y(), min_size.z()));
  const double voxels = (o.size / o.resolution).prod();
  if (voxels > 2e8)
    return tl::unexpected(fmt::format("{:.0f} voxels is too many (at most 200 million)", voxels));
  VoxelGrid g(o.resolution, o.size);
  Rng rng(o.seed);
  Points pts;
  switch (kind) {
    case MapKind::Tunnel:
      pts = tunnel(g, rng);
      break;
    case MapKind::Warehouse:
      pts = warehouse(g, rng);
      break;
    case MapKind::Forest:
      pts = forest(g, rng);
      break;
    case MapKind::Urban:
      pts = urban(g, rng);
      break;
    case MapKind::Cave:
      pts = cave(g, rng);
      break;
    case MapKind::Maze:
      pts = maze(g, rng);
      break;
  }
  return GeneratedMap{detail::map_from_grid(g.res, g.n, g.cls), std::move(pts)};
}

}  // namespace manobra::world
