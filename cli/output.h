// How every subcommand writes an output file: through support::write_file_atomic (a temporary
// beside the target, renamed into place); a failure is one line on
// stderr naming the file and why, and what was there stays as it was.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace manobra::cli {

enum class Directories { Existing, Create };

/// Writes `bytes` to `path`; false (after "<who>: <path>: <why>" on stderr) when it cannot.
/// With Directories::Create (the result files of batch and bench) its directory is made first.
bool write_output(const std::filesystem::path& path, std::string_view bytes,
                  std::string_view who = "manobra", Directories dirs = Directories::Existing);

/// A mission's .log (its load diagnostics, `lines`). When it cannot be written and the mission
/// has no errors (`has_errors` false) nothing is lost: a warning on stderr, and true. Otherwise
/// as write_output.
bool write_mission_log(const std::filesystem::path& path, std::string_view lines, bool has_errors);

/// One file a command reads or writes, and what it is ("the trace", "the .log of m.mis").
struct NamedPath {
  std::string what;
  std::filesystem::path path;
};

/// Whether `a` and `b` name one file: by inode when both exist, else by their resolved paths.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// Outputs never clobber inputs: false (after one line on stderr) when an output is one of the
/// inputs (the same file, by inode when both exist, else the same path once resolved) or when
/// two outputs are the same file. Nothing is touched.
bool outputs_apart(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs,
                   std::string_view who = "manobra");

}  // namespace manobra::cli
