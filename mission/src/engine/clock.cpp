// Clocks.
#include "manobra/mission/clock.h"

namespace manobra::mission {

Micros Clock::elapsed_wall() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                               wall_start_)
      .count();
}

bool RealTimeClock::wait_until(Micros t) {
  const auto deadline = wall_start_ + std::chrono::microseconds(t);
  std::unique_lock lock(mutex_);
  cv_.wait_until(lock, deadline, [&] { return interrupted_; });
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
