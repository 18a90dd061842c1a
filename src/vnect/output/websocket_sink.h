#pragma once

#include <memory>

#include "vnect/output/frame_sink.h"
#include "vnect/stream/websocket_server.h"

namespace vnect {

// Every frame's pose line (the same JSON as --json) to the connected WebSocket clients; a frame is
// serialised only while a client is connected.
class WebSocketSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<WebSocketSink>> Open(const WebSocketServerOptions& options);

  Status Write(const FrameResult& result) override;
  Status Finish() override { return OkStatus(); }
  // Clients served, messages sent and dropped for slow clients.
  std::vector<std::string> report() const override { return {server_->stats().Report()}; }

 private:
  explicit WebSocketSink(std::unique_ptr<WebSocketServer> server) : server_(std::move(server)) {}

  std::unique_ptr<WebSocketServer> server_;
};

}  // namespace vnect
