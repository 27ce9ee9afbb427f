// The HTTP/1.1 server under the API: Boost.Beast's parser (header and body limits that hold for
// chunked bodies too), one thread per connection up to a cap, a watchdog that closes a
// connection whose next request does not arrive whole in time. Plain types only.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <utility>
#include <vector>

namespace manobra::service::detail {

struct Request {
  std::string method;
  std::string target;                          ///< as sent: path and query
  std::string path;                            ///< the target before '?', not decoded
  std::map<std::string, std::string> headers;  ///< names in lower case
  std::string body;

  std::string header(const std::string& lower_name) const {
    const auto it = headers.find(lower_name);
    return it == headers.end() ? std::string() : it->second;
  }
};

/// A streamed body (Server-Sent Events): written as it comes, the connection closed at its end.
class Stream {
 public:
  virtual ~Stream() = default;
  /// False once the client has gone (or the service stops): the writer should return.
  virtual bool write(std::string_view bytes) = 0;
  virtual bool stopping() const = 0;
};

struct Reply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
  /// When set, the reply is a stream: the header is sent, then this writes the body.
  std::function<void(Stream&)> stream;
};

struct HttpLimits {
  std::size_t body = 1u << 20;
  std::size_t header = 8192;
  unsigned connections = 64;
  double request_seconds = 10;  ///< a request must arrive whole this soon after the last reply
};

using Handler = std::function<Reply(const Request&)>;

class HttpServer {
 public:
  static tl::expected<std::unique_ptr<HttpServer>, std::string> bind(const std::string& host,
                                                                     std::uint16_t port,
                                                                     HttpLimits limits,
                                                                     Handler handler);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  std::uint16_t port() const;
  /// Accepts until `stop` is true; then closes every connection and waits for their threads.
  void run(const std::atomic<bool>& stop);

  struct Impl;

 private:
  explicit HttpServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The reason phrase of a status code.
std::string_view status_text(int status);

}  // namespace manobra::service::detail
