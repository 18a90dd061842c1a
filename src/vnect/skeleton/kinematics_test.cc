#include "vnect/skeleton/kinematics.h"

#include <random>

#include <gtest/gtest.h>

#include "vnect/geometry/rotation.h"

namespace vnect {
namespace {

JointRotations RandomRotations(std::mt19937& rng, double max_angle_rad) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  JointRotations r = IdentityRotations();
  for (int j = 0; j < kNumJoints; ++j) {
    if (SkeletonTopology::Body()->children(j).empty()) continue;  // Leaves move nothing.
    r[j] = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * max_angle_rad * u(rng));
  }
  return r;
}

TEST(ForwardKinematics, IdentityGivesTheRestPoseAtTheRoot) {
  const Skeleton s = Skeleton::Default().value();
  const Eigen::Vector3d root(100, -50, 3000);
  const JointPositions p = ForwardKinematics(s, IdentityRotations(), root);
  const auto rest = s.RestPositions();
  for (int j = 0; j < kNumJoints; ++j) EXPECT_LT((p[j] - (rest[j] + root)).norm(), 1e-9);
}

TEST(ForwardKinematics, KeepsBoneLengthsAndMovesOnlyDescendants) {
  const Skeleton s = Skeleton::Default().value();
  std::mt19937 rng(1);
  const JointRotations r = RandomRotations(rng, 2.0);
  const JointPositions p = ForwardKinematics(s, r, Eigen::Vector3d(0, 0, 3000));
  for (int j = 0; j < kNumJoints; ++j) {
    if (kJointParent[j] < 0) continue;
    EXPECT_NEAR((p[j] - p[kJointParent[j]]).norm(), s.bone_length_mm(j), 1e-9) << kJointName[j];
  }
  // Bending the right elbow moves the wrist and hand only.
  JointRotations bent = r;
  bent[kRightElbow] = bent[kRightElbow] * ExpSO3(Eigen::Vector3d(0, 0, 0.5));
  const JointPositions q = ForwardKinematics(s, bent, Eigen::Vector3d(0, 0, 3000));
  for (int j = 0; j < kNumJoints; ++j) {
    const bool moves = j == kRightWrist || j == kRightHand;
    EXPECT_EQ((q[j] - p[j]).norm() > 1e-6, moves) << kJointName[j];
  }
}

TEST(AlignToPositions, RecoversAnyPoseOfTheSameSkeleton) {
  const Skeleton s = Skeleton::Default().value();
  std::mt19937 rng(7);
  std::array<bool, kNumJoints> present;
  present.fill(true);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d root(50, 20, 2500);
    const JointPositions target = ForwardKinematics(s, RandomRotations(rng, 2.5), root);
    const JointPositions fitted = ForwardKinematics(s, AlignToPositions(s, target, present), root);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_LT((fitted[j] - target[j]).norm(), 1e-6) << "trial " << trial << " " << kJointName[j];
    }
  }
}

TEST(AlignToPositions, SkipsMissingJoints) {
  const Skeleton s = Skeleton::Default().value();
  std::mt19937 rng(3);
  const JointPositions target = ForwardKinematics(s, RandomRotations(rng, 1.0), Eigen::Vector3d::Zero());
  std::array<bool, kNumJoints> present;
  present.fill(true);
  present[kLeftElbow] = false;
  JointPositions corrupted = target;
  corrupted[kLeftElbow] = Eigen::Vector3d::Constant(1e6);  // Must not be looked at.
  const JointPositions fitted = ForwardKinematics(s, AlignToPositions(s, corrupted, present),
                                            Eigen::Vector3d::Zero());
  for (int j : {kRightWrist, kLeftKnee, kHeadTop, kRightToe}) {
    EXPECT_LT((fitted[j] - target[j]).norm(), 1e-6) << kJointName[j];
  }
  EXPECT_LT(fitted[kLeftElbow].norm(), 2000.0);
}

}  // namespace
}  // namespace vnect
