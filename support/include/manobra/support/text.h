// Small text helpers shared by every module: identities, joins and escapes.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace manobra::support {

/// FNV-1a 64's offset basis: the hash of no bytes.
constexpr std::uint64_t kFnv1aBasis = 0xcbf29ce484222325ull;
/// FNV-1a 64 of the bytes (spec, map and trace identities).
std::uint64_t fnv1a(std::string_view bytes);
/// The same, going on from the hash `h` of the bytes before them: a file hashed block by block.
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h);
/// A fast 64-bit hash of bulk bytes (a map file, a prepared world's payload): four lanes of
/// 64-bit multiply-rotate over 32-byte stripes, then a final avalanche. Not cryptographic; the
/// same bytes give the same value on every platform.
std::uint64_t hash64(std::string_view bytes);
/// `v` as 16 lowercase hex digits.
std::string hex64(std::uint64_t v);

/// The parts with `separator` between them.
std::string join(const std::vector<std::string>& parts, std::string_view separator);

/// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing
/// above U+10FFFF).
bool is_utf8(std::string_view text);

/// The one policy for bytes that are not UTF-8, in every text output (logs, diagnostics, the
/// terminal, traces, JSON, XML, CSV, the bench log and database): each byte that does not begin
/// a well-formed sequence is written as the four characters \xHH (uppercase hex); everything
/// else is kept as it is. In JSON the backslash is escaped as JSON escapes it, so a reader sees
/// the same four characters. `text` comes back unchanged when it is UTF-8.
std::string escape_non_utf8(std::string_view text);

/// Text safe inside XML/SVG/HTML element content and attribute values: & < > " ' escaped,
/// control characters XML 1.0 does not allow (all below 0x20 but tab, newline, return) dropped,
/// bytes that are not UTF-8 escaped as escape_non_utf8 does.
std::string xml_escape(std::string_view text);

}  // namespace manobra::support
