#include "interrupt.h"

#include <pthread.h>

#include <ctime>

namespace manobra::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

}  // namespace

StopFlag::StopFlag() {
  g_stop.store(false);
  struct sigaction act {};
  act.sa_handler = on_stop_signal;
  sigemptyset(&act.sa_mask);
  ::sigaction(SIGINT, &act, &old_int_);
  ::sigaction(SIGTERM, &act, &old_term_);
}

StopFlag::~StopFlag() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<bool>& StopFlag::flag() const {
  return g_stop;
}

StopOnSignal::StopOnSignal(std::function<void()> on_stop, std::function<void(bool)> on_pause) {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  sigaddset(&set_, SIGHUP);
  sigaddset(&set_, SIGPIPE);
  if (on_pause) {
    sigaddset(&set_, SIGUSR1);
    sigaddset(&set_, SIGUSR2);
  }
  pthread_sigmask(SIG_BLOCK, &set_, &old_);
  thread_ = std::thread([this, on_stop = std::move(on_stop), on_pause = std::move(on_pause)] {
    const timespec tick{0, 100'000'000};
    while (!done_.load()) {
      const int sig = sigtimedwait(&set_, nullptr, &tick);
      if (sig == SIGUSR1 || sig == SIGUSR2)
        on_pause(sig == SIGUSR1);
      else if (sig > 0)
        on_stop();
    }
  });
}

StopOnSignal::~StopOnSignal() {
  done_.store(true);
  thread_.join();
  pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

}  // namespace manobra::cli
