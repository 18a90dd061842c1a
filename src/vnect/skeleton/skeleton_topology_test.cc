#include "vnect/skeleton/skeleton_topology.h"

#include <random>

#include <gtest/gtest.h>

#include "vnect/core/joints.h"
#include "vnect/geometry/rotation.h"
#include "vnect/skeleton/hand_topology.h"
#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/skeleton/skeleton_calibrator.h"

namespace vnect {
namespace {

TEST(SkeletonTopology, BodyIsCoreJoints) {
  const SkeletonTopology& body = *SkeletonTopology::Body();
  ASSERT_EQ(body.num_joints(), kNumJoints);
  EXPECT_EQ(body.root(), kRootJoint);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(body.name(j), kJointName[j]);
    EXPECT_EQ(body.parent(j), kJointParent[j]);
    EXPECT_EQ(body.parent_first()[j], kJointsParentFirst[j]);
  }
  EXPECT_EQ(body.children(kPelvis), (std::vector<int>{kRightHip, kLeftHip, kSpine}));
  EXPECT_EQ(body.Find("l_toe"), std::optional<int>(kLeftToe));
  EXPECT_FALSE(body.Find("tail").has_value());
  EXPECT_TRUE(body.IsAncestor(kSpine, kLeftWrist));
  EXPECT_FALSE(body.IsAncestor(kLeftWrist, kLeftWrist));
}

TEST(SkeletonTopology, RejectsWhatIsNoTree) {
  auto create = [](std::vector<JointSpec> joints, std::vector<int> order) {
    return SkeletonTopology::Create(std::move(joints), std::move(order)).status().code();
  };
  EXPECT_EQ(create({{"a", -1}, {"b", 0}}, {0, 1}), StatusCode::kOk);
  EXPECT_EQ(create({}, {}), StatusCode::kInvalidArgument);
  EXPECT_EQ(create({{"a", -1}, {"b", -1}}, {0, 1}), StatusCode::kInvalidArgument);  // Two roots.
  EXPECT_EQ(create({{"a", -1}, {"a", 0}}, {0, 1}), StatusCode::kInvalidArgument);   // Same name.
  EXPECT_EQ(create({{"a", -1}, {"", 0}}, {0, 1}), StatusCode::kInvalidArgument);    // No name.
  EXPECT_EQ(create({{"a", -1}, {"b", 5}}, {0, 1}), StatusCode::kInvalidArgument);   // No parent.
  EXPECT_EQ(create({{"a", -1}, {"b", 0}}, {1, 0}), StatusCode::kInvalidArgument);   // Child first.
  EXPECT_EQ(create({{"a", -1}, {"b", 0}}, {0, 0}), StatusCode::kInvalidArgument);   // Twice.
  // A cycle (b ↔ c) can never be put parents first.
  EXPECT_EQ(create({{"a", -1}, {"b", 2}, {"c", 1}}, {0, 1, 2}), StatusCode::kInvalidArgument);
  // Attached joints hang from existing ones.
  EXPECT_FALSE(SkeletonTopology::Body()->WithJoints({{"x", 40}}).ok());
  EXPECT_FALSE(SkeletonTopology::Body()->WithJoints({{"neck", kHead}}).ok());
}

TEST(HandTopology, AttachesTwentyJointsUnderEachHandInMediaPipeOrder) {
  const SkeletonTopology& t = *BodyWithHandsTopology();
  ASSERT_EQ(t.num_joints(), kNumJoints + 2 * kNumHandJoints);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(t.name(j), kJointName[j]);
  EXPECT_EQ(t.name(HandJointId(HandSide::kRight, 0)), "r_thumb_cmc");
  EXPECT_EQ(t.name(HandJointId(HandSide::kLeft, kNumHandJoints - 1)), "l_pinky_tip");
  EXPECT_EQ(t.parent(HandJointId(HandSide::kRight, 0)), kRightHand);
  EXPECT_EQ(t.parent(HandJointId(HandSide::kLeft, 16)), kLeftHand);  // l_pinky_mcp.
  EXPECT_EQ(t.parent(HandJointId(HandSide::kLeft, 17)), HandJointId(HandSide::kLeft, 16));
  EXPECT_EQ(t.children(kRightHand).size(), 5u);
  EXPECT_TRUE(t.children(HandJointId(HandSide::kRight, 3)).empty());  // r_thumb_tip.
}

TEST(HandTopology, DefaultSkeletonKeepsTheBodyAndScalesTheFingersWithIt) {
  for (double height : {1500.0, 1700.0}) {
    const Skeleton body = Skeleton::Default(height).value();
    const Skeleton hands = Skeleton::Default(height, BodyWithHandsTopology()).value();
    EXPECT_EQ(hands.HeightMm(), body.HeightMm());
    for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(hands.rest_offset(j), body.rest_offset(j));
    // A middle finger (proximal to tip) of about 92 mm at 1.7 m, in proportion.
    double middle = 0.0;
    for (int i = 9; i <= 11; ++i) middle += hands.bone_length_mm(HandJointId(HandSide::kLeft, i));
    EXPECT_NEAR(middle, 92.0 * height / 1700.0, 8.0);
    // Mirror images: the left hand's offsets are the right's across x.
    const Eigen::Vector3d r = hands.rest_offset(HandJointId(HandSide::kRight, 0));
    const Eigen::Vector3d l = hands.rest_offset(HandJointId(HandSide::kLeft, 0));
    EXPECT_NEAR(r.x(), -l.x(), 1e-12);
    EXPECT_NEAR(r.z(), l.z(), 1e-12);
  }
  // A joint nobody has proportions for, and a topology that is not the body's.
  const auto tail = SkeletonTopology::Body()->WithJoints({{"tail", kPelvis}}).value();
  EXPECT_FALSE(Skeleton::Default(1700.0, tail).ok());
  const auto other = SkeletonTopology::Create({{"a", -1}, {"b", 0}}, {0, 1}).value();
  EXPECT_FALSE(Skeleton::FromRestOffsets(other, {Eigen::Vector3d::Zero(), {0, 10, 0}}).ok());
}

TEST(HandTopology, KinematicsAndCalibrationTakeAJointWithFiveChildren) {
  const Skeleton base = Skeleton::Default(1700.0, BodyWithHandsTopology()).value();
  // The subject: longer fingers on the right hand.
  std::vector<Eigen::Vector3d> offsets = base.rest_offsets();
  for (int i = 0; i < kNumHandJoints; ++i) offsets[HandJointId(HandSide::kRight, i)] *= 1.15;
  const Skeleton subject = base.WithRestOffsets(offsets).value();
  const int n = subject.num_joints();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SkeletonCalibrator calibrator(base);
  std::unique_ptr<bool[]> present(new bool[n]);
  std::fill(present.get(), present.get() + n, true);
  for (int frame = 0; frame < 40; ++frame) {
    JointRotations r = IdentityRotations(n);
    for (int j = 0; j < n; ++j) {
      if (!subject.topology().children(j).empty()) {
        r[j] = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.6);
      }
    }
    const JointPositions p = ForwardKinematics(subject, r, Eigen::Vector3d::Zero());
    // AlignToPositions recovers every pose of the same skeleton, the hand's group included.
    const JointPositions aligned = ForwardKinematics(
        subject, AlignToPositions(subject, p, std::span<const bool>(present.get(), n)),
        Eigen::Vector3d::Zero());
    for (int j = 0; j < n; ++j) ASSERT_LT((aligned[j] - p[j]).norm(), 1e-6) << j;
    calibrator.Add(p, std::span<const bool>(present.get(), n));
  }
  const Skeleton calibrated = calibrator.Build().value();
  ASSERT_EQ(calibrated.num_joints(), n);
  for (int i = 0; i < kNumHandJoints; ++i) {
    const int j = HandJointId(HandSide::kRight, i);
    EXPECT_NEAR(calibrated.bone_length_mm(j), subject.bone_length_mm(j), 0.5) << base.topology().name(j);
  }
}

}  // namespace
}  // namespace vnect
