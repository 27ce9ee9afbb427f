// Internal: the diagnostics of one load, collected as the walk finds them and handed over in
// file order. The builder and its parts report into one sink. What it keeps is bounded: so many
// a load and so many a file, each message one short line (long quoted texts are cut), and an
// element's include chain is an index, made into locations only for what is handed over.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "manobra/mission/diagnostics.h"

namespace manobra::mission::lang {

/// Where an element stood, for errors found once every maneuver is known.
struct Origin {
  std::uint64_t ordinal = 0;  ///< elements walked before it, all files, every inclusion
  std::uint32_t chain = 0;    ///< its include chain (IncludeExpander::chain)
};

/// Quoted texts longer than this many bytes are cut in messages ("…" marks the cut).
constexpr std::size_t kMaxQuoted = 64;
/// A message longer than this many bytes is cut.
constexpr std::size_t kMaxMessage = 1024;

/// `message` with every quoted text of more than kMaxQuoted bytes cut, and the whole cut to
/// kMaxMessage bytes; never inside a UTF-8 sequence.
std::string clipped(std::string message);

class DiagnosticSink {
 public:
  DiagnosticSink(std::size_t max_diagnostics, std::size_t max_file_diagnostics)
      : max_(max_diagnostics), max_file_(max_file_diagnostics) {}

  /// Keeps a diagnostic found at the element `origin`. Past a file's limit, its further ones
  /// are counted for one closing line; past the load's limit, the first one over says so (CM)
  /// and the rest are dropped.
  void report(Origin origin, Code code, Location where, std::string message);

  /// Lines kept so far, a closing line of each file over its limit included.
  std::size_t size() const { return diags_.size() + notes_.size(); }
  bool empty() const { return diags_.empty() && notes_.empty(); }
  /// The limit was reached: nothing more is kept.
  bool capped() const { return capped_; }

  /// The diagnostics by the ordinal of their element (stable: as reported within one), then a
  /// line for each file that had more than it shows. `chain` makes an include chain's locations.
  Diagnostics take_in_order(const std::function<std::vector<Location>(std::uint32_t)>& chain);

 private:
  struct Kept {
    Diagnostic d;  ///< included_from still empty
    Origin origin;
  };
  /// The first error of a file not shown, and how many there were.
  struct Note {
    Location where;
    std::uint32_t chain;
    std::size_t count;
  };
  std::size_t max_, max_file_;
  std::vector<Kept> diags_;
  std::vector<Note> notes_;
  struct FileCount {
    std::size_t kept = 0;
    std::size_t note = SIZE_MAX;  ///< its notes_ entry, once over its limit
  };
  std::unordered_map<std::string, FileCount> files_;
  bool capped_ = false;
};

}  // namespace manobra::mission::lang
