#include "vnect/eval/metrics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace vnect {
namespace {

// A fixed, non-degenerate 21-joint pose (mm).
Joints3D SomePose() {
  Joints3D p;
  for (int j = 0; j < kNumJoints; ++j) {
    p[j] = Eigen::Vector3d(100.0 * std::sin(j), 80.0 * j - 800.0, 50.0 * std::cos(2.0 * j));
  }
  p[kPelvis] = Eigen::Vector3d::Zero();
  return p;
}

Joints3D Shifted(Joints3D p, const Eigen::Vector3d& by) {
  for (auto& x : p) x += by;
  return p;
}

TEST(Metrics, MeanJointErrorOfAShiftIsItsLength) {
  const Joints3D p = SomePose();
  EXPECT_NEAR(MeanJointError(Shifted(p, {30, 40, 0}), p), 50.0, 1e-12);
  EXPECT_NEAR(MeanJointError(RootRelative(Shifted(p, {30, 40, 0})), RootRelative(p)), 0.0, 1e-12);
}

TEST(Metrics, ProcrustesRemovesRotationTranslationAndScale) {
  const Joints3D truth = SomePose();
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  Joints3D pred;
  for (int j = 0; j < kNumJoints; ++j)
    pred[j] = 1.3 * (r * truth[j]) + Eigen::Vector3d(5, -7, 2000);
  EXPECT_GT(MeanJointError(pred, truth), 100.0);
  EXPECT_NEAR(MeanJointError(ProcrustesAligned(pred, truth), truth), 0.0, 1e-9);
}

TEST(Metrics, ProcrustesDoesNotRemoveShapeError) {
  const Joints3D truth = SomePose();
  Joints3D pred = truth;
  pred[kLeftWrist].x() += 140.0;  // One joint 140 mm off: alignment can spread it, not remove it.
  const double pa = MeanJointError(ProcrustesAligned(pred, truth), truth);
  EXPECT_GT(pa, 1.0);
  // Alignment minimises the squared error, so the RMS error cannot exceed the unaligned RMS.
  EXPECT_LE(pa, 140.0 / std::sqrt(14.0) + 1e-9);
}

TEST(Metrics, PckCountsStrictlyBelowThreshold) {
  const Joints3D truth = SomePose();
  Joints3D pred = truth;
  // kEvalJoints[0..3] off by 100, 150 (not < 150), 151, 200 mm; the other 10 exact.
  const double offsets[] = {100, 150, 151, 200};
  for (int i = 0; i < 4; ++i) pred[kEvalJoints[i]].y() += offsets[i];
  EXPECT_DOUBLE_EQ(PckFraction(pred, truth, 150.0), 11.0 / 14.0);
  EXPECT_DOUBLE_EQ(PckFraction(pred, truth, 100.0), 10.0 / 14.0);
  EXPECT_DOUBLE_EQ(PckFraction(pred, truth, 0.0), 0.0);  // Strict: even exact joints fail at 0.
}

SkeletonPose PoseAt(int64_t frame, const Joints3D& global) {
  SkeletonPose pose;
  pose.frame = frame;
  pose.timestamp_us = frame * 33'333;
  pose.state = TrackingState::kTracked;
  pose.joints_3d_global_mm = global;
  pose.root_mm = global[kRootJoint];
  return pose;
}

TEST(EvaluateSequence, HandComputedCase) {
  // Truth: a rigid pose moving at constant velocity (zero acceleration), 3 m away. Pred: the same
  // pose shifted by a constant 100 mm in z, plus a 60 mm x-offset of all joints on frame 2.
  std::vector<SkeletonPose> truth, pred;
  for (int f = 0; f < 5; ++f) {
    const Joints3D g = Shifted(SomePose(), {10.0 * f, 0, 3000});
    truth.push_back(PoseAt(f, g));
    pred.push_back(PoseAt(f, Shifted(g, {f == 2 ? 60.0 : 0.0, 0, 100})));
  }
  pred.erase(pred.begin() + 4);           // Frame 4 missing from pred.
  pred.push_back(PoseAt(9, SomePose()));  // A frame the truth lacks.
  const auto m = EvaluateSequence(pred, truth);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_EQ(m->truth_frames, 5);
  EXPECT_EQ(m->matched_frames, 4);
  EXPECT_EQ(m->missing_frames, 1);
  EXPECT_EQ(m->missing_frame_numbers, std::vector<int64_t>{4});
  EXPECT_EQ(m->extra_pred_frames, 1);
  // Global: frames 0, 1, 3 are 100 mm off, frame 2 is sqrt(60² + 100²) off.
  EXPECT_NEAR(m->mpjpe_mm, (300.0 + std::hypot(60.0, 100.0)) / 4.0, 1e-9);
  // Root-relative removes any per-frame shift.
  EXPECT_NEAR(m->root_relative_mpjpe_mm, 0.0, 1e-9);
  EXPECT_NEAR(m->pa_mpjpe_mm, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(m->pck, 1.0);
  // AUC over 0, 5, ..., 150 (31 thresholds): all exact joints pass every threshold but 0.
  EXPECT_NEAR(m->auc, 30.0 / 31.0, 1e-12);
  // Acceleration: interior frames 1 (0,1,2) and 2 (1,2,3); frame 3 has no matched frame 4.
  // Second differences of pred − truth: at 1: +60 x; at 2: −120 x.
  EXPECT_EQ(m->accel_frames, 2);
  EXPECT_NEAR(m->accel_error_mm_per_frame2, (60.0 + 120.0) / 2.0, 1e-9);
  EXPECT_NEAR(m->bone_length_std_max_mm, 0.0, 1e-9);
  EXPECT_NEAR(m->root_depth_error_mm, 100.0, 1e-9);
}

TEST(EvaluateSequence, BoneLengthStdIsPerBoneThenMeanAndMax) {
  std::vector<SkeletonPose> truth, pred;
  for (int f = 0; f < 4; ++f) {
    Joints3D g = Shifted(SomePose(), {0, 0, 3000});
    truth.push_back(PoseAt(f, g));
    // Lengthen only the left forearm (l_elbow → l_wrist) by ±1 mm on alternate frames: std 1 mm.
    const Eigen::Vector3d dir = (g[kLeftWrist] - g[kLeftElbow]).normalized();
    g[kLeftWrist] += (f % 2 == 0 ? 1.0 : -1.0) * dir;
    g[kLeftHand] += (f % 2 == 0 ? 1.0 : -1.0) * dir;  // Keep wrist → hand rigid.
    pred.push_back(PoseAt(f, g));
  }
  const auto m = EvaluateSequence(pred, truth);
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->bone_length_std_max_mm, 1.0, 1e-9);
  EXPECT_NEAR(m->bone_length_std_mean_mm, 1.0 / 20.0, 1e-9);
}

TEST(EvaluateSequence, NoMatchingFrameIsAnError) {
  const std::vector<SkeletonPose> truth = {PoseAt(0, SomePose())};
  const std::vector<SkeletonPose> pred = {PoseAt(1, SomePose())};
  EXPECT_FALSE(EvaluateSequence(pred, truth).ok());
}

}  // namespace
}  // namespace vnect
