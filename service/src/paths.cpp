#include "paths.h"

#include <system_error>

namespace manobra::service::detail {

namespace fs = std::filesystem;

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool inside(const fs::path& root, const fs::path& p) {
  auto r = root.begin();
  auto q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (r->empty()) continue;  // a trailing separator
    if (q == p.end() || *q != *r) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> url_decode(std::string_view text, bool query) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '%') {
      if (i + 2 >= text.size()) return std::nullopt;
      const int hi = hex_digit(text[i + 1]), lo = hex_digit(text[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
    } else if (query && c == '+') {
      c = ' ';
    }
    if (c == '\0') return std::nullopt;
    out += c;
  }
  return out;
}

tl::expected<fs::path, PathRefusal> confined_file(const fs::path& root, std::string_view rel) {
  if (rel.empty() || rel.front() == '/' || rel.find('\0') != std::string_view::npos)
    return tl::unexpected(PathRefusal::Escapes);
  const fs::path given{std::string(rel)};
  for (const auto& part : given)
    if (part == "..") return tl::unexpected(PathRefusal::Escapes);
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(root / given, ec);
  if (ec || !inside(root, resolved)) return tl::unexpected(PathRefusal::Escapes);
  if (!fs::is_regular_file(resolved, ec)) return tl::unexpected(PathRefusal::NotFound);
  return resolved;
}

}  // namespace manobra::service::detail
