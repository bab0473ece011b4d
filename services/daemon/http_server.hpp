#pragma once
// HTTP/1.1 transport on Boost.Beast (the shape of Beast's http_server_async example): an acceptor and sessions on
// an io_context run by a few I/O threads. Each session reads the request header under the idle timeout, the body
// under the request timeout and within the body limit (413 before reading a body announced too large), answers
// "100 Continue" when asked, hands the request to the pure handler, writes the response, and keeps the connection
// alive if the client wants. Long work never runs here: the handler answers through a completion callback, from
// the I/O thread for cheap routes or later from a worker thread (the session waits without blocking its thread).
#include <functional>
#include <memory>
#include <string>

#include "services/daemon/http_message.hpp"

namespace dragfleet::service {

struct ServerOptions {
  std::string host = "127.0.0.1";
  unsigned short port = 8080;  //!< 0 = ephemeral
  std::size_t io_threads = 2;
  std::size_t body_limit_bytes = 32u * 1024u * 1024u;
  double request_timeout_s = 30.0;
  double idle_timeout_s = 60.0;
};

/// Called with each request and the completion to call exactly once with its response (from any thread).
using RequestHandler = std::function<void(HttpRequest, std::function<void(HttpResponse)>)>;

class HttpServer {
 public:
  HttpServer(ServerOptions options, RequestHandler handler);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds and listens; returns the bound port. Throws std::runtime_error naming the address on failure.
  unsigned short listen();
  /// Serves until SIGINT/SIGTERM or stop(); blocks, running the I/O threads.
  void run();
  /// Thread-safe.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dragfleet::service
