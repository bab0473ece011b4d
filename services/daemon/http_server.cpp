#include "services/daemon/http_server.hpp"

#include <spdlog/spdlog.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <array>
#include <chrono>
#include <optional>
#include <thread>
#include <vector>

#include "services/daemon/api_error.hpp"

namespace dragfleet::service {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

namespace {

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

std::string lower(beast::string_view s) {
  std::string out(s.data(), s.size());
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket&& socket, const ServerOptions& options, const RequestHandler& handler)
      : stream_(std::move(socket)), options_(options), handler_(handler) {
    beast::error_code ec;
    const auto ep = stream_.socket().remote_endpoint(ec);
    if (!ec) remote_ = ep.address().to_string() + ":" + std::to_string(ep.port());
  }

  void start() {
    asio::dispatch(stream_.get_executor(), beast::bind_front_handler(&Session::read_header, shared_from_this()));
  }

 private:
  void read_header() {
    parser_.emplace();
    parser_->header_limit(16 * 1024);
    parser_->body_limit(options_.body_limit_bytes);
    stream_.expires_after(seconds(options_.idle_timeout_s));
    http::async_read_header(stream_, buffer_, *parser_,
                            beast::bind_front_handler(&Session::on_header, shared_from_this()));
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (ec) return fail_read(ec);
    const auto& req = parser_->get();
    const auto length = parser_->content_length();
    if (length && *length > options_.body_limit_bytes) {
      return reply(error_response(413, "payload_too_large",
                                  "the body of " + std::to_string(*length) + " bytes exceeds the limit of " +
                                      std::to_string(options_.body_limit_bytes) + " bytes",
                                  {{"limit_bytes", options_.body_limit_bytes}}),
                   false, true);
    }
    stream_.expires_after(seconds(options_.request_timeout_s));
    if (lower(req[http::field::expect]) == "100-continue") {
      continue_ = std::make_shared<http::response<http::empty_body>>(http::status::continue_, req.version());
      return http::async_write(stream_, *continue_, beast::bind_front_handler(&Session::on_continue, shared_from_this()));
    }
    read_body();
  }

  void on_continue(beast::error_code ec, std::size_t) {
    if (ec) return close();
    read_body();
  }

  void read_body() {
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_read, shared_from_this()));
  }

  void fail_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == asio::error::operation_aborted ||
        ec == asio::error::connection_reset || ec == asio::error::eof) {
      return close();
    }
    if (ec == http::error::body_limit) {
      return reply(error_response(413, "payload_too_large",
                                  "the body exceeds the limit of " + std::to_string(options_.body_limit_bytes) + " bytes",
                                  {{"limit_bytes", options_.body_limit_bytes}}),
                   false, true);
    }
    if (ec == http::error::header_limit) {
      return reply(error_response(431, "headers_too_large", "the request headers exceed 16 KiB"), false);
    }
    // A request that does not parse as HTTP/1.1.
    reply(error_response(400, "bad_request", "malformed HTTP request: " + ec.message()), false);
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) return fail_read(ec);
    auto& req = parser_->get();
    HttpRequest in;
    in.method = std::string(req.method_string());
    in.target = std::string(req.target());
    for (const auto& field : req) in.headers[lower(field.name_string())] = std::string(field.value());
    in.body = std::move(req.body());
    in.remote = remote_;
    const bool keep_alive = req.keep_alive();
    const auto t0 = std::chrono::steady_clock::now();
    std::string what = in.method + " " + in.target;
    handler_(std::move(in), [self = shared_from_this(), keep_alive, t0, what = std::move(what)](HttpResponse out) {
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      spdlog::debug("{} {} -> {} ({} B, {:.2f} ms)", self->remote_, what, out.status, out.body.size(), ms);
      // Back onto the session's strand: a worker thread must not touch the stream.
      asio::dispatch(self->stream_.get_executor(), [self, keep_alive, out = std::move(out)]() mutable {
        self->reply(std::move(out), keep_alive);
      });
    });
  }

  /// `drain`: the client may still be sending a body we refused; read and discard it after the response (a
  /// lingering close) so that the client gets to read the response instead of a connection reset.
  void reply(HttpResponse out, bool keep_alive, bool drain = false) {
    auto res = std::make_shared<http::response<http::string_body>>(static_cast<http::status>(out.status), 11);
    res->set(http::field::server, "dragfleetd");
    res->set(http::field::content_type, out.content_type);
    res->set(http::field::cache_control, "no-store");
    for (const auto& [name, value] : out.headers) res->set(name, value);
    res->body() = std::move(out.body);
    res->keep_alive(keep_alive);
    res->prepare_payload();
    response_ = res;
    // The read's deadline may have run out while a worker computed the answer: the write gets its own.
    stream_.expires_after(seconds(options_.request_timeout_s));
    http::async_write(stream_, *res,
                      beast::bind_front_handler(&Session::on_write, shared_from_this(), keep_alive, drain));
  }

  void on_write(bool keep_alive, bool drain, beast::error_code ec, std::size_t) {
    response_.reset();
    if (ec) return close();
    if (!keep_alive) return drain ? linger() : close();
    read_header();
  }

  void linger() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(seconds(std::min(options_.request_timeout_s, 10.0)));
    drain_some();
  }

  void drain_some() {
    stream_.async_read_some(asio::buffer(discard_), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      self->drained_ += n;
      // Stop at the first error (EOF: the client is done) or after 4x the limit (a client that never stops).
      if (ec || self->drained_ > 4 * self->options_.body_limit_bytes) return self->close();
      self->drain_some();
    });
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.socket().close(ec);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  const ServerOptions& options_;
  const RequestHandler& handler_;
  std::string remote_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<http::response<http::string_body>> response_;
  std::shared_ptr<http::response<http::empty_body>> continue_;
  std::array<char, 16384> discard_{};
  std::size_t drained_ = 0;
};

}  // namespace

struct HttpServer::Impl {
  ServerOptions options;
  RequestHandler handler;
  asio::io_context ioc;
  tcp::acceptor acceptor{ioc};
  asio::signal_set signals{ioc, SIGINT, SIGTERM};

  Impl(ServerOptions o, RequestHandler h)
      : options(std::move(o)), handler(std::move(h)), ioc(static_cast<int>(options.io_threads)) {}

  void accept() {
    acceptor.async_accept(asio::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
      if (ec) {
        if (ec == asio::error::operation_aborted) return;
        spdlog::warn("accept: {}", ec.message());
      } else {
        std::make_shared<Session>(std::move(socket), options, handler)->start();
      }
      if (acceptor.is_open()) accept();
    });
  }
};

HttpServer::HttpServer(ServerOptions options, RequestHandler handler)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(handler))) {}

HttpServer::~HttpServer() = default;

unsigned short HttpServer::listen() {
  beast::error_code ec;
  const auto address = asio::ip::make_address(impl_->options.host, ec);
  if (ec) throw std::runtime_error("listen address '" + impl_->options.host + "' is not an IP address: " + ec.message());
  const tcp::endpoint endpoint(address, impl_->options.port);
  auto& a = impl_->acceptor;
  a.open(endpoint.protocol(), ec);
  if (!ec) a.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("cannot listen on " + impl_->options.host + ":" + std::to_string(impl_->options.port) +
                             ": " + ec.message());
  }
  return a.local_endpoint().port();
}

void HttpServer::run() {
  impl_->signals.async_wait([this](beast::error_code ec, int signal) {
    if (ec) return;
    spdlog::info("signal {} received: shutting down", signal);
    stop();
  });
  impl_->accept();
  std::vector<std::thread> threads;
  for (std::size_t k = 1; k < impl_->options.io_threads; ++k) threads.emplace_back([this] { impl_->ioc.run(); });
  impl_->ioc.run();
  for (auto& t : threads) t.join();
}

void HttpServer::stop() {
  asio::post(impl_->ioc, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->signals.cancel(ec);
    impl_->ioc.stop();
  });
}

}  // namespace dragfleet::service
