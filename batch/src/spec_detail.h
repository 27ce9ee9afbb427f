// Shared by the spec parser's files: located errors over yaml-cpp nodes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "manobra/batch/spec.h"

namespace manobra::batch::detail {

/// Upper bounds of a spec's times (as a mission's own) and memory limits (1 PiB).
constexpr double kMaxSeconds = 1e9;
constexpr std::uint64_t kMaxMemoryMib = std::uint64_t{1} << 30;

struct SpecReader {
  std::string file;
  std::filesystem::path base;
  std::vector<SpecError> errors;

  void error(const YAML::Node& at, std::string message);
  void error(const YAML::Mark& at, std::string message);

  /// Each key of `map` must be one of `allowed` (an error names the others).
  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                  const std::string& what);

  std::optional<std::string> text(const YAML::Node& n, const std::string& what);
  std::optional<double> number(const YAML::Node& n, const std::string& what);
  std::optional<double> positive(const YAML::Node& n, const std::string& what);
  std::optional<bool> boolean(const YAML::Node& n, const std::string& what);
  std::optional<std::uint64_t> unsigned_int(const YAML::Node& n, const std::string& what);
  std::vector<std::string> texts(const YAML::Node& n, const std::string& what);
  /// An existing file, relative to `base`; returned absolute and normal.
  std::optional<std::string> existing_file(const YAML::Node& n, const std::string& what);
};

/// Case fields over `defaults` (already parsed).
Case parse_case(SpecReader& r, const YAML::Node& node, const Case& defaults, bool is_defaults);

}  // namespace manobra::batch::detail
