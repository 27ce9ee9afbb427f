// Certifying a motion free by clearance balls: if two points of a curve at arc length ℓ apart have
// clearances ca and cb with ca + cb ≥ ℓ, the balls around them cover the curve between them, so
// the bounding sphere stays clear all along. Otherwise the interval is bisected, down to a
// minimum length below which the motion is refused (never called free when it might not be).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace manobra::planning::detail {

struct CoverResult {
  bool free = false;
  double last_free_t = 0.0;  ///< the motion is certified free on [0, last_free_t]
  std::uint64_t evaluations = 0;
};

/// `clearance_at(t)` for t in [0, 1] (≤ 0: blocked or outside the region); `length` bounds the
/// curve's arc length; `c0` is the clearance at t = 0.
template <class ClearanceAt>
CoverResult cover(const ClearanceAt& clearance_at, double length, double c0, double min_length) {
  CoverResult r;
  if (c0 <= 0.0) return r;
  const double c1 = clearance_at(1.0);
  r.evaluations = 1;
  if (c1 <= 0.0) return r;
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
    if (in.ca + in.cb >= len) {
      r.last_free_t = in.tb;
      continue;
    }
    if (len < min_length || size + 2 > stack.size()) return r;
    const double tm = 0.5 * (in.ta + in.tb);
    const double cm = clearance_at(tm);
    ++r.evaluations;
    if (cm <= 0.0) return r;
    stack[size++] = {tm, cm, in.tb, in.cb};
    stack[size++] = {in.ta, in.ca, tm, cm};
  }
  r.free = true;
  r.last_free_t = 1.0;
  return r;
}

}  // namespace manobra::planning::detail
