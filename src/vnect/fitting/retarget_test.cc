#include "vnect/fitting/retarget.h"

#include <gtest/gtest.h>

#include "vnect/fitting/test_util.h"

namespace vnect::fitting {
namespace {

TEST(Retarget, ReplacesBoneLengthsAndKeepsDirections) {
  std::mt19937 rng(31);
  const Skeleton observed_skeleton = Skeleton::Default(1950.0).value();
  const Skeleton skeleton = Skeleton::Default(1600.0).value();
  const Joints3D observed = BodyJoints(
      ForwardKinematics(observed_skeleton, testing::RandomRotations(rng, 1.5), Eigen::Vector3d::Zero()));
  std::array<bool, kNumJoints> present;
  present.fill(true);
  std::array<bool, kNumJoints> retargeted;
  const Joints3D out = Retarget(skeleton, observed, present, &retargeted);
  EXPECT_EQ(out[kPelvis], Eigen::Vector3d::Zero());
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_TRUE(retargeted[j]);
    const int parent = kJointParent[j];
    if (parent < 0) continue;
    const Eigen::Vector3d bone = out[j] - out[parent];
    EXPECT_NEAR(bone.norm(), skeleton.bone_length_mm(j), 1e-9) << kJointName[j];
    EXPECT_NEAR(bone.normalized().dot((observed[j] - observed[parent]).normalized()), 1.0, 1e-12);
  }
}

TEST(Retarget, MarksTheSubtreeBelowAMissingJoint) {
  const Skeleton skeleton = Skeleton::Default().value();
  Joints3D observed = BodyJoints(skeleton.RestPositions());
  std::array<bool, kNumJoints> present;
  present.fill(true);
  present[kRightElbow] = false;
  std::array<bool, kNumJoints> retargeted;
  Retarget(skeleton, observed, present, &retargeted);
  for (int j : {kRightElbow, kRightWrist, kRightHand}) EXPECT_FALSE(retargeted[j]) << kJointName[j];
  for (int j : {kRightShoulder, kLeftWrist, kHeadTop, kRightToe}) EXPECT_TRUE(retargeted[j]);
}

}  // namespace
}  // namespace vnect::fitting
