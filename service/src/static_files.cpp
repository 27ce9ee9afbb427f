// The monitor's page: GET / and GET /web/… from the web directory, without the token (the files
// hold no secret; every API request and stream still needs it). Confined like every other path a
// request names (docs/service.md, "Threat model"), by type and size.
#include <system_error>

#include "api.h"
#include "manobra/support/files.h"
#include "paths.h"

namespace manobra::service::detail {

namespace fs = std::filesystem;

namespace {

/// The largest file served: the biggest library module is a few MiB.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{16} << 20;

struct Kind {
  std::string_view extension, content_type;
};
constexpr Kind kKinds[] = {
    {".html", "text/html; charset=utf-8"},
    {".js", "text/javascript; charset=utf-8"},
    {".mjs", "text/javascript; charset=utf-8"},
    {".css", "text/css; charset=utf-8"},
    {".json", "application/json"},
    {".wasm", "application/wasm"},
    {".svg", "image/svg+xml"},
    {".png", "image/png"},
    {".ico", "image/x-icon"},
};

std::optional<std::string_view> content_type_of(const fs::path& file) {
  const std::string ext = file.extension().string();
  for (const auto& k : kKinds)
    if (ext == k.extension) return k.content_type;
  return std::nullopt;
}

Reply refused(int status, std::string error, std::string detail) {
  return error_reply({status, std::move(error), std::move(detail)});
}

}  // namespace

std::optional<Reply> static_reply(const ApiContext& api, const Request& req,
                                  const std::vector<std::string>& s) {
  if (api.web.empty() || req.method != "GET") return std::nullopt;
  const bool index = s.size() == 1 && s[0].empty();
  if (!index && (s.size() < 2 || s[0] != "web")) return std::nullopt;
  std::string rel = index ? "index.html" : "";
  for (std::size_t i = 1; !index && i < s.size(); ++i) {
    // Hidden files (".git", ".env") are not part of the page; ".." is refused below.
    if (s[i].empty() || (s[i].front() == '.' && s[i] != ".."))
      return refused(404, "not found", "no such file of the page");
    rel += (i > 1 ? "/" : "") + s[i];
  }
  const auto file = confined_file(api.web, rel);
  if (!file && file.error() == PathRefusal::Escapes)
    return refused(403, "path outside the root", "the file leaves the page's directory");
  if (!file) return refused(404, "not found", "no such file of the page");
  const auto type = content_type_of(*file);
  if (!type) return refused(404, "not found", "not a kind of file the page is made of");
  std::error_code ec;
  const auto bytes = fs::file_size(*file, ec);
  if (ec || bytes > kMaxFileBytes)
    return refused(403, "file too big", "the page's files are at most 16 MiB");
  const auto text = support::read_file(*file, kMaxFileBytes);
  if (!text) return refused(404, "not found", "the file cannot be read");
  Reply r;
  r.content_type = std::string(*type);
  r.body = *text;
  r.headers.push_back({"Cache-Control", "no-cache"});
  r.headers.push_back({"X-Content-Type-Options", "nosniff"});
  r.headers.push_back({"X-Frame-Options", "DENY"});
  r.headers.push_back({"Referrer-Policy", "no-referrer"});
  return r;
}

}  // namespace manobra::service::detail
