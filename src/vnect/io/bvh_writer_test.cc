#include "vnect/io/bvh_writer.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/geometry/output_frames.h"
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
      if (!skeleton.topology().children(j).empty()) r[j] = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 1.7);
    }
    SkeletonPose pose;
    pose.frame = f;
    pose.timestamp_us = f * 33'333;
    pose.state = TrackingState::kTracked;
    pose.root_mm = Eigen::Vector3d(300 * u(rng), 200 * u(rng), 3000 + 500 * u(rng));
    pose.joints_3d_global_mm = BodyJoints(ForwardKinematics(skeleton, r, pose.root_mm));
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

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(BvhFileWriter, StreamsTheSameFileAsWriteBvhAndCommitsItAtFinish) {
  const fs::path dir = testing::FreshTempDir("bvh_writer_test", "stream");
  const Skeleton skeleton = Skeleton::Default().value();
  std::vector<SkeletonPose> poses = RandomPoses(skeleton, 40, 3);
  poses[0].state = TrackingState::kUntracked;  // The rest pose at the origin.
  poses[17].state = TrackingState::kUntracked;  // Repeats frame 16.
  BvhWriterOptions options;
  options.frame_time_s = 0.04;
  std::ostringstream expected;
  ASSERT_TRUE(WriteBvh(skeleton, poses, options, expected).ok());

  const fs::path path = dir / "motion.bvh";
  auto writer = BvhFileWriter::Open(path.string(), options);
  ASSERT_TRUE(writer.ok()) << writer.status().ToString();
  for (const SkeletonPose& pose : poses) {
    ASSERT_TRUE((*writer)->WriteFrame(pose, BvhFromCamera()).ok());
  }
  EXPECT_FALSE(fs::exists(path)) << "nothing under the final name before Finish";
  EXPECT_GT(fs::file_size(path.string() + ".frames.tmp"), 40u * 100u) << "frames are on disk";
  ASSERT_TRUE((*writer)->Finish(skeleton).ok());
  EXPECT_EQ((*writer)->frames(), 40);
  EXPECT_EQ(ReadFile(path), expected.str());
  writer->reset();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "the temporaries are gone";
  fs::remove_all(dir);
}

TEST(BvhFileWriter, WritesTheHierarchyOfTheSkeletonItIsFinishedWith) {
  // Calibration replaces the skeleton mid-run: the file's rest pose is the final one.
  const fs::path dir = testing::FreshTempDir("bvh_writer_test", "calibrated");
  const Skeleton first = Skeleton::Default(1600.0).value();
  const Skeleton last = Skeleton::Default(1900.0).value();
  const fs::path path = dir / "motion.bvh";
  auto writer = BvhFileWriter::Open(path.string(), {});
  ASSERT_TRUE(writer.ok());
  for (const SkeletonPose& pose : RandomPoses(first, 5, 4)) {
    ASSERT_TRUE((*writer)->WriteFrame(pose, BvhFromCamera()).ok());
  }
  ASSERT_TRUE((*writer)->Finish(last).ok());
  auto clip = ParseBvh(ReadFile(path), path.string());
  ASSERT_TRUE(clip.ok()) << clip.status().ToString();
  EXPECT_EQ(clip->num_frames(), 5);
  for (const auto& joint : clip->joints) {
    const int j = *JointFromName(joint.name);
    EXPECT_NEAR(joint.offset.norm(), 0.1 * last.bone_length_mm(j), 1e-5) << joint.name;
  }
  fs::remove_all(dir);
}

// A frame's root goes through the transform given with it (a floor frame's, later): forward
// kinematics of the file reproduces bvh_from_camera of the fitted joints.
TEST(BvhFileWriter, WritesEachFrameInTheTransformGivenWithIt) {
  const fs::path dir = testing::FreshTempDir("bvh_writer_test", "frame");
  const Skeleton skeleton = Skeleton::Default().value();
  const std::vector<SkeletonPose> poses = RandomPoses(skeleton, 10, 5);
  const fs::path path = dir / "motion.bvh";
  BvhWriterOptions options;
  options.units_per_mm = 1.0;
  auto writer = BvhFileWriter::Open(path.string(), options);
  ASSERT_TRUE(writer.ok());
  std::vector<FrameTransform> transforms;
  for (size_t f = 0; f < poses.size(); ++f) {
    const FrameTransform level_from_tilted(
        Eigen::AngleAxisd(0.05 * f, Eigen::Vector3d::UnitX()).toRotationMatrix(),
        Eigen::Vector3d(0.0, 1200.0 + f, -10.0 * f));
    transforms.push_back(level_from_tilted * BvhFromCamera());
    ASSERT_TRUE((*writer)->WriteFrame(poses[f], transforms.back()).ok());
  }
  ASSERT_TRUE((*writer)->Finish(skeleton).ok());
  auto clip = ParseBvh(ReadFile(path), path.string());
  ASSERT_TRUE(clip.ok()) << clip.status().ToString();
  for (int f = 0; f < clip->num_frames(); ++f) {
    const std::vector<Eigen::Isometry3d> world = BvhForwardKinematics(*clip, f);
    for (size_t b = 0; b < clip->joints.size(); ++b) {
      const int j = *JointFromName(clip->joints[b].name);
      EXPECT_LT((world[b].translation() - transforms[f].Point(poses[f].joints_3d_global_mm[j])).norm(),
                1e-3)
          << "frame " << f << " " << clip->joints[b].name;
    }
  }
  fs::remove_all(dir);
}

TEST(BvhFileWriter, LeavesNothingWithoutFinish) {
  const fs::path dir = testing::FreshTempDir("bvh_writer_test", "abandoned");
  {
    auto writer = BvhFileWriter::Open((dir / "motion.bvh").string(), {});
    ASSERT_TRUE(writer.ok());
    const Skeleton skeleton = Skeleton::Default().value();
    ASSERT_TRUE((*writer)->WriteFrame(RandomPoses(skeleton, 1, 6)[0], BvhFromCamera()).ok());
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_FALSE(BvhFileWriter::Open("/no/such/folder/motion.bvh", {}).ok());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vnect
