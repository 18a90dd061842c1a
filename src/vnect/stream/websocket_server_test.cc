#include "vnect/stream/websocket_server.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "vnect/io/pose_jsonl.h"

namespace vnect {
namespace {

using Client = websocketpp::client<websocketpp::config::asio_client>;

// A websocketpp client on its own thread that collects the text messages it receives.
class CollectingClient {
 public:
  explicit CollectingClient(int port) {
    client_.clear_access_channels(websocketpp::log::alevel::all);
    client_.clear_error_channels(websocketpp::log::elevel::all);
    client_.init_asio();
    client_.set_open_handler([this](websocketpp::connection_hdl) {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
      changed_.notify_all();
    });
    client_.set_message_handler([this](websocketpp::connection_hdl, Client::message_ptr message) {
      std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(message->get_payload());
      changed_.notify_all();
    });
    websocketpp::lib::error_code ec;
    auto connection = client_.get_connection("ws://127.0.0.1:" + std::to_string(port), ec);
    EXPECT_FALSE(ec) << ec.message();
    client_.connect(connection);
    thread_ = std::thread([this] { client_.run(); });
  }
  ~CollectingClient() {
    client_.stop();
    thread_.join();
  }

  bool WaitOpen() {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(5), [this] { return open_; });
  }
  std::vector<std::string> WaitMessages(size_t count) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::seconds(10), [&] { return messages_.size() >= count; });
    return messages_;
  }

 private:
  Client client_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
  std::vector<std::string> messages_;
};

TEST(WebSocketServer, BroadcastsPoseLinesToConnectedClientsSerialisingOnlyForThem) {
  auto server = WebSocketServer::Create({.host = "127.0.0.1", .port = 0});
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  ASSERT_GT((*server)->port(), 0);

  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  pose.frame = 40;
  pose.root_mm = Eigen::Vector3d(10, 20, 3000);
  for (auto& q : pose.joint_rotations) q.setIdentity();
  int serialised = 0;
  auto pose_line = [&] {
    ++serialised;
    return PoseToJson(pose).dump();
  };
  // Nobody is connected: the frame is not even serialised.
  (*server)->Broadcast(pose_line);
  EXPECT_EQ(serialised, 0);

  CollectingClient client((*server)->port());
  ASSERT_TRUE(client.WaitOpen());
  // The open handler of the server runs on its own thread; wait until it counts the client.
  for (int i = 0; i < 100 && (*server)->client_count() == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ((*server)->client_count(), 1);

  pose.frame = 41;
  pose.timestamp_us = 1'640'000;
  (*server)->Broadcast(pose_line);
  pose.frame = 42;
  pose.timestamp_us = 1'680'000;
  (*server)->Broadcast(pose_line);
  EXPECT_EQ(serialised, 2);

  const std::vector<std::string> messages = client.WaitMessages(2);
  ASSERT_EQ(messages.size(), 2u);
  const auto first = nlohmann::json::parse(messages[0]);
  const auto second = nlohmann::json::parse(messages[1]);
  EXPECT_EQ(first["frame"], 41);
  EXPECT_EQ(second["frame"], 42);
  EXPECT_EQ(second["timestamp_us"], 1'680'000);
  EXPECT_DOUBLE_EQ(second["root_mm"][2].get<double>(), 3000.0);
  EXPECT_EQ((*server)->messages_sent(), 2);
}

TEST(WebSocketServer, PortInUseIsAClearError) {
  auto first = WebSocketServer::Create({.host = "127.0.0.1", .port = 0});
  ASSERT_TRUE(first.ok());
  auto second = WebSocketServer::Create({.host = "127.0.0.1", .port = (*first)->port()});
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.status().message().find("cannot listen"), std::string::npos)
      << second.status().message();
}

// Waits until the server's open handler (on its own thread) counts `count` clients.
void WaitForClients(const WebSocketServer& server, int count) {
  for (int i = 0; i < 500 && server.client_count() < count; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// A client that completes the WebSocket handshake and then never reads: its receive buffer is
// made tiny so that the server's socket fills after a few messages.
class NeverReadingClient {
 public:
  explicit NeverReadingClient(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    int small = 4096;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
    const std::string request =
        "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
    connected_ = connected_ && ::send(fd_, request.data(), request.size(), 0) ==
                                   static_cast<ssize_t>(request.size());
    // Reads the handshake's answer only (byte by byte, so that no message is read).
    std::string response;
    char c;
    while (connected_ && response.find("\r\n\r\n") == std::string::npos &&
           ::recv(fd_, &c, 1, 0) == 1) {
      response += c;
    }
    upgraded_ = response.find(" 101 ") != std::string::npos;
  }
  ~NeverReadingClient() { ::close(fd_); }
  bool upgraded() const { return upgraded_; }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool upgraded_ = false;
};

TEST(WebSocketServer, ASlowClientDropsItsOldestMessagesWhileAFastOneGetsEveryOne) {
  auto server = WebSocketServer::Create({.host = "127.0.0.1", .port = 0, .client_queue_capacity = 8});
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  NeverReadingClient slow((*server)->port());
  ASSERT_TRUE(slow.upgraded());
  CollectingClient fast((*server)->port());
  ASSERT_TRUE(fast.WaitOpen());
  WaitForClients(**server, 2);
  ASSERT_EQ((*server)->client_count(), 2);

  // 300 messages of 32 KiB (9.4 MiB, more than the kernel buffers the slow client's socket), at
  // 100 per second: a frame rate a fast client keeps up with.
  constexpr int kMessages = 300;
  int64_t slowest_broadcast_us = 0;
  for (int i = 0; i < kMessages; ++i) {
    const auto start = std::chrono::steady_clock::now();
    (*server)->Broadcast([&] {
      std::string text = std::to_string(i) + " ";
      text.resize(32 * 1024, 'x');
      return text;
    });
    slowest_broadcast_us = std::max<int64_t>(
        slowest_broadcast_us, std::chrono::duration_cast<std::chrono::microseconds>(
                                  std::chrono::steady_clock::now() - start)
                                  .count());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const std::vector<std::string> received = fast.WaitMessages(kMessages);
  ASSERT_EQ(received.size(), static_cast<size_t>(kMessages));
  for (int i = 0; i < kMessages; ++i) {
    ASSERT_EQ(received[i].substr(0, received[i].find(' ')), std::to_string(i)) << "in order";
  }
  const WebSocketServerStats stats = (*server)->stats();
  // Everything the fast client got was sent; what the slow one could not take was dropped.
  EXPECT_GT(stats.messages_dropped, kMessages / 2) << stats.Report();
  EXPECT_EQ(stats.messages_dropped, stats.most_dropped_by_one_client) << "only the slow client";
  // Every message was sent, dropped, or still waits in the slow client's queue (at most 8).
  const int64_t waiting = 2 * kMessages - stats.messages_sent - stats.messages_dropped;
  EXPECT_GE(waiting, 0) << stats.Report();
  EXPECT_LE(waiting, 8) << stats.Report();
  // Queuing never waits for the network (a blocking send would hang on the slow client).
  EXPECT_LT(slowest_broadcast_us, 50'000);
}

TEST(WebSocketServer, ManyClientsAtOnceEachGetEveryMessage) {
  auto server = WebSocketServer::Create({.host = "127.0.0.1", .port = 0});
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  constexpr int kClients = 24;
  std::vector<std::unique_ptr<CollectingClient>> clients;
  for (int i = 0; i < kClients; ++i) {
    clients.push_back(std::make_unique<CollectingClient>((*server)->port()));
  }
  for (auto& client : clients) ASSERT_TRUE(client->WaitOpen());
  WaitForClients(**server, kClients);
  ASSERT_EQ((*server)->client_count(), kClients);
  constexpr int kMessages = 60;
  for (int i = 0; i < kMessages; ++i) {
    (*server)->Broadcast([&] { return std::to_string(i); });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (auto& client : clients) {
    const std::vector<std::string> received = client->WaitMessages(kMessages);
    ASSERT_EQ(received.size(), static_cast<size_t>(kMessages));
    EXPECT_EQ(received.back(), std::to_string(kMessages - 1));
  }
  // Half of them leave; the rest keep receiving.
  clients.resize(kClients / 2);
  for (int i = 0; i < 500 && (*server)->client_count() > kClients / 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ((*server)->client_count(), kClients / 2);
  (*server)->Broadcast([] { return std::string("after"); });
  for (auto& client : clients) EXPECT_EQ(client->WaitMessages(kMessages + 1).back(), "after");
  const WebSocketServerStats stats = (*server)->stats();
  EXPECT_EQ(stats.clients_served, kClients);
  EXPECT_EQ(stats.messages_dropped, 0) << stats.Report();
}

// An IPv4 address of this machine other than loopback, if it has one.
std::optional<std::string> NonLoopbackAddress() {
  ifaddrs* interfaces = nullptr;
  if (::getifaddrs(&interfaces) != 0) return std::nullopt;
  std::optional<std::string> found;
  for (ifaddrs* i = interfaces; i != nullptr && !found; i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    const auto* address = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if ((ntohl(address->sin_addr.s_addr) >> 24) == 127) continue;
    char text[INET_ADDRSTRLEN];
    ::inet_ntop(AF_INET, &address->sin_addr, text, sizeof(text));
    found = text;
  }
  ::freeifaddrs(interfaces);
  return found;
}

bool CanConnect(const std::string& host, int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  ::inet_pton(AF_INET, host.c_str(), &address.sin_addr);
  const bool connected = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return connected;
}

TEST(WebSocketServer, ListensOnLoopbackOnlyByDefault) {
  WebSocketServerOptions options;
  options.port = 0;
  auto server = WebSocketServer::Create(options);
  ASSERT_TRUE(server.ok()) << server.status().ToString();
  EXPECT_TRUE(CanConnect("127.0.0.1", (*server)->port()));
  const std::optional<std::string> other = NonLoopbackAddress();
  if (!other) GTEST_SKIP() << "this machine has no non-loopback IPv4 address";
  EXPECT_FALSE(CanConnect(*other, (*server)->port())) << *other;
  // Asked for every interface, it answers there too.
  options.host = "0.0.0.0";
  auto everywhere = WebSocketServer::Create(options);
  ASSERT_TRUE(everywhere.ok()) << everywhere.status().ToString();
  EXPECT_TRUE(CanConnect(*other, (*everywhere)->port())) << *other;
}

}  // namespace
}  // namespace vnect
