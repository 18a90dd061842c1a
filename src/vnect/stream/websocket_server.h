#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "vnect/core/status.h"

namespace vnect {

struct WebSocketServerOptions {
  // Address to listen on; loopback unless the user asks for more (docs/architecture.md,
  // "Network sinks").
  std::string host = "127.0.0.1";
  // TCP port; 0 picks a free one (see port()).
  int port = 8765;

  Status Validate() const;
};

// Broadcasts text messages (for `vnect run`: every frame's pose line, docs/data_formats.md) to every
// connected WebSocket client (web viewers, three.js scenes, scripts). A client that connects late
// gets the stream from then on. The server runs its network I/O on one thread of its own, which it
// owns and joins on destruction; Broadcast() may be called from any one thread.
class WebSocketServer {
 public:
  // Listens right away: a port in use or an address that cannot be bound fails here.
  static StatusOr<std::unique_ptr<WebSocketServer>> Create(const WebSocketServerOptions& options);
  ~WebSocketServer();

  // Sends make_text()'s message to every client. make_text is called only when a client is
  // connected, and then once, so a frame nobody watches costs no serialisation.
  void Broadcast(const std::function<std::string()>& make_text);

  int port() const;                // The port actually bound.
  int client_count() const;
  int64_t messages_sent() const;   // Summed over clients.

  class Impl;

 private:
  explicit WebSocketServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vnect
