// Reading and writing whole files safely.
//
// Reading: only regular files (a FIFO, a device or a directory is refused before it is opened
// for reading, so nothing blocks or reads without end), and at most `max_bytes` (an error names
// the size and the bound instead of running out of memory).
// Writing: every output goes through write_file_atomic — written to a temporary in the same
// directory, flushed to disk and renamed over the target — so a failed write never destroys
// what was there, and a reader never sees half a file. A target that exists and is not a regular
// file is refused, never removed or written through.
//
// Thread-safety: each call is independent; two calls on one target race as two processes would
// (the last rename wins, neither file is torn).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

namespace manobra::support {

/// 64 MiB: the bound of every text input (specs, vehicles, scenarios, points) unless told.
constexpr std::uint64_t kMaxTextFileBytes = std::uint64_t{64} << 20;

struct FileError {
  std::string path;
  std::string message;  ///< e.g. "cannot open: No such file or directory", "not a regular file"
};

/// "path: message".
std::string format_file_error(const FileError& e);

/// The whole file, or why not: missing, unreadable, not a regular file, larger than `max_bytes`.
tl::expected<std::string, FileError> read_file(const std::filesystem::path& path,
                                               std::uint64_t max_bytes = kMaxTextFileBytes);

/// Refuses a path that exists and is not a regular file (nothing is touched).
tl::expected<void, FileError> check_output_path(const std::filesystem::path& path);

/// Writes `bytes` to `path` through a temporary in the same directory (fsync, then rename).
/// On failure the temporary is removed and whatever was at `path` stays as it was.
tl::expected<void, FileError> write_file_atomic(const std::filesystem::path& path,
                                                std::string_view bytes);

/// A temporary beside `path` for writers that cannot hand over their bytes (a database, a
/// drawing library): create it, write to temporary(), then commit() renames it into place.
/// Destroyed without commit(), it removes the temporary.
class AtomicFile {
 public:
  static tl::expected<AtomicFile, FileError> create(const std::filesystem::path& path);
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  /// fsync the temporary, rename it over the target.
  tl::expected<void, FileError> commit();

 private:
  AtomicFile(std::filesystem::path target, std::filesystem::path temporary)
      : target_(std::move(target)), temporary_(std::move(temporary)) {}
  std::filesystem::path target_;
  std::filesystem::path temporary_;
};

}  // namespace manobra::support
