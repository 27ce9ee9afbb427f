// Internal: a child's trace or output read block by block, never whole: its identity (FNV-1a,
// size), its last lines, and each line handed to the caller. Memory: one block, one line (up to
// kMaxLine) and the tail, whatever the file's length.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace manobra::batch::detail {

struct FileLines {
  static constexpr std::size_t kMaxLine = std::size_t{16} << 20;  ///< longer: handed on as too long
  static constexpr std::size_t kMaxTailLine = 4096;  ///< tail lines are cut to this, marked

  bool readable = false;  ///< the file could be opened (a missing file reads as empty)
  std::uint64_t hash = 0;
  std::uint64_t bytes = 0;
  std::vector<std::string> tail;  ///< the last lines, oldest first
};

/// `on_line(line, too_long)`: every line without its '\n' (a last line without one too); a line
/// longer than kMaxLine is handed on empty with too_long set.
using LineSink = std::function<void(std::string_view line, bool too_long)>;

FileLines read_lines(const std::filesystem::path& path, std::size_t tail_lines,
                     const LineSink& on_line);

}  // namespace manobra::batch::detail
