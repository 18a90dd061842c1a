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

TEST(EvaluateSequence, SizeRatioComparesStatures) {
  std::vector<SkeletonPose> truth, pred;
  for (int f = 0; f < 3; ++f) {
    const Joints3D g = Shifted(SomePose(), {10.0 * f, 0, 3000});
    Joints3D p = RootRelative(g);
    for (Eigen::Vector3d& x : p) x = 1.05 * x + g[kRootJoint];  // 5 % larger, same place.
    truth.push_back(PoseAt(f, g));
    pred.push_back(PoseAt(f, p));
  }
  const auto m = EvaluateSequence(pred, truth);
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->size_ratio, 1.05, 1e-6);
  EXPECT_FALSE(m->grounding.has_value());  // The truth has no floor.
}

// The truth's floor for the grounding tests: level, 1000 mm below the camera (y down), so a
// point's height above it is 1000 − y.
constexpr double kFloorBelowCameraMm = 1000.0;
GroundEstimate TrueFloor() {
  return {GroundState::kGiven, GroundPlane{-Eigen::Vector3d::UnitY(), kFloorBelowCameraMm}};
}

// SomePose 3 m away with the foot points at the given heights above the true floor, shifted
// sideways by x_mm.
Joints3D WithFeetAt(const std::array<double, kNumFootPoints>& heights_mm, double x_mm = 0.0) {
  Joints3D p = Shifted(SomePose(), {x_mm, 0, 3000});
  for (int k = 0; k < kNumFootPoints; ++k) {
    p[kFootJoints[k]] = {x_mm + 100.0 * k, kFloorBelowCameraMm - heights_mm[k], 3000};
  }
  return p;
}

// kFootJoints order: r_ankle, r_toe, l_ankle, l_toe.
TEST(EvaluateSequence, FootSkatingCountsOnlyTrueContactsAndMeasuresThePredsSlide) {
  std::vector<SkeletonPose> truth, pred;
  for (int f = 0; f < 5; ++f) {
    // Truth: the right foot planted (ankle 90 mm, toe 40 mm up, still); the left ankle still but
    // 200 mm up (too high for contact), the left toe on the floor but moving 20 mm per frame.
    Joints3D g = WithFeetAt({90, 40, 200, 40});
    g[kLeftToe].x() += 20.0 * f;
    truth.push_back(PoseAt(f, g));
    truth.back().ground = TrueFloor();
    // Pred: the same, but every foot point slides 5 mm per frame along z and the right foot is
    // 20 mm too high.
    Joints3D p = g;
    for (const Joint j : kFootJoints) p[j].z() += 5.0 * f;
    p[kRightAnkle].y() -= 20.0;
    p[kRightToe].y() -= 20.0;
    pred.push_back(PoseAt(f, p));
  }
  const auto m = EvaluateSequence(pred, truth);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  ASSERT_TRUE(m->grounding.has_value());
  const GroundingMetrics& g = *m->grounding;
  // Contact samples: the right ankle and toe in frames 0–3 (frame 4 has no next frame).
  EXPECT_EQ(g.contact_samples, 8);
  EXPECT_NEAR(g.foot_skating_mm_per_frame, 5.0, 1e-9);
  EXPECT_NEAR(g.truth_foot_skating_mm_per_frame, 0.0, 1e-9);
  EXPECT_NEAR(g.planted_height_error_mm, 20.0, 1e-9);
  EXPECT_NEAR(g.truth_on_floor_fraction, 0.0, 1e-12);  // Lowest foot point 40 mm up.
  EXPECT_FALSE(g.has_contacts);
  EXPECT_FALSE(g.has_floor);
  EXPECT_EQ(g.world_frames, 0);
}

TEST(EvaluateSequence, ToePenetrationCountsToesDeeperThanTheTolerance) {
  std::vector<SkeletonPose> truth, pred;
  for (int f = 0; f < 4; ++f) {
    truth.push_back(PoseAt(f, WithFeetAt({90, 20, 90, 20})));
    truth.back().ground = TrueFloor();
    // Frame 1: both toes 40 mm below the floor; frame 2: the right toe 20 mm below (tolerated)
    // and the left ankle 50 mm below (not a toe).
    const std::array<double, kNumFootPoints> heights =
        f == 1 ? std::array<double, 4>{90, -40, 90, -40}
               : f == 2 ? std::array<double, 4>{90, -20, -50, 20} : std::array<double, 4>{90, 20, 90, 20};
    pred.push_back(PoseAt(f, WithFeetAt(heights)));
  }
  const GroundingMetrics g = *EvaluateSequence(pred, truth).value().grounding;
  EXPECT_NEAR(g.toe_penetration_fraction, 2.0 / 8.0, 1e-12);
  EXPECT_NEAR(g.toe_penetration_frame_fraction, 1.0 / 4.0, 1e-12);
  EXPECT_NEAR(g.truth_on_floor_fraction, 1.0, 1e-12);  // Toes 20 mm up: within 30 mm.
}

TEST(EvaluateSequence, ContactsHeldInTheAirAreCounted) {
  std::vector<SkeletonPose> truth, pred;
  for (int f = 0; f < 4; ++f) {
    // The right foot planted; the left foot lifts to 150 / 120 mm in frames 2 and 3.
    const double left = f < 2 ? 30.0 : 150.0;
    truth.push_back(PoseAt(f, WithFeetAt({90, 30, left + 50, left - 30})));
    truth.back().ground = TrueFloor();
    pred.push_back(truth.back());
    pred.back().ground.reset();
    // Pred holds every foot point in contact in every frame.
    pred.back().contacts = FootContacts{true, true, true, true};
  }
  const GroundingMetrics g = *EvaluateSequence(pred, truth).value().grounding;
  ASSERT_TRUE(g.has_contacts);
  EXPECT_EQ(g.contact_flags, 16);
  // The left ankle (200 mm) and toe (120 mm) in frames 2 and 3 are above 100 mm.
  EXPECT_EQ(g.airborne_contact_flags, 4);
  EXPECT_NEAR(g.airborne_contact_fraction, 4.0 / 16.0, 1e-12);
}

TEST(EvaluateSequence, FloorErrorAtTheEndAndTheNormalsLargestMovement) {
  std::vector<SkeletonPose> truth, pred;
  const auto tilted = [](double deg) {
    return Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
           (-Eigen::Vector3d::UnitY());
  };
  // Pred's floor: estimating (a provisional plane 10° off, ignored), then estimated at +1°, −1°
  // (2° apart) and finally +0.5° with an offset 25 mm above the truth's.
  const std::vector<std::pair<GroundState, double>> states = {{GroundState::kEstimating, 10.0},
                                                              {GroundState::kEstimated, 1.0},
                                                              {GroundState::kEstimated, -1.0},
                                                              {GroundState::kEstimated, 0.5}};
  for (int f = 0; f < 4; ++f) {
    truth.push_back(PoseAt(f, WithFeetAt({90, 30, 90, 30})));
    truth.back().ground = TrueFloor();
    pred.push_back(PoseAt(f, WithFeetAt({90, 30, 90, 30})));
    const double offset = kFloorBelowCameraMm + (f == 3 ? 25.0 : 0.0);
    pred.back().ground = GroundEstimate{states[f].first, GroundPlane{tilted(states[f].second), offset}};
  }
  const GroundingMetrics g = *EvaluateSequence(pred, truth).value().grounding;
  ASSERT_TRUE(g.has_floor);
  EXPECT_NEAR(g.floor_normal_error_deg, 0.5, 1e-9);
  EXPECT_NEAR(g.floor_offset_error_mm, 25.0, 1e-9);
  EXPECT_NEAR(g.floor_normal_max_movement_deg, 2.0, 1e-9);
}

TEST(EvaluateSequence, WorldFeetOnTheFloorWithinTheTolerance) {
  std::vector<SkeletonPose> truth, pred;
  // The pred's lowest world foot point at y = 10, −25, 50 (too high) and −40 (too low) mm.
  const double lowest_y[] = {10, -25, 50, -40};
  for (int f = 0; f < 4; ++f) {
    truth.push_back(PoseAt(f, WithFeetAt({90, 30, 90, 30})));
    truth.back().ground = TrueFloor();
    pred.push_back(truth.back());
    Joints3D world = SomePose();
    for (int k = 0; k < kNumFootPoints; ++k) {
      world[kFootJoints[k]] = {0, lowest_y[f] + 60.0 * (k % 2 == 0), 0};
    }
    pred.back().joints_3d_world_mm = world;
  }
  const GroundingMetrics g = *EvaluateSequence(pred, truth).value().grounding;
  EXPECT_EQ(g.world_frames, 4);
  EXPECT_NEAR(g.world_on_floor_fraction, 0.5, 1e-12);
}

TEST(EvaluateSequence, NoMatchingFrameIsAnError) {
  const std::vector<SkeletonPose> truth = {PoseAt(0, SomePose())};
  const std::vector<SkeletonPose> pred = {PoseAt(1, SomePose())};
  EXPECT_FALSE(EvaluateSequence(pred, truth).ok());
}

}  // namespace
}  // namespace vnect
