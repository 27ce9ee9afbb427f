// The located reader every spec and settings file goes through (batch and bench specs,
// vehicles, scenarios): typed values out of a located tree, each refusal an error at the node's
// file:line:col, every error of a file collected in one pass (as the mission loader does).
//
// Thread-safety: one Reader per file being read; not shared.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/support/located.h"
#include "manobra/support/tree.h"

namespace manobra::support {

/// A scalar read as YAML reads a number (".inf" and "1e3" included); nullopt when it is not one.
std::optional<double> decode_number(std::string_view scalar);
/// A scalar read as YAML reads a boolean (true/false, yes/no, on/off …).
std::optional<bool> decode_boolean(std::string_view scalar);

class Reader {
 public:
  /// `base` resolves relative paths (existing_file).
  explicit Reader(std::string file, std::filesystem::path base = {})
      : file_(std::move(file)), base_(std::move(base)) {}

  const std::string& file() const { return file_; }
  const std::filesystem::path& base() const { return base_; }
  const LocatedErrors& errors() const { return errors_; }
  LocatedErrors take_errors() { return std::move(errors_); }
  bool ok() const { return errors_.empty(); }

  void error(Mark at, std::string message);
  void error(const Node& at, std::string message) { error(at.mark(), std::move(message)); }
  /// Errors of another reader of this file (a parse, a nested part), in order.
  void add(LocatedErrors errors);

  /// Each key of `map` must be one of `allowed`; an error names the unknown key and the known
  /// ones: "unknown key "k" in <what> (known: a, b)". False when one was unknown.
  bool check_keys(const Node& map, const std::vector<std::string_view>& allowed,
                  std::string_view what);

  /// "<what> must be a non-empty text".
  std::optional<std::string> text(const Node& n, std::string_view what);
  /// A finite number: "<what> must be a number".
  std::optional<double> number(const Node& n, std::string_view what);
  /// A number > 0: "<what> must be greater than 0 (got …)".
  std::optional<double> positive(const Node& n, std::string_view what);
  /// "<what> must be true or false".
  std::optional<bool> boolean(const Node& n, std::string_view what);
  /// Decimal digits only: "<what> must be a whole number ≥ 0 (got "…")".
  std::optional<std::uint64_t> unsigned_int(const Node& n, std::string_view what);
  /// A text or a list of texts.
  std::vector<std::string> texts(const Node& n, std::string_view what);
  /// A list of exactly `count` numbers: "<what> must be a list of N numbers [<form>]".
  std::optional<std::vector<double>> numbers(const Node& n, std::size_t count,
                                             std::string_view what, std::string_view form);
  /// An existing file relative to base(); returned absolute and normal.
  std::optional<std::string> existing_file(const Node& n, std::string_view what);

 private:
  std::string file_;
  std::filesystem::path base_;
  LocatedErrors errors_;
};

}  // namespace manobra::support
