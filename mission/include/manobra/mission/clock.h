// Clocks: how mission time relates to wall time. The engine asks the clock to wait until the next
// instant it has work for; semantics are identical for both clocks.
//
// Thread-safety contract: wait_until and elapsed_wall are called from the engine thread;
// interrupt() may be called from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "manobra/mission/behaviour.h"

namespace manobra::mission {

class Clock {
 public:
  virtual ~Clock() = default;
  /// True for virtual time: asynchronous work is joined at fixed virtual times (deterministic).
  virtual bool simulated() const = 0;
  /// Mission time 0 is now.
  virtual void start() = 0;
  /// Returns once mission time `t` has come, or early when interrupted or paused (returns false
  /// then; paused() tells which).
  virtual bool wait_until(Micros t) = 0;
  /// Wakes a pending wait_until; later waits return false at once.
  virtual void interrupt() = 0;
  /// Stops mission time (from any thread): false when this clock cannot pause or already is.
  virtual bool pause() { return false; }
  /// Lets mission time go on from where it stopped: false when it was not paused.
  virtual bool resume() { return false; }
  virtual bool paused() const { return false; }
  /// Blocks while paused: false when interrupted first.
  virtual bool wait_while_paused() { return true; }
  /// Wall time since start(), in microseconds.
  Micros elapsed_wall() const;

 protected:
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
};

/// Virtual time advancing as fast as the CPU allows.
class SimulatedClock final : public Clock {
 public:
  bool simulated() const override { return true; }
  void start() override { wall_start_ = std::chrono::steady_clock::now(); }
  bool wait_until(Micros) override { return !interrupted_.load(std::memory_order_relaxed); }
  void interrupt() override { interrupted_.store(true, std::memory_order_relaxed); }

 private:
  std::atomic<bool> interrupted_{false};
};

/// Wall time: the engine sleeps until the next due step or check. If it falls behind it runs the
/// missed instants back to back (none is skipped), so the trace is the same as in simulated time
/// for missions whose actions do not depend on wall time. A pause stops mission time: the wall
/// time it lasts is added to every later deadline, so mission time resumes where it stopped.
///
/// At a speed (the real-time factor) mission time passes `speed` seconds per wall second: mission
/// time t comes at the wall time t / speed after start, plus the pauses. The speed is fixed for
/// the run; pauses and resumes keep it.
class RealTimeClock final : public Clock {
 public:
  /// The speeds a clock takes: from a hundredth of real time (a step of 10 ms lasts a second)
  /// to a thousand times (a mission hour in 3.6 s of wall time, about what a step still keeps).
  static constexpr double kMinSpeed = 0.01;
  static constexpr double kMaxSpeed = 1000.0;
  /// True when `speed` is within [kMinSpeed, kMaxSpeed] (false for NaN).
  static bool speed_in_bounds(double speed) { return speed >= kMinSpeed && speed <= kMaxSpeed; }

  /// `speed` out of bounds is brought to the nearest bound (NaN: 1); check it where it is read.
  explicit RealTimeClock(double speed = 1.0);
  double speed() const { return speed_; }
  bool simulated() const override { return false; }
  void start() override;
  bool wait_until(Micros t) override;
  void interrupt() override;
  bool pause() override;
  bool resume() override;
  bool paused() const override;
  bool wait_while_paused() override;

 private:
  /// The wall time after origin_ at which mission time `t` comes.
  std::chrono::steady_clock::duration wall_of(Micros t) const;

  double speed_ = 1.0;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool interrupted_ = false;
  bool paused_ = false;
  std::chrono::steady_clock::time_point origin_ = wall_start_;  ///< wall_start_ + pauses
  std::chrono::steady_clock::time_point paused_at_{};
};

}  // namespace manobra::mission
