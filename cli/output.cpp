#include "output.h"

#include <iostream>

#include "manobra/support/files.h"

namespace manobra::cli {

bool write_output(const std::filesystem::path& path, std::string_view bytes, std::string_view who,
                  Directories dirs) {
  std::error_code ec;
  if (const auto dir = path.parent_path(); dirs == Directories::Create && !dir.empty())
    std::filesystem::create_directories(dir, ec);
  const auto written = support::write_file_atomic(path, bytes);
  if (!written) {
    std::cerr << who << ": " << support::format_file_error(written.error()) << '\n';
    return false;
  }
  return true;
}

}  // namespace manobra::cli
