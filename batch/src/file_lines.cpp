// A file read in blocks: hash, size, tail and lines, in bounded memory.
#include "file_lines.h"

#include <fmt/format.h>

#include <array>
#include <deque>
#include <fstream>

#include "manobra/support/text.h"

namespace manobra::batch::detail {

FileLines read_lines(const std::filesystem::path& path, std::size_t tail_lines,
                     const LineSink& on_line) {
  FileLines out;
  out.hash = support::kFnv1aBasis;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  out.readable = true;
  std::deque<std::string> tail;
  std::string line;
  std::size_t line_bytes = 0;  // the whole line's length, kept or not
  bool any = false;            // bytes since the last '\n'
  const auto end_line = [&] {
    const bool too_long = line_bytes > FileLines::kMaxLine;
    if (on_line) on_line(too_long ? std::string_view() : std::string_view(line), too_long);
    if (tail_lines > 0) {
      std::string kept =
          line_bytes > FileLines::kMaxTailLine
              ? fmt::format("{}… ({} bytes)", line.substr(0, FileLines::kMaxTailLine), line_bytes)
              : line;
      tail.push_back(std::move(kept));
      if (tail.size() > tail_lines) tail.pop_front();
    }
    line.clear();
    line_bytes = 0;
    any = false;
  };
  std::array<char, 1 << 16> block{};
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    const std::string_view b(block.data(), got);
    out.hash = support::fnv1a(b, out.hash);
    out.bytes += got;
    std::size_t from = 0;
    while (from < b.size()) {
      const auto nl = b.find('\n', from);
      const std::string_view part =
          b.substr(from, nl == std::string_view::npos ? b.size() - from : nl - from);
      line_bytes += part.size();
      any = any || !part.empty();
      // Beyond kMaxLine only the first bytes are still wanted, for the tail.
      if (line_bytes <= FileLines::kMaxLine)
        line.append(part);
      else if (line.size() > FileLines::kMaxTailLine)
        line.resize(FileLines::kMaxTailLine);
      else
        line.append(part.substr(0, FileLines::kMaxTailLine - line.size()));
      if (nl == std::string_view::npos) break;
      any = true;
      end_line();
      from = nl + 1;
    }
  }
  if (any) end_line();
  out.tail.assign(std::make_move_iterator(tail.begin()), std::make_move_iterator(tail.end()));
  return out;
}

}  // namespace manobra::batch::detail
