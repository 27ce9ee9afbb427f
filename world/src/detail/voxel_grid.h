// Dense voxel classes used by the generators, and their portable random numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "manobra/world/types.h"

namespace manobra::world::detail {

enum : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

/// std::mt19937_64's sequence is fixed by the standard; the distributions are written out here
/// because the standard library's are not the same everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Integer in [lo, hi].
  int integer(int lo, int hi) {
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

struct VoxelGrid {
  double res;
  Eigen::Vector3i n;
  std::vector<std::uint8_t> cls;

  VoxelGrid(double r, const Eigen::Vector3d& size)
      : res(r),
        n((size / r).array().round().cast<int>().max(1)),
        cls(static_cast<std::size_t>(n.x()) * n.y() * n.z(), kUnknown) {}

  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(n.x()) *
               (static_cast<std::size_t>(y) +
                static_cast<std::size_t>(n.y()) * static_cast<std::size_t>(z));
  }
  Point center(int x, int y, int z) const {
    return Point((x + 0.5) * res, (y + 0.5) * res, (z + 0.5) * res);
  }
  Eigen::Vector3d size() const { return n.cast<double>() * res; }
  std::uint8_t& at(int x, int y, int z) { return cls[index(x, y, z)]; }

  /// Visits every voxel whose centre is inside the metric box.
  template <class F>
  void for_box(const Aabb& box, F&& f) {
    const auto lo = [&](double v, int a) {
      return std::clamp(static_cast<int>(std::ceil(v / res - 0.5)), 0, n[a]);
    };
    const auto hi = [&](double v, int a) {
      return std::clamp(static_cast<int>(std::floor(v / res - 0.5)), -1, n[a] - 1);
    };
    for (int z = lo(box.min.z(), 2); z <= hi(box.max.z(), 2); ++z)
      for (int y = lo(box.min.y(), 1); y <= hi(box.max.y(), 1); ++y)
        for (int x = lo(box.min.x(), 0); x <= hi(box.max.x(), 0); ++x) f(x, y, z, center(x, y, z));
  }
  void set_box(const Aabb& box, std::uint8_t c) {
    for_box(box, [&](int x, int y, int z, const Point&) { at(x, y, z) = c; });
  }
  /// Marks unknown voxels in the box (keeps what is already known).
  void fill_unknown(const Aabb& box, std::uint8_t c) {
    for_box(box, [&](int x, int y, int z, const Point&) {
      auto& v = at(x, y, z);
      if (v == kUnknown) v = c;
    });
  }
};

}  // namespace manobra::world::detail
