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
  // Messages that may wait for one client that reads slower than they come (a slow network, a
  // busy browser tab): beyond it the oldest waiting one is dropped, so a slow client costs neither
  // the sender's time nor unbounded memory, and always gets recent frames. At 30 frames/s, 8 is a
  // quarter of a second. 1–1024.
  int client_queue_capacity = 8;

  Status Validate() const;
};

// What the server has done so far; the counts are summed over every client, past ones included.
struct WebSocketServerStats {
  int clients_now = 0;
  int64_t clients_served = 0;     // Connections opened.
  int64_t messages_sent = 0;      // Handed to the network.
  int64_t messages_dropped = 0;   // Dropped because their client's queue was full.
  int64_t most_dropped_by_one_client = 0;

  // One line for a run's summary.
  std::string Report() const;
};

// Broadcasts text messages (for `vnect run`: every frame's pose line, docs/data_formats.md) to every
// connected WebSocket client (web viewers, three.js scenes, scripts). A client that connects late
// gets the stream from then on. Broadcast() only queues: each client has a bounded queue (dropping
// its oldest message when full) that the server's own network thread drains as fast as the client
// reads, so a client that connects, disconnects or stops reading never stalls the caller. The
// server owns that thread and joins it on destruction; Broadcast() may be called from any one
// thread, the accessors from any.
class WebSocketServer {
 public:
  // Listens right away: a port in use or an address that cannot be bound fails here.
  static StatusOr<std::unique_ptr<WebSocketServer>> Create(const WebSocketServerOptions& options);
  ~WebSocketServer();

  // Queues make_text()'s message for every client. make_text is called only when a client is
  // connected, and then once, so a frame nobody watches costs no serialisation.
  void Broadcast(const std::function<std::string()>& make_text);

  int port() const;                // The port actually bound.
  int client_count() const;
  int64_t messages_sent() const;   // Summed over clients.
  WebSocketServerStats stats() const;

  class Impl;

 private:
  explicit WebSocketServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vnect
