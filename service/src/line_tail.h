// A growing file's whole lines, read as they come: each call reads only the bytes appended
// since the last (its offset is the descriptor's).
//
// Thread-safety: none; one reader per tail.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace manobra::service::detail {

class LineTail {
 public:
  /// A line longer than `max_line` bytes is handed on cut to its first `max_line` bytes (the
  /// rest is skipped), so that what is held stays bounded whatever the file holds; by default
  /// lines are whole.
  explicit LineTail(std::filesystem::path path, std::size_t max_line = SIZE_MAX)
      : path_(std::move(path)), max_line_(max_line) {}
  ~LineTail() {
    if (fd_ >= 0) ::close(fd_);
  }
  LineTail(const LineTail&) = delete;
  LineTail& operator=(const LineTail&) = delete;

  /// Calls `line` for each whole line appended since the last call; false when `line` did.
  /// `got`: whether any byte was read.
  template <class F>
  bool poll(F&& line, bool& got) {
    got = false;
    if (fd_ < 0) fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd_ < 0) return true;
    char chunk[65536];
    for (;;) {
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n <= 0) return true;
      got = true;
      std::string_view bytes(chunk, static_cast<std::size_t>(n));
      while (!bytes.empty()) {
        const auto nl = bytes.find('\n');
        const auto part = bytes.substr(0, nl);
        if (!skipping_) pending_.append(part.substr(0, max_line_ - pending_.size()));
        if (pending_.size() >= max_line_) skipping_ = true;
        if (nl == std::string_view::npos) break;
        bytes.remove_prefix(nl + 1);
        skipping_ = false;
        const bool more = line(std::string_view(pending_));
        pending_.clear();
        if (!more) return false;
      }
    }
  }

 private:
  std::filesystem::path path_;
  std::size_t max_line_;
  int fd_ = -1;
  std::string pending_;  ///< the last line's bytes so far, at most max_line_
  bool skipping_ = false;
};

}  // namespace manobra::service::detail
