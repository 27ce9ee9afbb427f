// The picture a run leaves behind: a top-down and a side view of the map with the planned and
// the flown paths coloured by maneuver, start and end, obstacles from events with their times,
// named points, the goals that could not be reached (with why), a legend, scale bars and axes in
// metres. PNG or SVG (by the file's extension),
// drawn once with cairo for both.
//
// Top-down: for each column of the map, the highest occupied voxel in the band the vehicle flew
// in (its lowest to its highest path point, widened by the vehicle's size, at least 0.5 m each
// side), shaded by height there, so that ceilings, lintels and lamps above do not hide the way;
// a column with nothing in the band but something below it (the floor) gets the lightest shade.
// Side: a section along the flown path (or the planned ones when nothing was flown) unrolled by
// distance travelled, occupied voxels within 1 m either side shaded by their distance to it.
//
// Thread-safety: free functions over plain data; the checker is only read (any thread).
// Deterministic: the same input gives the same PNG bytes.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/mission/behaviour.h"
#include "manobra/planning/geometry.h"
#include "manobra/world/collision.h"

namespace manobra::planning {

/// One polyline of the picture, coloured by its maneuver.
struct PicturePath {
  std::string maneuver;
  std::vector<Eigen::Vector3d> points;
};

/// An obstacle an event added (and maybe removed later).
struct PictureObstacle {
  world::Obstacle obstacle;
  mission::Micros added = 0;
  std::optional<mission::Micros> removed;
};

/// A labelled point on the map (a named point, or where the vehicle was at an event).
struct PictureMark {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  std::string label;
};

struct PictureInput {
  std::string title;
  /// The map as it was before any event (its occupancy is projected; obstacles drawn apart).
  std::optional<world::CollisionChecker> map;
  std::vector<PicturePath> planned;
  std::vector<PicturePath> flown;  ///< consecutive samples of one maneuver per entry
  std::vector<PictureObstacle> obstacles;
  std::vector<PictureMark> points;  ///< named points
  std::vector<PictureMark> events;  ///< where the vehicle was when an event happened
  std::vector<PictureMark> failed;  ///< goals not reached, labelled with why
  YawPose start;
};

/// A grey raster projected from the map: value < 0 is empty, else a shade in [0, 1] (1 darkest).
struct Projection {
  int width = 0;
  int height = 0;
  double x0 = 0.0, y0 = 0.0;          ///< world (or along-path) coordinates of cell (0, 0)'s corner
  double cell_x = 0.0, cell_y = 0.0;  ///< metres per cell along each axis
  double cut = 0.0;                   ///< top-down: the band's top (m)
  double band_low = 0.0;              ///< top-down: the band's bottom (m)
  std::vector<float> value;           ///< row-major, row 0 at y0 (bottom)
  float at(int x, int y) const { return value[static_cast<std::size_t>(y) * width + x]; }
};

/// Top-down projection of `input.map` over its bounds, at most `max_cells` cells a side.
Projection project_top(const PictureInput& input, int max_cells);

/// The spine of the side view: the flown path, else the planned ones, in order.
std::vector<Eigen::Vector3d> side_spine(const PictureInput& input);
/// Along-path section of the map below/above `spine` (x: metres along it, y: z in metres).
Projection project_side(const PictureInput& input, const std::vector<Eigen::Vector3d>& spine,
                        int max_cells);

/// Draws the picture; the format follows the extension (.png or .svg, anything else an error).
tl::expected<void, std::string> write_picture(const PictureInput& input,
                                              const std::filesystem::path& file);

}  // namespace manobra::planning
