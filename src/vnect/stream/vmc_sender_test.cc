#include "vnect/stream/vmc_sender.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "vnect/geometry/output_frames.h"
#include "vnect/skeleton/hand_topology.h"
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
  pose.joints_3d_global_mm = BodyJoints(ForwardKinematics(skeleton, rotations, pose.root_mm));
  return pose;
}

TEST(ToVmcFrame, RestPoseStandsOnTheFloorInFrontOfTheCamera) {
  const Skeleton skeleton = *Skeleton::Default(1700.0);
  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  for (auto& q : pose.joint_rotations) q.setIdentity();
  pose.root_mm = Eigen::Vector3d(0.0, 0.0, 3000.0);  // Pelvis at the camera's height, 3 m ahead.
  const VmcFrame frame = ToVmcFrame(pose, skeleton, UnityFromCamera());
  // The hips of a 1.70 m person are roughly half its height above the floor.
  EXPECT_GT(frame.hips_position_m.y(), 0.75);
  EXPECT_LT(frame.hips_position_m.y(), 1.05);
  // Unity's z points away from the person towards the camera: the person is at z = −3 m, and
  // their feet are a hip height below the camera.
  EXPECT_NEAR(frame.root_position_m.z(), -3.0, 1e-12);
  EXPECT_NEAR(frame.root_position_m.y(), -frame.hips_position_m.y(), 1e-12);
  for (const auto& q : frame.bone_rotations) EXPECT_NEAR(q.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
}

// A skeleton unlike the default one, as calibration makes: longer forearms and shins, a shorter
// spine. The VMC stream must carry these offsets, not the default proportions'.
Skeleton CalibratedLikeSkeleton() {
  std::vector<Eigen::Vector3d> offsets = Skeleton::Default(1750.0)->rest_offsets();
  for (Joint j : {kRightWrist, kLeftWrist, kRightAnkle, kLeftAnkle}) offsets[j] *= 1.2;
  offsets[kSpine] *= 0.8;
  return *Skeleton::FromRestOffsets(SkeletonTopology::Body(), offsets);
}

// A VMC receiver composes local transforms down Unity's bone hierarchy. Doing that with the
// frame's local rotations and positions must land every driven joint where the fitted skeleton has
// it, mapped by the frame's unity_from_camera: UnityFromCamera() (p ↦ −p), or any other transform
// into Unity's axes (as a floor frame's will be).
TEST(ToVmcFrame, UnityCompositionReproducesTheFittedJoints) {
  const Skeleton skeleton = CalibratedLikeSkeleton();
  const FrameTransform unity_from_floor_like =
      UnityFromCamera() *
      FrameTransform(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 0.2, 0).normalized()).toRotationMatrix(),
                     Eigen::Vector3d(100.0, -1500.0, 250.0));
  std::mt19937 rng(7);
  for (const FrameTransform& unity_from_camera : {UnityFromCamera(), unity_from_floor_like}) {
    for (int trial = 0; trial < 20; ++trial) {
      const SkeletonPose pose = RandomPose(skeleton, rng);
      const VmcFrame frame = ToVmcFrame(pose, skeleton, unity_from_camera);

      std::array<int, kNumJoints> bone_of_joint;
      bone_of_joint.fill(-1);
      for (size_t b = 0; b < kHumanoidBones.size(); ++b) bone_of_joint[kHumanoidBones[b].joint] = b;

      std::array<Eigen::Quaterniond, kNumJoints> world_rotation;
      std::array<Eigen::Vector3d, kNumJoints> world_position_m;
      for (Joint j : kJointsParentFirst) {
        const int b = bone_of_joint[j];
        if (b < 0) continue;  // Not driven over VMC; no driven joint hangs below one.
        if (j == kRootJoint) {
          world_rotation[j] = frame.bone_rotations[b];  // Root/Pos rotation is identity.
          world_position_m[j] = frame.root_position_m + frame.hips_position_m;
        } else {
          const int parent = kJointParent[j];
          world_rotation[j] = world_rotation[parent] * frame.bone_rotations[b];
          world_position_m[j] =
              world_position_m[parent] + world_rotation[parent] * frame.bone_positions_m[b];
          EXPECT_NEAR(frame.bone_positions_m[b].norm() * 1000.0, skeleton.bone_length_mm(j), 1e-9);
        }
        const Eigen::Vector3d expected_m = unity_from_camera.Point(pose.joints_3d_global_mm[j]) / 1000.0;
        EXPECT_LT((world_position_m[j] - expected_m).norm(), 1e-9) << kJointName[j];
      }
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
  EXPECT_FALSE(VmcSender::Create({.host = "no-such-host.invalid", .port = 39539}).ok());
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

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// liblo's own `oscdump` (Debian liblo-tools) is the receiver: what it prints is what any OSC
// implementation would decode from our packets.
TEST(VmcSender, OscdumpReceivesRootAndEveryBoneOfTheGivenSkeleton) {
  const int port = FreeUdpPort();
  const std::string dump_path = std::string(::testing::TempDir()) + "/oscdump.txt";
  const std::string pid_path = dump_path + ".pid";
  const std::string command = "timeout 5 oscdump -L " + std::to_string(port) + " > " + dump_path +
                              " 2>&1 & echo $! > " + pid_path;
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));

  const Skeleton skeleton = CalibratedLikeSkeleton();
  auto sender = VmcSender::Create({.host = "127.0.0.1", .port = port});
  ASSERT_TRUE(sender.ok()) << sender.status().ToString();
  std::mt19937 rng(3);
  const SkeletonPose pose = RandomPose(skeleton, rng);
  for (int i = 0; i < 3; ++i) {
    (*sender)->Send(pose, skeleton, UnityFromCamera());
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  SkeletonPose lost;
  lost.state = TrackingState::kUntracked;
  (*sender)->Send(lost, skeleton, UnityFromCamera());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::system(("kill " + ReadFile(pid_path)).c_str());
  EXPECT_EQ((*sender)->frames_sent(), 4);

  const std::string dump = ReadFile(dump_path);
  EXPECT_NE(dump.find("/VMC/Ext/OK i 1"), std::string::npos) << dump;
  EXPECT_NE(dump.find("/VMC/Ext/OK i 0"), std::string::npos) << dump;
  EXPECT_NE(dump.find("/VMC/Ext/Root/Pos sfffffff \"root\""), std::string::npos) << dump;
  // Every bone, with its local position as oscdump prints it: the given skeleton's rest offset in
  // Unity's axes, m (the Hips carry the hip height instead).
  const VmcFrame frame = ToVmcFrame(pose, skeleton, UnityFromCamera());
  for (size_t b = 0; b < kHumanoidBones.size(); ++b) {
    const Eigen::Vector3d& p = frame.bone_positions_m[b];
    char line[160];
    std::snprintf(line, sizeof(line), "/VMC/Ext/Bone/Pos sfffffff \"%s\" %f %f %f",
                  std::string(kHumanoidBones[b].unity_name).c_str(), static_cast<float>(p.x()),
                  static_cast<float>(p.y()), static_cast<float>(p.z()));
    EXPECT_NE(dump.find(line), std::string::npos) << line << "\n" << dump;
    if (kHumanoidBones[b].joint != kRootJoint) {
      EXPECT_LT((p * 1000.0 + skeleton.rest_offset(kHumanoidBones[b].joint)).norm(), 1e-9);
    }
  }
  // The root's z (metres, Unity frame) as oscdump prints it: −3.2 m for a pelvis 3200 mm ahead.
  char expected_z[32];
  std::snprintf(expected_z, sizeof(expected_z), "%f", static_cast<float>(frame.root_position_m.z()));
  EXPECT_NE(dump.find(expected_z), std::string::npos) << expected_z << "\n" << dump;
}

// A pose with fitted fingers sends Unity's 30 finger bones too, each received by oscdump with its
// local position (the hand joint's rest offset in Unity's axes; a finger's first bone from the
// wrist, through the body's hand joint) and rotation (the hand joint's, in Unity's axes).
TEST(VmcSender, OscdumpReceivesEveryFingerBone) {
  const int port = FreeUdpPort();
  const std::string dump_path = std::string(::testing::TempDir()) + "/oscdump_fingers.txt";
  const std::string pid_path = dump_path + ".pid";
  const std::string command = "timeout 5 oscdump -L " + std::to_string(port) + " > " + dump_path +
                              " 2>&1 & echo $! > " + pid_path;
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));

  const Skeleton skeleton = Skeleton::Default(1700.0, BodyWithHandsTopology()).value();
  std::mt19937 rng(5);
  SkeletonPose pose = RandomPose(Skeleton::Default().value(), rng);
  for (int j = kNumJoints; j < skeleton.num_joints(); ++j) {
    pose.extra_joint_rotations.push_back(RandomRotation(rng, 0.8));
  }
  pose.hands_tracked = HandsTracked{.left = true, .right = false};
  auto sender = VmcSender::Create({.host = "127.0.0.1", .port = port});
  ASSERT_TRUE(sender.ok()) << sender.status().ToString();
  (*sender)->Send(pose, skeleton, UnityFromCamera());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::system(("kill " + ReadFile(pid_path)).c_str());

  const std::string dump = ReadFile(dump_path);
  const VmcFrame frame = ToVmcFrame(pose, skeleton, UnityFromCamera());
  ASSERT_EQ(frame.fingers.size(), 2 * kHumanoidFingerBones.size());
  const FrameTransform unity = UnityFromCamera();
  for (size_t f = 0; f < frame.fingers.size(); ++f) {
    const VmcFrame::Bone& bone = frame.fingers[f];
    const HandSide side = f < kHumanoidFingerBones.size() ? HandSide::kRight : HandSide::kLeft;
    const HumanoidFingerBone& finger = kHumanoidFingerBones[f % kHumanoidFingerBones.size()];
    EXPECT_EQ(bone.unity_name, std::string(side == HandSide::kRight ? "Right" : "Left") +
                                   std::string(finger.unity_name));
    const int joint = HandJointId(side, finger.hand_joint);
    Eigen::Vector3d offset = skeleton.rest_offset(joint);
    if (kHandJointParent[finger.hand_joint] < 0) {
      offset += skeleton.rest_offset(side == HandSide::kRight ? kRightHand : kLeftHand);
    }
    EXPECT_LT((1000.0 * bone.position_m - unity.Direction(offset)).norm(), 1e-9) << bone.unity_name;
    const Eigen::Matrix3d expected =
        unity.Rotation(pose.extra_joint_rotations[joint - kNumJoints].toRotationMatrix());
    EXPECT_LT(bone.rotation.angularDistance(Eigen::Quaterniond(expected)), 1e-9) << bone.unity_name;
    char line[200];
    std::snprintf(line, sizeof(line), "/VMC/Ext/Bone/Pos sfffffff \"%s\" %f %f %f %f %f %f %f",
                  bone.unity_name.c_str(), static_cast<float>(bone.position_m.x()),
                  static_cast<float>(bone.position_m.y()), static_cast<float>(bone.position_m.z()),
                  static_cast<float>(bone.rotation.x()), static_cast<float>(bone.rotation.y()),
                  static_cast<float>(bone.rotation.z()), static_cast<float>(bone.rotation.w()));
    EXPECT_NE(dump.find(line), std::string::npos) << line << "\n" << dump;
  }
  // 16 body bones and 30 finger bones in the one bundle.
  size_t bones = 0;
  for (size_t at = dump.find("/VMC/Ext/Bone/Pos"); at != std::string::npos;
       at = dump.find("/VMC/Ext/Bone/Pos", at + 1)) {
    ++bones;
  }
  EXPECT_EQ(bones, kHumanoidBones.size() + 2 * kHumanoidFingerBones.size());
}

TEST(VmcSender, AnUnreachableOrSilentReceiverNeverHoldsUpTheSender) {
  const Skeleton skeleton = CalibratedLikeSkeleton();
  std::mt19937 rng(5);
  const SkeletonPose pose = RandomPose(skeleton, rng);
  // 192.0.2.1 is TEST-NET-1 (RFC 5737, routed nowhere); a loopback port nobody listens on answers
  // with ICMP "port unreachable", which fails later sends on some systems.
  for (const VmcSenderOptions& options :
       {VmcSenderOptions{.host = "192.0.2.1", .port = 39539},
        VmcSenderOptions{.host = "127.0.0.1", .port = FreeUdpPort()}}) {
    auto sender = VmcSender::Create(options);
    ASSERT_TRUE(sender.ok()) << sender.status().ToString();
    constexpr int kFrames = 300;  // 10 s of a 30 frames/s run.
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kFrames; ++i) (*sender)->Send(pose, skeleton, UnityFromCamera());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0) << options.host << ": " << kFrames << " frames took " << seconds << " s";
    EXPECT_EQ((*sender)->frames_sent() + (*sender)->send_failures(), kFrames) << options.host;
  }
}

}  // namespace
}  // namespace vnect
