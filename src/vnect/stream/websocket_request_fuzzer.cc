// libFuzzer target for what a WebSocket client sends the `--websocket` server: the HTTP upgrade
// request and then WebSocket frames, parsed by websocketpp's HTTP parser and hybi processors.
// WebSocketServer uses websocketpp::config::asio, which takes its request, message and processor
// types from config::core and differs only in the socket transport; this target drives the same
// parsing through config::core's in-memory iostream transport, so no socket is involved. Any bytes
// must be answered or refused, never crash, hang or leak (built with ASan and UBSan), and the
// server's broadcast (a text frame to an open client) must be safe after any of them.
// Build and run: docs/fuzzing.md; seeds in fuzz_seeds/websocket_request/.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include <websocketpp/config/core.hpp>
#include <websocketpp/server.hpp>

namespace {

using Endpoint = websocketpp::server<websocketpp::config::core>;

Endpoint& Server() {
  static Endpoint* server = [] {
    auto* s = new Endpoint();
    s->clear_access_channels(websocketpp::log::alevel::all);
    s->clear_error_channels(websocketpp::log::elevel::all);
    return s;
  }();
  return *server;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  // The first byte splits the rest into reads of 1..256 bytes: a client's bytes arrive in
  // pieces of any size, and the parsers must resume mid-line and mid-frame.
  const size_t chunk = size_t{data[0]} + 1;
  const char* bytes = reinterpret_cast<const char*>(data + 1);
  size_t left = size - 1;

  std::ostringstream replies;
  Endpoint::connection_ptr connection = Server().get_connection();
  connection->register_ostream(&replies);
  connection->start();
  while (left > 0) {
    const size_t n = connection->read_some(bytes, std::min(chunk, left));
    if (n == 0) break;  // The connection takes no more input (refused or closed).
    bytes += n;
    left -= n;
    if (connection->get_state() == websocketpp::session::state::open) {
      connection->send(std::string("{\"frame\":0}"), websocketpp::frame::opcode::text);
    }
  }
  connection->eof();
  return 0;
}
