#include "progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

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
  std::cerr << fmt::format("\r\033[K[{}{}] {}/{} {} {} {} {} ETA {}{}{}",
                           std::string(filled, '#'), std::string(kWidth - filled, '.'), done,
                           total, good_, good, bad_, bad, clock_text(eta),
                           label.empty() ? "" : "  ", label);
  if (done == total) std::cerr << '\n';
}

}  // namespace manobra::cli
