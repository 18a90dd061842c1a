#include "vnect/stream/websocket_server.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace vnect {
namespace {

using Endpoint = websocketpp::server<websocketpp::config::asio>;
using Message = std::shared_ptr<const std::string>;

// The messages one client has not been handed yet, oldest first.
struct ClientQueue {
  std::deque<Message> waiting;
  int64_t dropped = 0;
};

}  // namespace

// Threads: Broadcast() (the caller's thread) only appends to the clients' queues, under mutex_;
// every call into websocketpp that sends happens on io_thread_, in Flush(), so a client whose
// socket is full never holds up the caller.
class WebSocketServer::Impl {
 public:
  Status Start(const WebSocketServerOptions& options) {
    queue_capacity_ = static_cast<size_t>(options.client_queue_capacity);
    endpoint_.clear_access_channels(websocketpp::log::alevel::all);
    endpoint_.clear_error_channels(websocketpp::log::elevel::all);
    websocketpp::lib::error_code ec;
    endpoint_.init_asio(ec);
    if (ec) return InternalError("WebSocket: " + ec.message());
    endpoint_.set_reuse_addr(true);
    endpoint_.set_open_handler([this](websocketpp::connection_hdl hdl) {
      std::lock_guard<std::mutex> lock(mutex_);
      clients_.emplace(hdl, ClientQueue{});
      ++clients_served_;
    });
    endpoint_.set_close_handler([this](websocketpp::connection_hdl hdl) { Forget(hdl); });
    endpoint_.set_fail_handler([this](websocketpp::connection_hdl hdl) { Forget(hdl); });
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
      for (const auto& [hdl, queue] : clients_) {
        endpoint_.close(hdl, websocketpp::close::status::going_away, "server stopping", ec);
      }
    }
    endpoint_.stop();
    if (io_thread_.joinable()) io_thread_.join();
  }

  void Broadcast(const std::function<std::string()>& make_text) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (clients_.empty()) return;
    }
    const Message text = std::make_shared<const std::string>(make_text());
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto& [hdl, queue] : clients_) {
        if (queue.waiting.size() >= queue_capacity_) {
          queue.waiting.pop_front();
          ++queue.dropped;
          ++messages_dropped_;
        }
        queue.waiting.push_back(text);
      }
    }
    // One flush pending at a time is enough: it drains every queue.
    if (!flush_posted_.exchange(true)) {
      endpoint_.get_io_service().post([this] {
        flush_posted_.store(false);
        Flush();
      });
    }
  }

  int port() const { return port_; }

  WebSocketServerStats stats() const {
    std::lock_guard<std::mutex> lock(mutex_);
    WebSocketServerStats stats;
    stats.clients_now = static_cast<int>(clients_.size());
    stats.clients_served = clients_served_;
    stats.messages_sent = messages_sent_;
    stats.messages_dropped = messages_dropped_;
    stats.most_dropped_by_one_client = most_dropped_by_past_client_;
    for (const auto& [hdl, queue] : clients_) {
      stats.most_dropped_by_one_client = std::max(stats.most_dropped_by_one_client, queue.dropped);
    }
    return stats;
  }

 private:
  // On io_thread_: hands each client its waiting messages, unless websocketpp still holds
  // unsent ones for it (its socket is full: the client reads slowly). Those clients' queues keep
  // filling, and dropping, until a later flush finds the socket drained.
  void Flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [hdl, queue] : clients_) {
      if (queue.waiting.empty()) continue;
      websocketpp::lib::error_code ec;
      Endpoint::connection_ptr connection = endpoint_.get_con_from_hdl(hdl, ec);
      if (ec || connection->get_buffered_amount() > 0) continue;
      for (const Message& text : queue.waiting) {
        if (!connection->send(*text, websocketpp::frame::opcode::text)) ++messages_sent_;
      }
      queue.waiting.clear();
    }
  }

  void Forget(websocketpp::connection_hdl hdl) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = clients_.find(hdl);
    if (it == clients_.end()) return;
    most_dropped_by_past_client_ = std::max(most_dropped_by_past_client_, it->second.dropped);
    clients_.erase(it);
  }

  Endpoint endpoint_;
  std::thread io_thread_;
  size_t queue_capacity_ = 1;
  std::atomic<bool> flush_posted_{false};
  mutable std::mutex mutex_;  // Guards everything below.
  std::map<websocketpp::connection_hdl, ClientQueue, std::owner_less<websocketpp::connection_hdl>>
      clients_;
  int64_t clients_served_ = 0;
  int64_t messages_sent_ = 0;
  int64_t messages_dropped_ = 0;
  int64_t most_dropped_by_past_client_ = 0;
  int port_ = 0;
};

Status WebSocketServerOptions::Validate() const {
  if (host.empty()) return InvalidArgumentError("WebSocket host is empty");
  if (port < 0 || port > 65535) {
    return InvalidArgumentError("WebSocket port must be in 0..65535, got " + std::to_string(port));
  }
  if (client_queue_capacity < 1 || client_queue_capacity > 1024) {
    return InvalidArgumentError("WebSocket client queue capacity must be in 1..1024");
  }
  return OkStatus();
}

std::string WebSocketServerStats::Report() const {
  char line[256];
  std::snprintf(line, sizeof(line),
                "websocket: %lld clients served, %lld messages sent, %lld dropped for slow "
                "clients (at most %lld by one)",
                static_cast<long long>(clients_served), static_cast<long long>(messages_sent),
                static_cast<long long>(messages_dropped),
                static_cast<long long>(most_dropped_by_one_client));
  return line;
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
int WebSocketServer::client_count() const { return impl_->stats().clients_now; }
int64_t WebSocketServer::messages_sent() const { return impl_->stats().messages_sent; }
WebSocketServerStats WebSocketServer::stats() const { return impl_->stats(); }

}  // namespace vnect
