#include "output.h"

#include <iostream>
#include <system_error>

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

bool write_mission_log(const std::filesystem::path& path, std::string_view lines, bool has_errors) {
  if (has_errors) return write_output(path, lines);
  if (const auto written = support::write_file_atomic(path, lines); !written)
    std::cerr << "manobra: warning: " << support::format_file_error(written.error())
              << " (no load errors to record there)\n";
  return true;
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) {
    const bool same = std::filesystem::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const auto resolved = [](const std::filesystem::path& p) {
    std::error_code e;
    auto r = std::filesystem::weakly_canonical(std::filesystem::absolute(p, e), e);
    return e ? p.lexically_normal() : r;
  };
  return resolved(a) == resolved(b);
}

bool outputs_apart(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs,
                   std::string_view who) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    for (const NamedPath& in : inputs) {
      if (!same_file(out.path, in.path)) continue;
      std::cerr << who << ": " << out.what << " (" << out.path.string() << ") would overwrite "
                << in.what << " (" << in.path.string() << "); refusing\n";
      return false;
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (!same_file(out.path, outputs[j].path)) continue;
      std::cerr << who << ": " << outputs[j].what << " and " << out.what
                << " would both be written to " << out.path.string()
                << "; give them different paths\n";
      return false;
    }
  }
  return true;
}

}  // namespace manobra::cli
