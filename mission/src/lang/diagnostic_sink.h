// Internal: the diagnostics of one load, collected as the walk finds them and handed over in
// file order. The builder and its parts report into one sink. An element's include chain is an
// index, made into locations only for what is handed over.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "manobra/mission/diagnostics.h"

namespace manobra::mission::lang {

/// Where an element stood, for errors found once every maneuver is known.
struct Origin {
  std::uint64_t ordinal = 0;  ///< elements walked before it, all files, every inclusion
  std::uint32_t chain = 0;    ///< its include chain (IncludeExpander::chain)
};

class DiagnosticSink {
 public:
  explicit DiagnosticSink(std::size_t max_diagnostics) : max_(max_diagnostics) {}

  /// Keeps a diagnostic found at the element `origin`. Past the limit, the first one over says
  /// so (CM) and the rest are dropped.
  void report(Origin origin, Code code, Location where, std::string message);

  std::size_t size() const { return diags_.size(); }
  bool empty() const { return diags_.empty(); }
  /// The limit was reached: nothing more is kept.
  bool capped() const { return capped_; }

  /// The diagnostics by the ordinal of their element (stable: as reported within one). `chain`
  /// makes an include chain's locations.
  Diagnostics take_in_order(const std::function<std::vector<Location>(std::uint32_t)>& chain);

 private:
  struct Kept {
    Diagnostic d;  ///< included_from still empty
    Origin origin;
  };
  std::size_t max_;
  std::vector<Kept> diags_;
  bool capped_ = false;
};

}  // namespace manobra::mission::lang
