#pragma once

#include <memory>

#include "vnect/output/frame_sink.h"
#include "vnect/stream/websocket_server.h"

namespace vnect {

// Every frame's pose line (the same JSON as --json: with `several_people` the several-people
// line) to the connected WebSocket clients; a frame is serialised only while a client is connected.
class WebSocketSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<WebSocketSink>> Open(const WebSocketServerOptions& options,
                                                       bool several_people = false);

  Status Write(const FrameResult& result) override;
  Status Finish() override { return OkStatus(); }
  // Clients served, messages sent and dropped for slow clients.
  std::vector<std::string> report() const override { return {server_->stats().Report()}; }

 private:
  WebSocketSink(std::unique_ptr<WebSocketServer> server, bool several_people)
      : server_(std::move(server)), several_people_(several_people) {}

  std::unique_ptr<WebSocketServer> server_;
  bool several_people_;
};

}  // namespace vnect
