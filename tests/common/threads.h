// Shared test helper: how many threads this process has now (the entries of /proc/self/task).
// Counted before and while something runs, it shows whether that something started a thread.
#pragma once

#include <filesystem>
#include <system_error>

namespace manobra::test {

inline long thread_count() {
  long n = 0;
  std::error_code ec;
  for (std::filesystem::directory_iterator it("/proc/self/task", ec), end; !ec && it != end;
       it.increment(ec))
    ++n;
  return n;
}

}  // namespace manobra::test
