// Certifying a motion free by clearance balls: if two points of a curve at arc length ℓ apart have
// clearances ca and cb with ca + cb ≥ ℓ, the balls around them cover the curve between them, so
// the bounding sphere stays clear all along. Otherwise the interval is bisected, down to a
// minimum length below which the motion is refused (never called free when it might not be).
// With `pieces`, a piece shorter than the minimum that the balls cannot cover is decided by
// `piece_free(ta, tb)`, the shape's own exact check, instead: a bounding sphere that touches the
// floor, or a clearance bound a voxel short of the distance, does not close the way.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace manobra::planning::detail {

struct CoverResult {
  bool free = false;
  double last_free_t = 0.0;  ///< the motion is certified free on [0, last_free_t]
  std::uint64_t evaluations = 0;
};

/// The clearance of a point outside the region (bounds, corridor): blocked, whatever the shape.
constexpr double kBlocked = -std::numeric_limits<double>::infinity();

/// A piece check that decides nothing: pieces the balls cannot cover are refused.
struct NoPieces {
  bool operator()(double, double) const { return false; }
};

/// `clearance_at(t)` for t in [0, 1] (≤ 0: the bounding sphere touches something; kBlocked:
/// outside the region); `length` bounds the curve's arc length; `c0` is the clearance at t = 0.
/// Without `pieces`, a clearance ≤ 0 anywhere refuses the motion.
template <class ClearanceAt, class PieceFree = NoPieces>
CoverResult cover(const ClearanceAt& clearance_at, double length, double c0, double min_length,
                  bool pieces = false, const PieceFree& piece_free = {}) {
  CoverResult r;
  const auto refused = [pieces](double c) { return pieces ? c == kBlocked : c <= 0.0; };
  if (refused(c0)) return r;
  // With `pieces`, a point the balls cannot clear is checked at once: a pose in collision
  // refuses the motion without bisecting down to it.
  const auto hit = [&](double t, double c) { return pieces && c <= 0.0 && !piece_free(t, t); };
  const double c1 = clearance_at(1.0);
  r.evaluations = 1;
  if (refused(c1) || hit(1.0, c1)) return r;
  struct Interval {
    double ta, ca, tb, cb;
  };
  // Depth-first: at most one pending interval per level, and 64 levels split a motion into
  // pieces of 2^-64 of its length, far below any resolution.
  std::array<Interval, 66> stack;
  std::size_t size = 0;
  stack[size++] = {0.0, c0, 1.0, c1};
  while (size > 0) {
    const Interval in = stack[--size];
    const double len = length * (in.tb - in.ta);
    if (in.ca > 0.0 && in.cb > 0.0 && in.ca + in.cb >= len) {
      r.last_free_t = in.tb;
      continue;
    }
    if (len < min_length || size + 2 > stack.size()) {
      if (!pieces || !piece_free(in.ta, in.tb)) return r;
      r.last_free_t = in.tb;
      continue;
    }
    const double tm = 0.5 * (in.ta + in.tb);
    const double cm = clearance_at(tm);
    ++r.evaluations;
    if (refused(cm) || hit(tm, cm)) return r;
    stack[size++] = {tm, cm, in.tb, in.cb};
    stack[size++] = {in.ta, in.ca, tm, cm};
  }
  r.free = true;
  r.last_free_t = 1.0;
  return r;
}

}  // namespace manobra::planning::detail
