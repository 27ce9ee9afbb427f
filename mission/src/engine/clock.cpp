// Clocks.
#include "manobra/mission/clock.h"

#include <algorithm>
#include <cmath>

namespace manobra::mission {

Micros Clock::elapsed_wall() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                               wall_start_)
      .count();
}

RealTimeClock::RealTimeClock(double speed)
    : speed_(std::isnan(speed) ? 1.0 : std::clamp(speed, kMinSpeed, kMaxSpeed)) {}

std::chrono::steady_clock::duration RealTimeClock::wall_of(Micros t) const {
  // In nanoseconds (exact at speed 1), saturated a century ahead: a far deadline at a low speed
  // must not overflow the clock's ticks.
  constexpr double kFar = 100.0 * 365 * 24 * 3600 * 1e9;
  const double ns = std::min(static_cast<double>(t) * 1e3 / speed_, kFar);
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::nanoseconds(std::llround(ns)));
}

void RealTimeClock::start() {
  std::lock_guard lock(mutex_);
  wall_start_ = std::chrono::steady_clock::now();
  origin_ = wall_start_;
  if (paused_) paused_at_ = wall_start_;
}

bool RealTimeClock::wait_until(Micros t) {
  std::unique_lock lock(mutex_);
  // The deadline moves with each pause: waited for again after every wake.
  for (;;) {
    if (interrupted_ || paused_) return false;
    const auto deadline = origin_ + wall_of(t);
    if (std::chrono::steady_clock::now() >= deadline) return true;
    cv_.wait_until(lock, deadline);
  }
}

bool RealTimeClock::pause() {
  {
    std::lock_guard lock(mutex_);
    if (paused_) return false;
    paused_ = true;
    paused_at_ = std::chrono::steady_clock::now();
  }
  cv_.notify_all();
  return true;
}

bool RealTimeClock::resume() {
  {
    std::lock_guard lock(mutex_);
    if (!paused_) return false;
    paused_ = false;
    origin_ += std::chrono::steady_clock::now() - paused_at_;
  }
  cv_.notify_all();
  return true;
}

bool RealTimeClock::paused() const {
  std::lock_guard lock(mutex_);
  return paused_;
}

bool RealTimeClock::wait_while_paused() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return interrupted_ || !paused_; });
  return !interrupted_;
}

void RealTimeClock::interrupt() {
  {
    std::lock_guard lock(mutex_);
    interrupted_ = true;
  }
  cv_.notify_all();
}

}  // namespace manobra::mission
