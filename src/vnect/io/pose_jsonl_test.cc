#include "vnect/io/pose_jsonl.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace vnect {
namespace {

SkeletonPose MakePose(int64_t frame) {
  SkeletonPose pose;
  pose.frame = frame;
  pose.timestamp_us = frame * 40'000;
  pose.state = TrackingState::kTracked;
  pose.root_mm = {10.0, -20.0, 3000.0 + frame};
  for (int j = 0; j < kNumJoints; ++j) {
    pose.joints_3d_mm[j] = {j * 1.5, -j * 20.0, j * 0.25};
    pose.joints_3d_global_mm[j] = pose.joints_3d_mm[j] + pose.root_mm;
    pose.joint_rotations[j] =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * j, Eigen::Vector3d(1, 2, 3).normalized()));
  }
  pose.fit = {7, 12.5, 850};
  return pose;
}

std::string WriteFile(const std::string& name, const std::string& content) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

TEST(PoseJsonl, RoundTripsEveryField) {
  SkeletonPose pose = MakePose(3);
  pose.state = TrackingState::kDetected;
  Keypoints2D k{};
  k[kNeck] = {{640.5, 100.25}, 0.75};
  pose.keypoints_2d = k;
  pose.box = BoundingBox{1, 2, 300, 400};
  SkeletonPose untracked;
  untracked.frame = 4;
  untracked.timestamp_us = 160'000;
  std::ostringstream out;
  WritePoseLine(pose, out);
  WritePoseLine(untracked, out);
  const auto read = ReadPoses(WriteFile("poses_ok.jsonl", out.str()));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ASSERT_EQ(read->size(), 2u);
  const SkeletonPose& got = (*read)[0];
  EXPECT_EQ(got.frame, 3);
  EXPECT_EQ(got.state, TrackingState::kDetected);
  EXPECT_NEAR((got.root_mm - pose.root_mm).norm(), 0.0, 1e-9);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR((got.joints_3d_global_mm[j] - pose.joints_3d_global_mm[j]).norm(), 0.0, 1e-3);
    EXPECT_NEAR((got.joints_3d_mm[j] - pose.joints_3d_mm[j]).norm(), 0.0, 1e-3);
    EXPECT_LT(got.joint_rotations[j].angularDistance(pose.joint_rotations[j]), 1e-5);
  }
  EXPECT_EQ(got.fit.iterations, 7);
  EXPECT_DOUBLE_EQ(got.fit.cost, 12.5);
  EXPECT_EQ(got.fit.time_us, 850);
  ASSERT_TRUE(got.keypoints_2d.has_value());
  EXPECT_DOUBLE_EQ((*got.keypoints_2d)[kNeck].confidence, 0.75);
  ASSERT_TRUE(got.box.has_value());
  EXPECT_DOUBLE_EQ(got.box->y_max, 400);
  EXPECT_EQ((*read)[1].state, TrackingState::kUntracked);
}

TEST(PoseJsonl, RotationsAreWxyzQuaternions) {
  SkeletonPose pose = MakePose(0);
  pose.joint_rotations[kPelvis] = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
  const nlohmann::json line = PoseToJson(pose);
  EXPECT_EQ(line["joint_rotations"][kPelvis], nlohmann::json({0.5, 0.5, -0.5, 0.5}));
}

TEST(PoseJsonl, TruthLineWithOnlyGlobalJointsDerivesTheRest) {
  SkeletonPose pose = MakePose(0);
  const nlohmann::json truth = PoseToJson(pose, {.rotations = false, .fit = false});
  EXPECT_FALSE(truth.contains("joint_rotations"));
  EXPECT_FALSE(truth.contains("fit"));
  nlohmann::json minimal = {
      {"frame", 5}, {"timestamp_us", 9}, {"joints_3d_global", truth["joints_3d_global"]}};
  const auto got = PoseFromJson(minimal, {"t.jsonl", 1});
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  EXPECT_EQ(got->state, TrackingState::kTracked);
  EXPECT_NEAR((got->root_mm - pose.joints_3d_global_mm[kPelvis]).norm(), 0.0, 1e-9);
  EXPECT_NEAR(got->joints_3d_mm[kPelvis].norm(), 0.0, 1e-9);
  EXPECT_TRUE(got->joint_rotations[kNeck].isApprox(Eigen::Quaterniond::Identity()));
}

TEST(PoseJsonl, BadLinesNameFileLineAndField) {
  std::ostringstream good;
  WritePoseLine(MakePose(0), good);
  nlohmann::json bad_quat = PoseToJson(MakePose(1));
  bad_quat["joint_rotations"][2] = {2, 0, 0, 0};
  nlohmann::json bad_state = PoseToJson(MakePose(1));
  bad_state["state"] = "lost";
  nlohmann::json short_joints = PoseToJson(MakePose(1));
  short_joints["joints_3d_global"].erase(0);
  const std::pair<nlohmann::json, std::string> cases[] = {
      {bad_quat, "field 'joint_rotations[2]': not a unit quaternion"},
      {bad_state, "field 'state'"},
      {short_joints, "field 'joints_3d_global': expected 21 joints, got 20"},
      {PoseToJson(MakePose(0)), "field 'frame': 0 does not increase"},
  };
  for (const auto& [line, expected] : cases) {
    const std::string path = WriteFile("poses_bad.jsonl", good.str() + line.dump() + "\n");
    const auto read = ReadPoses(path);
    ASSERT_FALSE(read.ok()) << expected;
    EXPECT_NE(read.status().message().find(path + ":2: " + expected), std::string::npos)
        << read.status().message();
  }
}

}  // namespace
}  // namespace vnect
