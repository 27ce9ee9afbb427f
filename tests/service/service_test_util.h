// Shared by the service's tests: a `manobra serve` child on an ephemeral port and a raw HTTP
// client over loopback (raw, so that a test can send what a well-behaved client never would).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "child.h"
#include "temp_dir.h"

namespace manobra::service::test {

namespace fs = std::filesystem;
using manobra::test::slurp;
using manobra::test::TempDir;
using manobra::test::wait_until;
using manobra::test::write_file;
using nlohmann::json;

struct Http {
  int status = 0;
  std::map<std::string, std::string> headers;  ///< names in lower case
  std::string body;
  json body_json() const { return json::parse(body, nullptr, false); }
};

/// A connected loopback socket (-1 when it cannot connect), reads bounded by 30 s.
inline int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const timeval tv{30, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

inline bool send_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

/// Reads until the peer closes, or `enough` says so (it sees all read so far).
inline std::string read_until(int fd, const std::function<bool(const std::string&)>& enough = {}) {
  std::string all;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    all.append(buf, static_cast<std::size_t>(n));
    if (enough && enough(all)) break;
  }
  return all;
}

inline Http parse_response(const std::string& raw) {
  Http h;
  const auto end = raw.find("\r\n\r\n");
  const std::string head = raw.substr(0, end);
  h.body = end == std::string::npos ? "" : raw.substr(end + 4);
  std::size_t line_end = head.find("\r\n");
  const std::string status_line = head.substr(0, line_end);
  if (status_line.size() > 12) h.status = std::stoi(status_line.substr(9, 3));
  while (line_end != std::string::npos) {
    const std::size_t from = line_end + 2;
    line_end = head.find("\r\n", from);
    const std::string line = head.substr(from, line_end - from);
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string name = line.substr(0, colon);
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    h.headers[name] = line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return h;
}

/// One request's bytes: `headers` are whole lines ("Name: value"), Host and Content-Length
/// added unless a test gives them (`host` empty: no Host header at all).
inline std::string request_text(const std::string& method, const std::string& target,
                                const std::string& host, const std::vector<std::string>& headers,
                                const std::string& body) {
  std::string r = method + " " + target + " HTTP/1.1\r\n";
  if (!host.empty()) r += "Host: " + host + "\r\n";
  for (const auto& h : headers) r += h + "\r\n";
  if (!body.empty() || method == "POST")
    r += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  r += "Connection: close\r\n\r\n" + body;
  return r;
}

/// `manobra serve` on 127.0.0.1 and an ephemeral port, its store and token in `dir`.
class Served {
 public:
  Served(const fs::path& dir, std::vector<std::string> extra = {}, const std::string& root = "",
         const std::string& maps = "")
      : dir_(dir) {
    std::vector<std::string> argv{
        MANOBRA_EXE,    "serve",
        "--listen",     "127.0.0.1:0",
        "--root",       root.empty() ? std::string(MANOBRA_SOURCE_DIR "/missions") : root,
        "--maps",       maps.empty() ? std::string(MANOBRA_SOURCE_DIR "/maps") : maps,
        "--store",      (dir / "runs.db").string(),
        "--token-file", (dir / "token").string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    output_ = dir / ("serve-" + std::to_string(++start_count()) + ".out");
    manobra::test::ChildOptions options;
    options.output = output_;
    child_ = std::make_unique<manobra::test::Child>(argv, options);
    const std::regex listening("listening on port ([0-9]+)");
    wait_until(
        [&] {
          std::smatch m;
          const std::string out = slurp(output_);
          if (!std::regex_search(out, m, listening)) return false;
          port_ = std::stoi(m[1]);
          return true;
        },
        30);
    token_ = slurp(dir / "token");
    if (!token_.empty() && token_.back() == '\n') token_.pop_back();
  }
  ~Served() {
    if (child_) child_->finish(SIGTERM, 20);
  }

  int port() const { return port_; }
  const std::string& token() const { return token_; }
  std::string host() const { return "127.0.0.1:" + std::to_string(port_); }
  std::string output() const { return slurp(output_); }
  manobra::test::Child& child() { return *child_; }
  /// Kills the service now (SIGKILL), as a crash would.
  void kill() {
    child_->finish(SIGKILL, 10);
    child_.reset();
  }
  manobra::test::ChildExit stop(int sig) {
    const auto e = child_->finish(sig, 20);
    child_.reset();
    return e;
  }

  /// A request with the token (unless `auth` is false) and the right Host.
  Http call(const std::string& method, const std::string& target, const std::string& body = "",
            std::vector<std::string> headers = {}, bool auth = true) const {
    if (auth) headers.push_back("Authorization: Bearer " + token_);
    return raw(request_text(method, target, host(), headers, body));
  }
  Http raw(const std::string& bytes) const {
    const int fd = connect_to(port_);
    if (fd < 0) return {};
    send_all(fd, bytes);
    const std::string all = read_until(fd);
    ::close(fd);
    return parse_response(all);
  }
  /// Submits a run; its id (-1 when not accepted).
  std::int64_t submit(const json& body) const {
    const Http h = call("POST", "/api/v1/runs", body.dump());
    if (h.status != 201) return -1;
    return h.body_json().value("id", std::int64_t{-1});
  }
  json run(std::int64_t id) const {
    return call("GET", "/api/v1/runs/" + std::to_string(id)).body_json();
  }
  /// Waits (at most `seconds`) until the run has left queued, running and paused; its last state.
  std::string wait_ended(std::int64_t id, double seconds = 60) const {
    std::string state;
    wait_until(
        [&] {
          state = run(id).value("state", "");
          return state != "queued" && state != "running" && state != "paused";
        },
        seconds);
    return state;
  }

 private:
  fs::path dir_, output_;
  std::unique_ptr<manobra::test::Child> child_;
  int port_ = -1;
  std::string token_;
  /// How many servers this test process started (each gets its own output file).
  static int& start_count() {
    static int count = 0;
    return count;
  }
};

/// A mission of one action (`wait` by default) that then ends.
inline std::string one_action(const std::string& action, const std::string& params = "") {
  return "<MMAN=\"a\">\n  <MAC=\"" + action + "\"" + params +
         "></MAC>\n  <TTRANS=\"done\" JPM=\"END\">\n  <TTRANS=\"failed\" JPM=\"END\">\n</MMAN>\n";
}

}  // namespace manobra::service::test
