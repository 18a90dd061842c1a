#include "vnect/stream/websocket_server.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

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
    changed_.wait_for(lock, std::chrono::seconds(5), [&] { return messages_.size() >= count; });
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

}  // namespace
}  // namespace vnect
