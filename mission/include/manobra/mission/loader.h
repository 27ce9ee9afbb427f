// Loading a mission: files (through a FileSource, confined to the mission root), LFILE expansion,
// name resolution against a Registry, and every check of the language, reported as Diagnostics.
//
// Thread-safety: the load functions are reentrant; they only read the Registry and the source.
// A FileSource is used from the loading thread only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "manobra/mission/diagnostics.h"
#include "manobra/mission/model.h"
#include "manobra/mission/registry.h"

namespace manobra::mission {

enum class ReadStatus { Ok, NotFound, Unreadable, TooLarge, Escapes };

struct ReadResult {
  ReadStatus status = ReadStatus::NotFound;
  std::string text;  ///< the file's bytes when Ok (and not lent)
  /// Instead of `text`, when Ok: the source's own bytes, lent without a copy. They must stay
  /// unchanged until the load that read them returns (the model copies what it keeps).
  std::optional<std::string_view> lent;
  std::string detail;  ///< why not, for the message (e.g. the system's error text)
};

/// Where mission files come from. Paths are relative to the mission root, '/'-separated and
/// already normalised by the loader (no "." or ".." parts, never absolute).
class FileSource {
 public:
  virtual ~FileSource() = default;
  /// Reads at most `max_bytes`; a larger file is TooLarge.
  virtual ReadResult read(const std::string& path, std::size_t max_bytes) const = 0;
};

/// Files of a directory on disk; refuses anything that resolves (through symbolic links too)
/// outside it.
class DirectorySource final : public FileSource {
 public:
  explicit DirectorySource(std::filesystem::path root);
  ReadResult read(const std::string& path, std::size_t max_bytes) const override;

 private:
  std::filesystem::path root_;  ///< canonical
};

/// Files held in memory, for tests and fuzzers. read() lends the held text (no copy): do not
/// add() while a load reads from it.
class MemorySource final : public FileSource {
 public:
  void add(std::string path, std::string text) { files_[std::move(path)] = std::move(text); }
  ReadResult read(const std::string& path, std::size_t max_bytes) const override;

 private:
  std::map<std::string, std::string, std::less<>> files_;
};

/// Resource limits: generous for real missions, small enough that no input exhausts memory or
/// the stack. Exceeding one is a <CM>.
struct LoadLimits {
  std::size_t max_file_bytes = 64u << 20;    ///< one file
  std::size_t max_total_bytes = 256u << 20;  ///< all files of a mission together
  std::size_t max_elements = 4'000'000;      ///< tags and entries, all files together
  std::uint32_t max_depth = 128;             ///< nesting of elements, across included files
  std::uint32_t max_include_depth = 16;      ///< LFILE within LFILE
  std::uint32_t max_attributes = 256;        ///< per tag
  std::size_t max_diagnostics = 1000;        ///< loading stops reporting beyond this
  std::size_t max_file_diagnostics = 100;    ///< one file's, then a line counting the rest
};

struct LoadOptions {
  LoadLimits limits;
  /// The top file's name in diagnostics (default: its path as given to the load function).
  std::string display_name;
};

enum class LoadStatus { Ok, Failed };

struct LoadResult {
  LoadStatus status = LoadStatus::Failed;
  std::optional<MissionModel> mission;  ///< set exactly when status is Ok
  Diagnostics diagnostics;              ///< empty when status is Ok
};

/// Loads the mission whose top file is `top` (root-relative) in `files`.
LoadResult load_mission(const FileSource& files, std::string_view top, const Registry& registry,
                        const LoadOptions& options = {});

/// Loads a file from disk. The mission root is `root`, or the file's directory when not given;
/// the file itself must lie inside the root.
LoadResult load_mission_file(const std::filesystem::path& file, const Registry& registry,
                             const std::optional<std::filesystem::path>& root = std::nullopt,
                             const LoadOptions& options = {});

/// Loads a mission held in memory as the single file `name` (LFILE finds nothing else).
LoadResult load_mission_text(std::string_view text, const Registry& registry,
                             std::string name = "mission.mis", const LoadOptions& options = {});

}  // namespace manobra::mission
