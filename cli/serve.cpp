// manobra serve [--listen HOST:PORT] [--root DIR] [--maps DIR] [--store FILE] [--token-file FILE]
// [--max-runs N] [--plugin LIB]…: the service (docs/service.md). Prints its URL (with the token)
// and serves until SIGINT or SIGTERM.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "commands.h"
#include "interrupt.h"
#include "manobra/service/service.h"
#include "plugins.h"

namespace manobra::cli {

namespace {

struct ServeArgs {
  std::string listen = "127.0.0.1:8470";
  std::string root = ".";
  std::string maps = "maps";
  std::string store = "manobra-serve.db";
  std::string token_file;
  std::string web;
  unsigned max_runs = 4;
  double wall_limit = 3600;
  std::uint64_t memory_mib = 4096;
  double heartbeat = 15;
  std::vector<std::string> plugins;
};

/// This program's own file, for the children (`manobra run`, `manobra check`).
std::string own_executable() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

int serve(const ServeArgs& a) {
  service::ServiceOptions o;
  const auto colon = a.listen.rfind(':');
  unsigned long port = 0;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no port");
    std::size_t used = 0;
    port = std::stoul(a.listen.substr(colon + 1), &used);
    if (used != a.listen.size() - colon - 1 || port > 65535) throw std::out_of_range("port");
  } catch (const std::exception&) {
    std::cerr << "manobra: --listen " << a.listen << ": give HOST:PORT (PORT 0: any free one)\n";
    return 2;
  }
  o.host = a.listen.substr(0, colon);
  o.port = static_cast<std::uint16_t>(port);
  o.root = a.root;
  o.maps = a.maps;
  o.store = a.store;
  o.token_file = a.token_file;
  o.max_runs = a.max_runs;
  o.wall_limit = a.wall_limit;
  o.memory_mib = a.memory_mib;
  o.heartbeat = a.heartbeat;
  o.executable = own_executable();
  o.web =
      a.web.empty() ? service::default_web_directory(o.executable) : std::filesystem::path(a.web);
  for (const auto& p : a.plugins) o.plugins.push_back(std::filesystem::absolute(p).string());
  std::signal(SIGPIPE, SIG_IGN);
  // Taken before any thread starts, so that every thread of the service has them blocked.
  std::atomic<service::Service*> target{nullptr};
  std::atomic<bool> early{false};
  StopOnSignal on_signal([&] {
    early.store(true);
    if (auto* s = target.load()) s->request_stop();
  });
  auto created = service::Service::create(std::move(o));
  if (!created) {
    std::cerr << "manobra: " << created.error() << '\n';
    return 1;
  }
  service::Service& s = **created;
  target.store(&s);
  if (early.load()) s.request_stop();
  std::cout << "manobra serve: listening on port " << s.port() << '\n'
            << "open " << s.url() << std::endl;
  s.run();
  std::cout << "manobra serve: stopped" << std::endl;
  return 0;
}

}  // namespace

Runner setup_serve(CLI::App& sub) {
  auto args = std::make_shared<ServeArgs>();
  sub.add_option("--listen", args->listen, "address and port (port 0: any free one)")
      ->type_name("HOST:PORT")
      ->capture_default_str();
  sub.add_option("--root", args->root, "missions are read only from under this directory")
      ->type_name("DIR")
      ->capture_default_str();
  sub.add_option("--maps", args->maps, "maps, vehicles and points only from under this directory")
      ->type_name("DIR")
      ->capture_default_str();
  sub.add_option("--store", args->store, "the runs' SQLite database (traces beside it in runs/)")
      ->type_name("FILE")
      ->capture_default_str();
  sub.add_option("--web", args->web, "the monitor's page (default: installed with manobra)")
      ->type_name("DIR");
  sub.add_option("--token-file", args->token_file, "write the access token here (mode 0600)")
      ->type_name("FILE");
  sub.add_option("--max-runs", args->max_runs, "runs at once (more are refused with 429)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1024u));
  sub.add_option("--wall-limit", args->wall_limit, "wall seconds a run may take")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 1e9));
  sub.add_option("--memory-limit", args->memory_mib,
                 "each run's address-space limit (MiB, 0: none)")
      ->capture_default_str();
  sub.add_option("--heartbeat", args->heartbeat, "seconds between event-stream heartbeats")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 3600.0));
  add_plugin_option(&sub, args->plugins);
  return [args] { return serve(*args); };
}

}  // namespace manobra::cli
