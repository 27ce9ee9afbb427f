// The physical bounds of the mission language: the longest duration, the longest distance, the
// largest angle and the highest speed a mission may name. Parameter schemas declare them as
// their min/max (mission::param builders), so a literal beyond one is refused when the mission
// is loaded (<AV>, naming the bound) and a `$var` beyond one when its action starts or its
// transition is created (an `error` event). docs/language.md lists them.
#pragma once

#include <cmath>
#include <cstdint>

namespace manobra::mission::limits {

/// The longest time a mission may name (TIME, DURATION, SECONDS, a CALL_LIMIT): 10^9 s
/// (31.7 years), so that microseconds fit in 64 bits with room to add; the engine's horizon,
/// 2^63 µs, is 9.2·10^12 s.
constexpr double kMaxSeconds = 1e9;

/// The finest time the engine keeps: one microsecond.
constexpr double kMinSeconds = 1e-6;

/// The longest distance a parameter may name (a length, a radius, a climb, a deviation, a
/// look-ahead): 10 km. A segment this long is checked in a bounded number of steps.
constexpr double kMaxDistance = 1e4;

/// The farthest a point a parameter names (X, Y, Z) may lie from the map's origin: 1000 km.
constexpr double kMaxCoordinate = 1e6;

/// The largest angle a parameter may name (a turn, a heading), in degrees: ten full turns.
constexpr double kMaxAngle = 3600;

/// The slowest and the highest speed a parameter may name, in m/s (the vehicle's own maximum
/// clamps it further).
constexpr double kMinSpeed = 0.01;
constexpr double kMaxSpeed = 1000;

/// Whole microseconds of `seconds`, saturating: beyond kMaxSeconds (or NaN) it is kMaxSeconds,
/// a time no run reaches, so a duration never wraps round to a short one.
inline std::int64_t to_micros(double seconds) {
  if (!(seconds <= kMaxSeconds)) seconds = kMaxSeconds;
  if (seconds < -kMaxSeconds) seconds = -kMaxSeconds;
  return static_cast<std::int64_t>(std::llround(seconds * 1e6));
}

}  // namespace manobra::mission::limits
