#include "manobra/service/service.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

#include "api.h"
#include "http.h"
#include "runs.h"
#include "store.h"

namespace manobra::service {

namespace fs = std::filesystem;
using namespace detail;

struct Service::Impl {
  ServiceOptions options;
  std::atomic<bool> stop{false};
  std::unique_ptr<Store> store;
  std::unique_ptr<Runs> runs;
  std::unique_ptr<LiveRuns> live;
  std::unique_ptr<HttpServer> server;
  ApiContext api;
};

namespace {

tl::expected<std::string, std::string> random_token() {
  unsigned char bytes[32];
  const int fd = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
  const bool ok = fd >= 0 && ::read(fd, bytes, sizeof bytes) == static_cast<ssize_t>(sizeof bytes);
  if (fd >= 0) ::close(fd);
  if (!ok) return tl::unexpected(std::string("cannot read /dev/urandom for the token"));
  std::string token;
  for (const unsigned char b : bytes) token += fmt::format("{:02x}", b);
  return token;
}

/// Writes the token readable by its owner only (never through a symbolic link).
tl::expected<void, std::string> write_token(const fs::path& file, const std::string& token) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0600);
  const std::string line = token + "\n";
  const bool ok = fd >= 0 && ::fchmod(fd, 0600) == 0 &&
                  ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  const std::string why = std::strerror(errno);
  if (fd >= 0) ::close(fd);
  if (!ok)
    return tl::unexpected(fmt::format("cannot write the token file {}: {}", file.string(), why));
  return {};
}

tl::expected<fs::path, std::string> directory(const fs::path& dir, const char* option) {
  std::error_code ec;
  const fs::path canonical = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(canonical, ec))
    return tl::unexpected(fmt::format("{} {}: not a directory", option, dir.string()));
  return canonical;
}

}  // namespace

fs::path default_web_directory(const std::string& executable) {
  std::error_code ec;
  const fs::path installed =
      fs::path(executable).parent_path().parent_path() / "share" / "manobra" / "web";
  if (!executable.empty() && fs::is_regular_file(installed / "index.html", ec)) return installed;
  const fs::path source = MANOBRA_WEB_SOURCE_DIR;
  if (fs::is_regular_file(source / "index.html", ec)) return source;
  return {};
}

Service::Service(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Service::~Service() {
  if (impl_->runs) impl_->runs->stop_all();
}

tl::expected<std::unique_ptr<Service>, std::string> Service::create(ServiceOptions o) {
  auto impl = std::make_unique<Impl>();
  const auto root = directory(o.root, "--root");
  if (!root) return tl::unexpected(root.error());
  const auto maps = directory(o.maps, "--maps");
  if (!maps) return tl::unexpected(maps.error());
  std::optional<fs::path> web;
  if (!o.web.empty()) {
    const auto dir = directory(o.web, "--web");
    if (!dir) return tl::unexpected(dir.error());
    web = *dir;
  }
  if (o.executable.empty()) return tl::unexpected(std::string("no manobra executable to run"));
  if (o.max_runs == 0) return tl::unexpected(std::string("--max-runs must be at least 1"));
  std::error_code ec;
  const fs::path store_file = fs::absolute(o.store, ec);
  const auto store_dir = directory(store_file.parent_path(), "--store's directory");
  if (!store_dir) return tl::unexpected(store_dir.error());
  if (o.token.empty()) {
    const auto token = random_token();
    if (!token) return tl::unexpected(token.error());
    o.token = *token;
  }
  auto store = Store::open(store_file);
  if (!store) return tl::unexpected(store.error());
  impl->store = std::move(*store);
  ApiContext& api = impl->api;
  api.host = o.host;
  api.token = o.token;
  api.root = *root;
  api.maps = *maps;
  if (web) api.web = *web;
  api.store_dir = *store_dir;
  api.plugins = o.plugins;
  api.executable = o.executable;
  api.heartbeat = o.heartbeat;
  api.memory_mib = o.memory_mib;
  api.store = impl->store.get();
  api.stop = &impl->stop;
  HttpLimits limits;
  limits.body = o.body_limit;
  limits.connections = o.max_connections;
  auto server =
      HttpServer::bind(o.host, o.port, limits, [&api](const Request& r) { return handle(api, r); });
  if (!server) return tl::unexpected(server.error());
  impl->server = std::move(*server);
  api.port = impl->server->port();
  if (!o.token_file.empty()) {
    if (auto w = write_token(o.token_file, o.token); !w) return tl::unexpected(w.error());
  }
  impl->runs = std::make_unique<Runs>(*impl->store, *store_dir, o.executable,
                                      RunLimits{o.max_runs, o.wall_limit, o.memory_mib, o.grace});
  api.runs = impl->runs.get();
  // Every active run's state, and the last reports of as many ended runs as a page lists.
  impl->live = std::make_unique<LiveRuns>(std::size_t{o.max_runs} + 64);
  api.live = impl->live.get();
  impl->options = std::move(o);
  return std::unique_ptr<Service>(new Service(std::move(impl)));
}

std::uint16_t Service::port() const {
  return impl_->api.port;
}

const std::string& Service::token() const {
  return impl_->api.token;
}

std::string Service::url() const {
  return fmt::format("http://{}:{}/#token={}", impl_->api.host, impl_->api.port, impl_->api.token);
}

void Service::run() {
  impl_->server->run(impl_->stop);
  impl_->runs->stop_all();
}

void Service::request_stop() {
  impl_->stop.store(true);
}

}  // namespace manobra::service
