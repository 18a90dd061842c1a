#include "vnect/stream/websocket_server.h"

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace vnect {

using Endpoint = websocketpp::server<websocketpp::config::asio>;

class WebSocketServer::Impl {
 public:
  Status Start(const WebSocketServerOptions& options) {
    endpoint_.clear_access_channels(websocketpp::log::alevel::all);
    endpoint_.clear_error_channels(websocketpp::log::elevel::all);
    websocketpp::lib::error_code ec;
    endpoint_.init_asio(ec);
    if (ec) return InternalError("WebSocket: " + ec.message());
    endpoint_.set_reuse_addr(true);
    endpoint_.set_open_handler([this](websocketpp::connection_hdl hdl) {
      std::lock_guard<std::mutex> lock(mutex_);
      clients_.insert(hdl);
    });
    endpoint_.set_close_handler([this](websocketpp::connection_hdl hdl) {
      std::lock_guard<std::mutex> lock(mutex_);
      clients_.erase(hdl);
    });
    endpoint_.listen(options.host, std::to_string(options.port), ec);
    if (ec) {
      return UnavailableError("WebSocket: cannot listen on " + options.host + ":" +
                              std::to_string(options.port) + ": " + ec.message());
    }
    endpoint_.start_accept(ec);
    if (ec) return UnavailableError("WebSocket: cannot accept connections: " + ec.message());
    websocketpp::lib::asio::error_code asio_ec;
    port_ = endpoint_.get_local_endpoint(asio_ec).port();
    if (asio_ec) return InternalError("WebSocket: no local endpoint: " + asio_ec.message());
    io_thread_ = std::thread([this] { endpoint_.run(); });
    return OkStatus();
  }

  ~Impl() {
    websocketpp::lib::error_code ec;
    endpoint_.stop_listening(ec);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& hdl : clients_) {
        endpoint_.close(hdl, websocketpp::close::status::going_away, "server stopping", ec);
      }
    }
    endpoint_.stop();
    if (io_thread_.joinable()) io_thread_.join();
  }

  void Broadcast(const std::function<std::string()>& make_text) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (clients_.empty()) return;
    const std::string text = make_text();
    for (const auto& hdl : clients_) {
      websocketpp::lib::error_code ec;
      endpoint_.send(hdl, text, websocketpp::frame::opcode::text, ec);
      if (!ec) ++messages_sent_;
    }
  }

  int port() const { return port_; }
  int client_count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(clients_.size());
  }
  int64_t messages_sent() const { return messages_sent_; }

 private:
  Endpoint endpoint_;
  std::thread io_thread_;
  mutable std::mutex mutex_;
  std::set<websocketpp::connection_hdl, std::owner_less<websocketpp::connection_hdl>> clients_;
  std::atomic<int64_t> messages_sent_{0};
  int port_ = 0;
};

Status WebSocketServerOptions::Validate() const {
  if (host.empty()) return InvalidArgumentError("WebSocket host is empty");
  if (port < 0 || port > 65535) {
    return InvalidArgumentError("WebSocket port must be in 0..65535, got " + std::to_string(port));
  }
  return OkStatus();
}

StatusOr<std::unique_ptr<WebSocketServer>> WebSocketServer::Create(
    const WebSocketServerOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  auto impl = std::make_unique<Impl>();
  VNECT_RETURN_IF_ERROR(impl->Start(options));
  return std::unique_ptr<WebSocketServer>(new WebSocketServer(std::move(impl)));
}

WebSocketServer::WebSocketServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WebSocketServer::~WebSocketServer() = default;

void WebSocketServer::Broadcast(const std::function<std::string()>& make_text) {
  impl_->Broadcast(make_text);
}

int WebSocketServer::port() const { return impl_->port(); }
int WebSocketServer::client_count() const { return impl_->client_count(); }
int64_t WebSocketServer::messages_sent() const { return impl_->messages_sent(); }

}  // namespace vnect
