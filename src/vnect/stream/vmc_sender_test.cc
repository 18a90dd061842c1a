#include "vnect/stream/vmc_sender.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "vnect/skeleton/kinematics.h"

namespace vnect {
namespace {

Eigen::Quaterniond RandomRotation(std::mt19937& rng, double max_angle_rad) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  return Eigen::Quaterniond(Eigen::AngleAxisd(max_angle_rad * u(rng), axis.normalized()));
}

SkeletonPose RandomPose(const Skeleton& skeleton, std::mt19937& rng) {
  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  pose.timestamp_us = 1'000'000;
  JointRotations rotations = IdentityRotations();
  for (int j = 0; j < kNumJoints; ++j) {
    pose.joint_rotations[j] = RandomRotation(rng, 1.0);
    rotations[j] = pose.joint_rotations[j].toRotationMatrix();
  }
  pose.root_mm = Eigen::Vector3d(150.0, -80.0, 3200.0);
  pose.joints_3d_global_mm = ForwardKinematics(skeleton, rotations, pose.root_mm);
  return pose;
}

TEST(VmcBones, NamesAndJointsAreUnique) {
  std::set<std::string_view> names;
  std::set<int> joints;
  for (const VmcBone& bone : kVmcBones) {
    EXPECT_TRUE(names.insert(bone.unity_name).second) << bone.unity_name;
    EXPECT_TRUE(joints.insert(bone.joint).second) << bone.unity_name;
  }
}

TEST(ToVmcFrame, RestPoseStandsOnTheFloorInFrontOfTheCamera) {
  const Skeleton skeleton = *Skeleton::Default(1700.0);
  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  for (auto& q : pose.joint_rotations) q.setIdentity();
  pose.root_mm = Eigen::Vector3d(0.0, 0.0, 3000.0);  // Pelvis at the camera's height, 3 m ahead.
  const VmcFrame frame = ToVmcFrame(pose, skeleton);
  // The hips of a 1.70 m person are roughly half its height above the floor.
  EXPECT_GT(frame.hips_position_m.y(), 0.75);
  EXPECT_LT(frame.hips_position_m.y(), 1.05);
  // Unity's z points away from the person towards the camera: the person is at z = −3 m, and
  // their feet are a hip height below the camera.
  EXPECT_NEAR(frame.root_position_m.z(), -3.0, 1e-12);
  EXPECT_NEAR(frame.root_position_m.y(), -frame.hips_position_m.y(), 1e-12);
  for (const auto& q : frame.bone_rotations) EXPECT_NEAR(q.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
}

// A VMC receiver composes local transforms down Unity's bone hierarchy. Doing that with the
// frame's local rotations and positions must land every driven joint where the fitted skeleton has
// it, mapped into Unity's frame (p ↦ −p / 1000).
TEST(ToVmcFrame, UnityCompositionReproducesTheFittedJoints) {
  const Skeleton skeleton = *Skeleton::Default(1750.0);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const SkeletonPose pose = RandomPose(skeleton, rng);
    const VmcFrame frame = ToVmcFrame(pose, skeleton);

    std::array<int, kNumJoints> bone_of_joint;
    bone_of_joint.fill(-1);
    for (size_t b = 0; b < kVmcBones.size(); ++b) bone_of_joint[kVmcBones[b].joint] = b;

    std::array<Eigen::Quaterniond, kNumJoints> world_rotation;
    std::array<Eigen::Vector3d, kNumJoints> world_position_m;
    for (Joint j : kJointsParentFirst) {
      const int b = bone_of_joint[j];
      if (b < 0) continue;  // Not driven over VMC; none of the driven joints hangs below one.
      if (j == kRootJoint) {
        world_rotation[j] = frame.bone_rotations[b];  // Root/Pos rotation is identity.
        world_position_m[j] = frame.root_position_m + frame.hips_position_m;
      } else {
        const int parent = kJointParent[j];
        ASSERT_GE(bone_of_joint[parent], 0) << kJointName[j];
        world_rotation[j] = world_rotation[parent] * frame.bone_rotations[b];
        world_position_m[j] = world_position_m[parent] + world_rotation[parent] * frame.bone_positions_m[b];
      }
      EXPECT_LT((world_position_m[j] - (-pose.joints_3d_global_mm[j] / 1000.0)).norm(), 1e-9)
          << kJointName[j];
    }
  }
}

TEST(ParseVmcAddress, AcceptsPortOrHostAndPort) {
  auto port_only = ParseVmcAddress("39540");
  ASSERT_TRUE(port_only.ok());
  EXPECT_EQ(port_only->host, "127.0.0.1");
  EXPECT_EQ(port_only->port, 39540);
  auto both = ParseVmcAddress("localhost:39539");
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(both->host, "localhost");
  EXPECT_EQ(both->port, 39539);
  EXPECT_FALSE(ParseVmcAddress("localhost:").ok());
  EXPECT_FALSE(ParseVmcAddress("localhost:port").ok());
  EXPECT_FALSE(ParseVmcAddress("70000").ok());
  EXPECT_FALSE(ParseVmcAddress(":39539").ok());
}

TEST(VmcSenderOptions, RejectsBadPortsAndHosts) {
  EXPECT_FALSE((VmcSenderOptions{.host = "127.0.0.1", .port = 0}).Validate().ok());
  EXPECT_FALSE((VmcSenderOptions{.host = "", .port = 39539}).Validate().ok());
  const Skeleton skeleton = *Skeleton::Default();
  EXPECT_FALSE(VmcSender::Create({.host = "no-such-host.invalid", .port = 39539}, skeleton).ok());
}

int FreeUdpPort() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address));
  socklen_t length = sizeof(address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

// liblo's own `oscdump` (Debian liblo-tools) is the receiver: what it prints is what any OSC
// implementation would decode from our packets.
TEST(VmcSender, OscdumpReceivesRootAndEveryBone) {
  const int port = FreeUdpPort();
  const std::string dump_path = std::string(::testing::TempDir()) + "/oscdump.txt";
  const std::string command = "timeout 5 oscdump -L " + std::to_string(port) + " > " + dump_path + " 2>&1 &";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));

  const Skeleton skeleton = *Skeleton::Default();
  auto sender = VmcSender::Create({.host = "127.0.0.1", .port = port}, skeleton);
  ASSERT_TRUE(sender.ok()) << sender.status().ToString();
  std::mt19937 rng(3);
  const SkeletonPose pose = RandomPose(skeleton, rng);
  for (int i = 0; i < 3; ++i) {
    (*sender)->Send(pose);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  SkeletonPose lost;
  lost.state = TrackingState::kUntracked;
  (*sender)->Send(lost);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::string stop = "pkill -f 'oscdump -L " + std::to_string(port) + "'";
  std::system(stop.c_str());
  EXPECT_EQ((*sender)->frames_sent(), 4);

  FILE* file = std::fopen(dump_path.c_str(), "r");
  ASSERT_NE(file, nullptr);
  std::string dump;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), file)) > 0) dump.append(buffer, n);
  std::fclose(file);

  EXPECT_NE(dump.find("/VMC/Ext/OK i 1"), std::string::npos) << dump;
  EXPECT_NE(dump.find("/VMC/Ext/OK i 0"), std::string::npos) << dump;
  EXPECT_NE(dump.find("/VMC/Ext/Root/Pos sfffffff \"root\""), std::string::npos) << dump;
  for (const VmcBone& bone : kVmcBones) {
    const std::string line = "/VMC/Ext/Bone/Pos sfffffff \"" + std::string(bone.unity_name) + "\"";
    EXPECT_NE(dump.find(line), std::string::npos) << line;
  }
  // The root's z (metres, Unity frame) as oscdump prints it: −3.2 m for a pelvis 3200 mm ahead.
  const VmcFrame frame = ToVmcFrame(pose, skeleton);
  char expected_z[32];
  std::snprintf(expected_z, sizeof(expected_z), "%f", static_cast<float>(frame.root_position_m.z()));
  EXPECT_NE(dump.find(expected_z), std::string::npos) << expected_z << "\n" << dump;
}

}  // namespace
}  // namespace vnect
