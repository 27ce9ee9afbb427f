// Request bodies: JSON objects with known fields, every refusal naming its place.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

namespace manobra::service::detail {

/// A refusal as the API answers it: `{"error": error, "detail": detail}` with `status`.
struct ApiError {
  int status = 400;
  std::string error;
  std::string detail;
};

/// The body as a JSON object whose keys are all in `fields`: 400 with the line and column of
/// malformed JSON, 400 naming every unknown field.
tl::expected<nlohmann::json, ApiError> parse_object(std::string_view body,
                                                    std::initializer_list<std::string_view> fields);

/// The optional field `key` of `body` as a string / number / boolean; an error naming it when
/// it has another type. `fallback` when absent.
tl::expected<std::string, ApiError> text_field(const nlohmann::json& body, const char* key,
                                               std::string fallback = {});
tl::expected<double, ApiError> number_field(const nlohmann::json& body, const char* key,
                                            double fallback);

}  // namespace manobra::service::detail
