#include "progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

namespace manobra::cli {

ProgressLine::ProgressLine(std::string good, std::string bad)
    : good_(std::move(good)),
      bad_(std::move(bad)),
      tty_(::isatty(2) == 1),
      start_(std::chrono::steady_clock::now()) {}

std::string ProgressLine::clock_text(double seconds) {
  const auto t = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02}", t / 60, t % 60);
}

void ProgressLine::advance(std::size_t done, std::size_t total, std::size_t good, std::size_t bad,
                           std::string_view plain, std::string_view notable,
                           std::string_view label) {
  if (!tty_) {
    std::cerr << fmt::format("[{}/{}] {}\n", done, total, plain);
    return;
  }
  if (!notable.empty()) std::cerr << "\r\033[K" << notable << '\n';
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done ? elapsed / static_cast<double>(done) * (total - done) : 0;
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total ? kWidth * done / total : kWidth;
  std::cerr << fmt::format("\r\033[K[{}{}] {}/{} {} {} {} {} ETA {}{}{}", std::string(filled, '#'),
                           std::string(kWidth - filled, '.'), done, total, good_, good, bad_, bad,
                           clock_text(eta), label.empty() ? "" : "  ", label);
  if (done == total) std::cerr << '\n';
}

std::chrono::milliseconds LoadNotice::delay() {
  const char* text = std::getenv("MANOBRA_NOTICE_AFTER");
  if (text == nullptr || *text == '\0') return std::chrono::seconds(1);
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (*end != '\0' || !(seconds >= 0 && seconds <= 3600)) return std::chrono::seconds(1);
  return std::chrono::milliseconds(static_cast<long>(seconds * 1000));
}

LoadNotice::LoadNotice(std::string what)
    : what_(std::move(what)), start_(std::chrono::steady_clock::now()) {
  if (::isatty(2) != 1) return;
  waiter_ = std::jthread([this, after = delay()](const std::stop_token& stop) {
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, stop, after, [] { return false; });
    if (stop.stop_requested()) return;
    std::cerr << "manobra: " << what_ << " ..." << std::flush;
    shown_ = true;
  });
}

LoadNotice::~LoadNotice() {
  if (!waiter_.joinable()) return;
  waiter_.request_stop();
  waiter_.join();
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start_;
  if (shown_) std::cerr << fmt::format(" {:.1f} s\n", took.count());
}

}  // namespace manobra::cli
