// Small text helpers shared by every module: identities, joins and escapes.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace manobra::support {

/// FNV-1a 64 of the bytes (spec, map and trace identities).
std::uint64_t fnv1a(std::string_view bytes);
/// `v` as 16 lowercase hex digits.
std::string hex64(std::uint64_t v);

/// The parts with `separator` between them.
std::string join(const std::vector<std::string>& parts, std::string_view separator);

/// Text safe inside XML/SVG/HTML element content and attribute values: & < > " ' escaped,
/// control characters XML 1.0 does not allow (all below 0x20 but tab, newline, return) dropped.
std::string xml_escape(std::string_view text);

}  // namespace manobra::support
