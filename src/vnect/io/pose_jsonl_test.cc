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

TEST(PoseJsonl, RoundTripsGroundContactsAndWorldJoints) {
  SkeletonPose pose = MakePose(2);
  pose.ground = GroundEstimate{GroundState::kEstimated,
                               GroundPlane{Eigen::Vector3d(0.1, -0.99, 0.05).normalized(), 950.5}};
  pose.contacts = FootContacts{true, false, false, true};
  Joints3D world;
  for (int j = 0; j < kNumJoints; ++j) world[j] = {j * 3.0, 900.0 - j, -j * 0.5};
  pose.joints_3d_world_mm = world;
  const nlohmann::json line = PoseToJson(pose);
  EXPECT_EQ(line["ground"]["state"], "estimated");
  EXPECT_EQ(line["contacts"]["r_ankle"], true);
  EXPECT_EQ(line["contacts"]["l_ankle"], false);
  const auto got = PoseFromJson(line, {"p.jsonl", 1});
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  ASSERT_TRUE(got->ground.has_value() && got->ground->plane.has_value());
  EXPECT_EQ(got->ground->state, GroundState::kEstimated);
  EXPECT_NEAR((got->ground->plane->normal - pose.ground->plane->normal).norm(), 0.0, 1e-5);
  EXPECT_DOUBLE_EQ(got->ground->plane->offset_mm, 950.5);
  EXPECT_EQ(*got->contacts, *pose.contacts);
  ASSERT_TRUE(got->joints_3d_world_mm.has_value());
  EXPECT_NEAR(((*got->joints_3d_world_mm)[kLeftToe] - world[kLeftToe]).norm(), 0.0, 1e-3);

  // Nothing known yet: the plane's fields are null.
  pose.ground = GroundEstimate{};
  const nlohmann::json estimating = PoseToJson(pose);
  EXPECT_TRUE(estimating["ground"]["normal"].is_null());
  const auto back = PoseFromJson(estimating, {"p.jsonl", 1});
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_FALSE(back->ground->plane.has_value());
}

TEST(PoseJsonl, RoundTripsFittedHandsAndLeavesThemOutWithout) {
  EXPECT_FALSE(PoseToJson(MakePose(1)).contains("hands_tracked"));
  SkeletonPose pose = MakePose(1);
  for (int i = 0; i < 40; ++i) {
    pose.extra_joints_3d_global_mm.push_back(Eigen::Vector3d(i, -2.5 * i, 900.0 + i));
    pose.extra_joint_rotations.push_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(0.02 * i, Eigen::Vector3d::UnitZ())));
  }
  pose.hands_tracked = HandsTracked{.left = true, .right = false};
  const nlohmann::json line = PoseToJson(pose);
  ASSERT_EQ(line.at("hand_joints_3d_global").size(), 40u);
  const auto read = PoseFromJson(line, {"poses.jsonl", 1});
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ASSERT_TRUE(read->hands_tracked.has_value());
  EXPECT_TRUE(read->hands_tracked->left);
  EXPECT_FALSE(read->hands_tracked->right);
  ASSERT_EQ(read->extra_joints_3d_global_mm.size(), 40u);
  for (int i = 0; i < 40; ++i) {
    EXPECT_LT((read->extra_joints_3d_global_mm[i] - pose.extra_joints_3d_global_mm[i]).norm(), 1e-9);
    EXPECT_LT(read->extra_joint_rotations[i].angularDistance(pose.extra_joint_rotations[i]), 1e-5);
  }
  nlohmann::json bad = line;
  bad["hand_joint_rotations"].erase(0);
  const auto refused = PoseFromJson(bad, {"poses.jsonl", 2});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("hand_joint_rotations"), std::string::npos);
}

TEST(PoseJsonl, BadGroundAndContactsAreFieldErrors) {
  nlohmann::json given_without_plane = PoseToJson(MakePose(0));
  given_without_plane["ground"] = {{"state", "given"}, {"normal", nullptr}};
  nlohmann::json not_unit = PoseToJson(MakePose(0));
  not_unit["ground"] = {{"state", "estimated"}, {"normal", {0, 2, 0}}, {"offset_mm", 1}};
  nlohmann::json bad_contact = PoseToJson(MakePose(0));
  bad_contact["contacts"] = {{"r_ankle", 1}};
  const std::pair<nlohmann::json, std::string> cases[] = {
      {given_without_plane, "field 'ground.normal'"},
      {not_unit, "field 'ground.normal': not a unit vector"},
      {bad_contact, "field 'contacts.r_ankle'"},
  };
  for (const auto& [line, expected] : cases) {
    const auto got = PoseFromJson(line, {"p.jsonl", 3});
    ASSERT_FALSE(got.ok()) << expected;
    EXPECT_NE(got.status().message().find(expected), std::string::npos) << got.status().message();
  }
}

TEST(PoseJsonl, JointConfidenceRoundTripsAndIsChecked) {
  SkeletonPose pose = MakePose(1);
  EXPECT_FALSE(PoseToJson(pose).contains("joint_confidence"));  // Absent unless set.
  std::array<double, kNumJoints> confidence;
  for (int j = 0; j < kNumJoints; ++j) confidence[j] = j / 20.0;
  pose.joint_confidence = confidence;
  const nlohmann::json line = PoseToJson(pose);
  ASSERT_EQ(line["joint_confidence"].size(), static_cast<size_t>(kNumJoints));
  const auto got = PoseFromJson(line, {"p.jsonl", 1});
  ASSERT_TRUE(got.ok()) << got.status().ToString();
  ASSERT_TRUE(got->joint_confidence.has_value());
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR((*got->joint_confidence)[j], j / 20.0, 1e-3);

  nlohmann::json too_high = line;
  too_high["joint_confidence"][3] = 1.5;
  nlohmann::json too_short = line;
  too_short["joint_confidence"].erase(0);
  for (const auto& [bad, expected] :
       {std::pair{too_high, "field 'joint_confidence[3]': outside [0, 1]"},
        std::pair{too_short, "field 'joint_confidence': expected an array of 21"}}) {
    const auto result = PoseFromJson(bad, {"p.jsonl", 2});
    ASSERT_FALSE(result.ok()) << expected;
    EXPECT_NE(result.status().message().find(expected), std::string::npos)
        << result.status().message();
  }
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
