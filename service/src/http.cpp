#include "http.h"

#include <poll.h>
#include <sys/socket.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace manobra::service::detail {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using Tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

std::string_view status_text(int status) {
  const auto reason = http::obsolete_reason(static_cast<http::status>(status));
  return {reason.data(), reason.size()};
}

struct HttpServer::Impl {
  asio::io_context io;
  Tcp::acceptor acceptor{io};
  HttpLimits limits;
  Handler handler;
  const std::atomic<bool>* stop = nullptr;

  /// Open connections: their socket and the time by which what they wait for must be done.
  struct Connection {
    int fd = -1;
    Clock::time_point deadline = Clock::time_point::max();
    bool shut = false;
  };
  std::mutex mutex;
  std::condition_variable gone;
  std::map<std::uint64_t, Connection> connections;
  std::uint64_t next = 0;

  void set_deadline(std::uint64_t key, double seconds) {
    std::lock_guard lock(mutex);
    connections[key].deadline = seconds < 0
                                    ? Clock::time_point::max()
                                    : Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(seconds));
  }
  /// Shuts down (never closes: the owner does) the connections past their deadline, or all.
  void sweep(bool all) {
    std::lock_guard lock(mutex);
    const auto now = Clock::now();
    for (auto& [key, c] : connections) {
      if (c.shut || (!all && c.deadline > now)) continue;
      ::shutdown(c.fd, SHUT_RDWR);
      c.shut = true;
    }
  }
  void serve(Tcp::socket socket, std::uint64_t key);
};

namespace {

class SocketStream final : public Stream {
 public:
  SocketStream(HttpServer::Impl& server, Tcp::socket& socket, std::uint64_t key)
      : server_(server), socket_(socket), key_(key) {}
  bool write(std::string_view bytes) override {
    if (stopping()) return false;
    server_.set_deadline(key_, server_.limits.request_seconds);
    beast::error_code ec;
    asio::write(socket_, asio::buffer(bytes.data(), bytes.size()), ec);
    server_.set_deadline(key_, -1);
    return !ec;
  }
  bool stopping() const override { return server_.stop->load(); }

 private:
  HttpServer::Impl& server_;
  Tcp::socket& socket_;
  std::uint64_t key_;
};

std::string error_body(std::string_view error, std::string_view detail) {
  // Plain text only (no user bytes), so no JSON escaping is needed beyond what is written here.
  return std::string("{\"error\":\"") + std::string(error) + "\",\"detail\":\"" +
         std::string(detail) + "\"}";
}

void write_reply(Tcp::socket& socket, const Reply& reply, bool keep_alive, beast::error_code& ec) {
  http::response<http::string_body> res{static_cast<http::status>(reply.status), 11};
  res.set(http::field::content_type, reply.content_type);
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  for (const auto& [name, value] : reply.headers) res.set(name, value);
  res.body() = reply.body;
  res.keep_alive(keep_alive);
  res.prepare_payload();
  http::write(socket, res, ec);
}

bool is_parse_error(const beast::error_code& ec) {
  return ec.category() == http::make_error_code(http::error::bad_target).category() &&
         ec != http::error::end_of_stream && ec != http::error::partial_message;
}

}  // namespace

void HttpServer::Impl::serve(Tcp::socket socket, std::uint64_t key) {
  beast::flat_buffer buffer(limits.header + limits.body + 4096);
  for (;;) {
    set_deadline(key, limits.request_seconds);
    http::request_parser<http::string_body> parser;
    parser.header_limit(static_cast<std::uint32_t>(limits.header));
    parser.body_limit(limits.body);
    beast::error_code ec;
    http::read_header(socket, buffer, parser, ec);
    if (!ec && !parser.is_done()) {
      if (beast::iequals(parser.get()[http::field::expect], "100-continue")) {
        const std::string_view go = "HTTP/1.1 100 Continue\r\n\r\n";
        asio::write(socket, asio::buffer(go.data(), go.size()), ec);
      }
      if (!ec) http::read(socket, buffer, parser, ec);
    }
    set_deadline(key, -1);
    if (ec) {
      Reply r;
      r.status = 400;
      if (ec == http::error::body_limit) {
        r.status = 413;
        r.body = error_body("body too large", "a request body may have at most " +
                                                  std::to_string(limits.body) + " bytes");
      } else if (ec == http::error::header_limit) {
        r.status = 431;
        r.body = error_body("header too large", "the request's header is too large");
      } else if (is_parse_error(ec)) {
        r.body = error_body("malformed request", "not an HTTP/1.1 request");
      } else {
        break;  // the peer went away, or the watchdog closed it
      }
      beast::error_code ignored;
      write_reply(socket, r, false, ignored);
      break;
    }
    auto& req = parser.get();
    Request request;
    request.method = std::string(req.method_string());
    request.target = std::string(req.target());
    request.path = request.target.substr(0, request.target.find('?'));
    for (const auto& field : req) {
      std::string name(field.name_string());
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      request.headers[name] = std::string(field.value());
    }
    request.body = std::move(req.body());
    Reply reply;
    if (req.count(http::field::content_encoding) != 0) {
      reply.status = 415;
      reply.body = error_body("unsupported content encoding",
                              "request bodies are accepted only without Content-Encoding");
    } else {
      reply = handler(request);
    }
    if (reply.stream) {
      std::string head = "HTTP/1.1 " + std::to_string(reply.status) + " " +
                         std::string(status_text(reply.status)) +
                         "\r\nContent-Type: " + reply.content_type +
                         "\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n"
                         "Connection: close\r\n";
      for (const auto& [name, value] : reply.headers) head += name + ": " + value + "\r\n";
      head += "\r\n";
      SocketStream stream(*this, socket, key);
      if (stream.write(head)) reply.stream(stream);
      break;
    }
    const bool keep = req.keep_alive() && !stop->load();
    write_reply(socket, reply, keep, ec);
    if (ec || !keep) break;
  }
  std::lock_guard lock(mutex);
  beast::error_code ignored;
  socket.shutdown(Tcp::socket::shutdown_both, ignored);
  socket.close(ignored);
  connections.erase(key);
  gone.notify_all();
}

HttpServer::HttpServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HttpServer::~HttpServer() = default;

tl::expected<std::unique_ptr<HttpServer>, std::string> HttpServer::bind(const std::string& host,
                                                                        std::uint16_t port,
                                                                        HttpLimits limits,
                                                                        Handler handler) {
  auto impl = std::make_unique<Impl>();
  impl->limits = limits;
  impl->handler = std::move(handler);
  beast::error_code ec;
  const auto address = asio::ip::make_address(host, ec);
  if (ec) return tl::unexpected("--listen: " + host + " is not an IP address");
  const Tcp::endpoint endpoint(address, port);
  impl->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl->acceptor.bind(endpoint, ec);
  if (!ec) impl->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    return tl::unexpected("cannot listen on " + host + ":" + std::to_string(port) + ": " +
                          ec.message());
  return std::unique_ptr<HttpServer>(new HttpServer(std::move(impl)));
}

std::uint16_t HttpServer::port() const {
  return impl_->acceptor.local_endpoint().port();
}

void HttpServer::run(const std::atomic<bool>& stop) {
  Impl& s = *impl_;
  s.stop = &stop;
  while (!stop.load()) {
    pollfd p{s.acceptor.native_handle(), POLLIN, 0};
    s.sweep(false);
    if (::poll(&p, 1, 20) <= 0) continue;
    beast::error_code ec;
    Tcp::socket socket(s.io);
    s.acceptor.accept(socket, ec);
    if (ec) continue;
    std::lock_guard lock(s.mutex);
    if (s.connections.size() >= s.limits.connections) continue;  // closed as it goes
    const std::uint64_t key = s.next++;
    s.connections[key].fd = socket.native_handle();
    std::thread([&s, key, sock = std::move(socket)]() mutable {
      s.serve(std::move(sock), key);
    }).detach();
  }
  beast::error_code ignored;
  s.acceptor.close(ignored);
  s.sweep(true);
  std::unique_lock lock(s.mutex);
  s.gone.wait(lock, [&] { return s.connections.empty(); });
}

}  // namespace manobra::service::detail
