// How every subcommand writes an output file: through support::write_file_atomic (a temporary
// beside the target, renamed into place); a failure is one line on
// stderr naming the file and why, and what was there stays as it was.
#pragma once

#include <filesystem>
#include <string_view>

namespace manobra::cli {

enum class Directories { Existing, Create };

/// Writes `bytes` to `path`; false (after "<who>: <path>: <why>" on stderr) when it cannot.
/// With Directories::Create (the result files of batch and bench) its directory is made first.
bool write_output(const std::filesystem::path& path, std::string_view bytes,
                  std::string_view who = "manobra", Directories dirs = Directories::Existing);

}  // namespace manobra::cli
