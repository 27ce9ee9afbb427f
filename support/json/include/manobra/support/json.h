// support's nlohmann seam: JSON text written with the one policy for bytes that are not UTF-8
// (support/text.h), so that a file name or a child's output cut mid-character never aborts a
// writer and the text stays valid JSON. Internal: not installed, linked PRIVATE by the modules
// that write JSON, so nlohmann stays out of every public header.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "manobra/support/text.h"

namespace manobra::support {

/// `j` with every string and key passed through escape_non_utf8.
inline nlohmann::json escape_json_strings(nlohmann::json j) {
  if (j.is_string()) {
    auto& s = j.get_ref<std::string&>();
    if (!is_utf8(s)) s = escape_non_utf8(s);
  } else if (j.is_array()) {
    for (auto& e : j) e = escape_json_strings(std::move(e));
  } else if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [key, value] : j.items()) out[escape_non_utf8(key)] = escape_json_strings(value);
    return out;
  }
  return j;
}

/// `j` as JSON text (`indent` as nlohmann's dump: -1 for one line), bytes that are not UTF-8
/// escaped as \xHH inside the strings.
inline std::string dump_json(const nlohmann::json& j, int indent = 2) {
  return escape_json_strings(j).dump(indent);
}

}  // namespace manobra::support
