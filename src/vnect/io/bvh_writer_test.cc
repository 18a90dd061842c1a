#include "vnect/io/bvh_writer.h"

#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "vnect/geometry/rotation.h"
#include "vnect/io/bvh_reader.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect {
namespace {

// Poses of `skeleton` with random rotations (up to 3 rad per joint) and roots in front of a camera.
std::vector<SkeletonPose> RandomPoses(const Skeleton& skeleton, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<SkeletonPose> poses;
  for (int f = 0; f < count; ++f) {
    JointRotations r = IdentityRotations();
    for (int j = 0; j < kNumJoints; ++j) {
      if (Children().count[j] > 0) r[j] = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 1.7);
    }
    SkeletonPose pose;
    pose.frame = f;
    pose.timestamp_us = f * 33'333;
    pose.state = TrackingState::kTracked;
    pose.root_mm = Eigen::Vector3d(300 * u(rng), 200 * u(rng), 3000 + 500 * u(rng));
    pose.joints_3d_global_mm = ForwardKinematics(skeleton, r, pose.root_mm);
    for (int j = 0; j < kNumJoints; ++j) pose.joint_rotations[j] = Eigen::Quaterniond(r[j]);
    poses.push_back(pose);
  }
  return poses;
}

TEST(WriteBvh, ForwardKinematicsOfTheChannelsReproducesTheJoints) {
  const Skeleton skeleton = Skeleton::Default().value();
  std::vector<SkeletonPose> poses = RandomPoses(skeleton, 50, 1);
  for (double units_per_mm : {0.1, 1.0}) {
    std::ostringstream out;
    BvhWriterOptions options;
    options.units_per_mm = units_per_mm;
    ASSERT_TRUE(WriteBvh(skeleton, poses, options, out).ok());
    auto clip = ParseBvh(out.str(), "written.bvh");
    ASSERT_TRUE(clip.ok()) << clip.status().ToString();
    ASSERT_EQ(clip->num_frames(), 50);
    ASSERT_EQ(clip->joints.size(), static_cast<size_t>(kNumJoints));
    for (int f = 0; f < clip->num_frames(); ++f) {
      const std::vector<Eigen::Isometry3d> world = BvhForwardKinematics(*clip, f);
      for (size_t b = 0; b < clip->joints.size(); ++b) {
        const auto joint = JointFromName(clip->joints[b].name);
        ASSERT_TRUE(joint.has_value()) << clip->joints[b].name;
        // Back from Y-up file units to camera-space mm.
        const Eigen::Vector3d t = world[b].translation() / units_per_mm;
        const Eigen::Vector3d in_cam(t.x(), -t.y(), -t.z());
        EXPECT_LT((in_cam - poses[f].joints_3d_global_mm[*joint]).norm(), 1.0)
            << "frame " << f << " " << clip->joints[b].name;
      }
    }
  }
}

TEST(WriteBvh, FollowsTheFormatRulesImportersNeed) {
  const Skeleton skeleton = Skeleton::Default().value();
  std::vector<SkeletonPose> poses = RandomPoses(skeleton, 3, 2);
  poses[1].state = TrackingState::kUntracked;  // Repeats frame 0.
  std::ostringstream out;
  BvhWriterOptions options;
  options.frame_time_s = 1.0 / 120.0;
  ASSERT_TRUE(WriteBvh(skeleton, poses, options, out).ok());
  const std::string text = out.str();
  std::istringstream lines(text);
  std::string line;
  int roots = 0, braces_open = 0, braces_close = 0, frame_lines = -1;
  std::vector<std::string> frames;
  while (std::getline(lines, line)) {
    const std::string trimmed = line.substr(line.find_first_not_of(' ') == std::string::npos
                                                ? line.size()
                                                : line.find_first_not_of(' '));
    if (trimmed.rfind("ROOT", 0) == 0) ++roots;
    if (trimmed.find('{') != std::string::npos) {
      EXPECT_EQ(trimmed, "{");
      ++braces_open;
    }
    if (trimmed.find('}') != std::string::npos) {
      EXPECT_EQ(trimmed, "}");
      ++braces_close;
    }
    if (trimmed.rfind("CHANNELS", 0) == 0) {
      EXPECT_TRUE(trimmed == "CHANNELS 3 Zrotation Xrotation Yrotation" ||
                  trimmed == "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation")
          << trimmed;
    }
    if (trimmed.rfind("Frame Time:", 0) == 0) {
      EXPECT_EQ(trimmed, "Frame Time: 0.00833333");
      frame_lines = 0;
      continue;
    }
    if (frame_lines >= 0) frames.push_back(trimmed);
  }
  EXPECT_EQ(roots, 1);
  EXPECT_EQ(braces_open, braces_close);
  EXPECT_EQ(braces_open, kNumJoints + 5);  // 21 joints and 5 End Sites.
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1], frames[0]);
  EXPECT_NE(frames[2], frames[0]);
  EXPECT_NE(text.find("Frames: 3\n"), std::string::npos);
}

TEST(WriteBvh, RejectsBadOptions) {
  std::ostringstream out;
  BvhWriterOptions options;
  options.frame_time_s = 0.0;
  EXPECT_FALSE(WriteBvh(Skeleton::Default().value(), {}, options, out).ok());
}

}  // namespace
}  // namespace vnect
