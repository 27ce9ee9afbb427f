// The autonomy service (`manobra serve`): an HTTP server on one address that takes missions,
// runs each in its own supervised `manobra run` child, streams their traces as Server-Sent
// Events and keeps every run in a SQLite store (docs/service.md).
//
// Thread-safety: create() and run() from one thread; request_stop() from any thread (also from
// a signal watcher). The library never prints: the caller shows url().
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <tl/expected.hpp>
#include <vector>

namespace manobra::service {

struct ServiceOptions {
  std::string host = "127.0.0.1";     ///< the listen address (an IP address)
  std::uint16_t port = 8470;          ///< 0: an ephemeral port (see Service::port)
  std::filesystem::path root;         ///< missions are read only from under here
  std::filesystem::path maps;         ///< maps, vehicles and points files only from under here
  std::filesystem::path web;          ///< the monitor's page, served at / (empty: none)
  std::filesystem::path store;        ///< the SQLite database; traces in runs/ beside it
  std::string token;                  ///< empty: 32 random bytes from /dev/urandom, as hex
  std::filesystem::path token_file;   ///< the token is written here (mode 0600) when given
  unsigned max_runs = 4;              ///< runs queued or running at once; 429 beyond
  std::vector<std::string> plugins;   ///< handed to every child (`--plugin`)
  std::string executable;             ///< the manobra binary the children run
  double wall_limit = 3600;           ///< wall seconds a run may take before it is stopped
  std::uint64_t memory_mib = 4096;    ///< each child's address-space limit (0: none)
  double grace = 2.0;                 ///< seconds between SIGTERM and SIGKILL
  double heartbeat = 15.0;            ///< seconds between SSE heartbeats
  std::size_t body_limit = 1u << 20;  ///< bytes of a request body; 413 beyond
  unsigned max_connections = 64;      ///< connections at once; more are closed at once
};

/// Where the monitor's page is for the manobra binary at `executable`: installed beside it
/// (<exe dir>/../share/manobra/web), else the source tree's service/web of a build tree; empty
/// when neither holds an index.html.
std::filesystem::path default_web_directory(const std::string& executable);

class Service {
 public:
  /// Opens the store (runs left queued or running become `interrupted`), binds the address and
  /// writes the token file; the error says why it cannot.
  static tl::expected<std::unique_ptr<Service>, std::string> create(ServiceOptions options);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  std::uint16_t port() const;
  const std::string& token() const;
  /// http://HOST:PORT/#token=TOKEN (the page takes the token from the fragment).
  std::string url() const;

  /// Serves until request_stop(); then stops accepting, aborts the active runs (their traces
  /// end with mission_end), waits for them within their grace and closes the store.
  void run();
  void request_stop();

  struct Impl;

 private:
  explicit Service(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace manobra::service
