#include "vnect/output/websocket_sink.h"

#include "vnect/output/people_line.h"
#include "vnect/output/single_person.h"

namespace vnect {

StatusOr<std::unique_ptr<WebSocketSink>> WebSocketSink::Open(
    const WebSocketServerOptions& options, bool several_people) {
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<WebSocketServer> server, WebSocketServer::Create(options));
  return std::unique_ptr<WebSocketSink>(new WebSocketSink(std::move(server), several_people));
}

Status WebSocketSink::Write(const FrameResult& result) {
  server_->Broadcast([&] {
    return several_people_ ? PeopleLineJson(result).dump() : SinglePersonPoseLine(result).dump();
  });
  return OkStatus();
}

}  // namespace vnect
