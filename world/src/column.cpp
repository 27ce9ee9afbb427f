// CollisionChecker::first_occupied_below: a column of the field walked down, free quarters
// skipped.
#include "detail/snapshot.h"
#include "manobra/world/collision.h"

namespace manobra::world {

long CollisionChecker::first_occupied_below(double x, double y, double top, long steps) const {
  const detail::Grid& g = snap_->base->grid;
  const detail::Field& field = *snap_->field;
  const double fx = (x - g.origin.x()) * g.inv, fy = (y - g.origin.y()) * g.inv;
  const bool column_in = fx >= 0.0 && fy >= 0.0 && fx < g.n.x() && fy < g.n.y();
  const bool outside_occupied = snap_->base->policy == UnknownSpace::Occupied;
  const int ix = column_in ? static_cast<int>(fx) : 0, iy = column_in ? static_cast<int>(fy) : 0;
  // The cell row of step k, exactly as occupancy() computes it for that point.
  const auto row = [&](long k, bool& inside) {
    const double z = top - (static_cast<double>(k) + 0.5) * g.res;
    const double fz = (z - g.origin.z()) * g.inv;
    inside = column_in && fz >= 0.0 && fz < g.n.z();
    return inside ? static_cast<int>(fz) : 0;
  };
  for (long k = 0; k < steps;) {
    bool inside = false;
    const int iz = row(k, inside);
    if (!inside) {
      if (outside_occupied) return k;
      ++k;
      continue;
    }
    const auto bi = static_cast<std::size_t>(g.block_index(
        ix >> detail::kBlockBits, iy >> detail::kBlockBits, iz >> detail::kBlockBits));
    if (field.low[detail::Field::low_index(bi, ix, iy, iz)] > 0) {
      // No occupied cell in this 4 x 4 x 4 quarter: on to the first step below it. Rows fall by
      // one a step, up to rounding: jump, then settle on the first step whose row is below.
      // The steps in the quarter are those from k on whose row is at least its lowest.
      const int floor_row = iz & ~3;
      const auto in_quarter = [&](long s) {
        bool in = false;
        return row(s, in) >= floor_row && in;
      };
      long next = k + (iz - floor_row) + 1;
      while (next < steps && in_quarter(next)) ++next;
      while (next - 1 > k && !in_quarter(next - 1)) --next;
      k = next;
      continue;
    }
    if (field.data[bi][detail::Grid::cell_in_block(ix, iy, iz)] == 0) return k;
    ++k;
  }
  return -1;
}

}  // namespace manobra::world
