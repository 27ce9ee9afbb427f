// What a request names on disk: decoded, then confined to a root (docs/service.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

namespace manobra::service::detail {

/// Percent-decodes one URL component ('+' is a space in a query); nullopt for a malformed
/// escape or a NUL byte.
std::optional<std::string> url_decode(std::string_view text, bool query = false);

enum class PathRefusal { Escapes, NotFound };

/// `rel`, a '/'-separated path relative to `root` (canonical), as the existing regular file it
/// names: refused as Escapes when it is empty, absolute, has a NUL or a ".." part, or resolves
/// (through symbolic links too) outside `root`; NotFound when there is no such regular file.
tl::expected<std::filesystem::path, PathRefusal> confined_file(const std::filesystem::path& root,
                                                               std::string_view rel);

}  // namespace manobra::service::detail
