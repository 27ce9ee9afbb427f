#include "body.h"

#include <fmt/format.h>

#include <algorithm>

namespace manobra::service::detail {

namespace {

/// Line and column (1-based) of the byte at `offset`.
std::pair<std::size_t, std::size_t> place_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

tl::expected<nlohmann::json, ApiError> parse_object(
    std::string_view body, std::initializer_list<std::string_view> fields) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(body.begin(), body.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based position just past the offending byte.
    const auto [line, column] = place_of(body, e.byte == 0 ? 0 : e.byte - 1);
    std::string what = e.what();
    if (const auto at = what.find("; last read"); at != std::string::npos)
      what = what.substr(at + 2);
    return tl::unexpected(
        ApiError{400, "malformed JSON", fmt::format("line {}, column {}: {}", line, column, what)});
  }
  if (!j.is_object())
    return tl::unexpected(ApiError{400, "malformed request", "the body must be a JSON object"});
  std::string unknown;
  for (const auto& [key, value] : j.items()) {
    if (std::find(fields.begin(), fields.end(), key) != fields.end()) continue;
    unknown += (unknown.empty() ? "" : ", ") + ("\"" + key + "\"");
  }
  if (!unknown.empty())
    return tl::unexpected(ApiError{400, "unknown field", "unknown field(s): " + unknown});
  return j;
}

tl::expected<std::string, ApiError> text_field(const nlohmann::json& body, const char* key,
                                               std::string fallback) {
  const auto it = body.find(key);
  if (it == body.end() || it->is_null()) return fallback;
  if (!it->is_string())
    return tl::unexpected(ApiError{400, "bad field", fmt::format("\"{}\" must be a string", key)});
  return it->get<std::string>();
}

tl::expected<double, ApiError> number_field(const nlohmann::json& body, const char* key,
                                            double fallback) {
  const auto it = body.find(key);
  if (it == body.end() || it->is_null()) return fallback;
  if (!it->is_number())
    return tl::unexpected(ApiError{400, "bad field", fmt::format("\"{}\" must be a number", key)});
  return it->get<double>();
}

}  // namespace manobra::service::detail
