#include "vnect/grounding/ground_plane_estimator.h"

#include <limits>
#include <random>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "vnect/core/joints.h"

namespace vnect {
namespace {

constexpr int64_t kFrameUs = 33'333;

// A standing body over floor point `foot` (camera space) with straight legs along `up`.
Joints3D StandingPose(const Eigen::Vector3d& right_toe, const Eigen::Vector3d& left_toe,
                     const Eigen::Vector3d& up) {
  Joints3D p;
  for (auto& q : p) q = 0.5 * (right_toe + left_toe) + 900.0 * up;
  p[kRightToe] = right_toe;
  p[kLeftToe] = left_toe;
  p[kRightAnkle] = right_toe + 70.0 * up;
  p[kLeftAnkle] = left_toe + 70.0 * up;
  p[kRightKnee] = p[kRightAnkle] + 450.0 * up;
  p[kLeftKnee] = p[kLeftAnkle] + 450.0 * up;
  p[kRightHip] = p[kRightKnee] + 450.0 * up;
  p[kLeftHip] = p[kLeftKnee] + 450.0 * up;
  p[kNeck] = 0.5 * (p[kRightHip] + p[kLeftHip]) + 550.0 * up;
  return p;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

// A camera 1.4 m above the floor pitched down by 15°: the true floor, and a basis on it.
struct Floor {
  Eigen::Vector3d up, right, forward;
  double offset_mm;
  Eigen::Vector3d At(double x_mm, double z_mm) const {
    return -offset_mm * up + x_mm * right + z_mm * forward;
  }
};
Floor PitchedFloor() {
  const double pitch = 15.0 * M_PI / 180.0;
  Floor f;
  f.up = Eigen::Vector3d(0, -std::cos(pitch), -std::sin(pitch));
  f.right = Eigen::Vector3d::UnitX();
  f.forward = f.up.cross(f.right).normalized();  // Away from the camera, along the floor.
  if (f.forward.z() < 0) f.forward = -f.forward;
  f.offset_mm = 1400.0;
  return f;
}

TEST(GroundPlaneEstimator, WalkingFeetGiveThePitchedFloor) {
  const Floor floor = PitchedFloor();
  GroundPlaneEstimator estimator({});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 15.0);
  std::array<double, kNumFootPoints> still = {0, 0, 0, 0};
  // A walk over a 2 m x 2 m area: the right foot planted at one spot, the left at another.
  for (int frame = 0; frame < 150; ++frame) {
    const int step = frame / 15;
    const Eigen::Vector3d right_toe = floor.At(-1000 + 200 * step, 3000 + 150 * step);
    const Eigen::Vector3d left_toe = floor.At(-800 + 200 * step, 3300 - 100 * step);
    Joints3D pose = StandingPose(right_toe, left_toe, floor.up);
    for (auto& p : pose) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    estimator.Add(pose, still, frame * kFrameUs);
  }
  const GroundEstimate& estimate = estimator.estimate();
  ASSERT_EQ(estimate.state, GroundState::kEstimated);
  ASSERT_TRUE(estimate.plane.has_value());
  EXPECT_LT(AngleDeg(estimate.plane->normal, floor.up), 1.5);
  EXPECT_NEAR(estimate.plane->HeightMm(floor.At(0, 4000)), 0.0, 10.0);
}

TEST(GroundPlaneEstimator, FeetOnOneSpotKeepTheBodysUpAndIgnoreARaisedFoot) {
  const Floor floor = PitchedFloor();
  GroundPlaneEstimator estimator({});
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 15.0);
  const std::array<double, kNumFootPoints> still = {0, 0, 0, 0};
  for (int frame = 0; frame < 120; ++frame) {
    Joints3D pose = StandingPose(floor.At(-150, 4000), floor.At(150, 4000), floor.up);
    for (auto& p : pose) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    estimator.Add(pose, still, frame * kFrameUs);
  }
  // Then the left foot is held still 300 mm up (one-legged stance): it must not lift the floor.
  for (int frame = 120; frame < 200; ++frame) {
    Joints3D pose = StandingPose(floor.At(-150, 4000), floor.At(150, 4000), floor.up);
    pose[kLeftToe] += 300.0 * floor.up;
    pose[kLeftAnkle] += 300.0 * floor.up;
    for (auto& p : pose) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    estimator.Add(pose, still, frame * kFrameUs);
  }
  const GroundEstimate& estimate = estimator.estimate();
  ASSERT_EQ(estimate.state, GroundState::kEstimated);
  EXPECT_LT(AngleDeg(estimate.plane->normal, floor.up), 3.0);
  EXPECT_NEAR(estimate.plane->HeightMm(floor.At(0, 4000)), 0.0, 10.0);
}

// Feet planted on one spot until the floor is "estimated", then toes that wander ±150 mm in depth
// and rise 0.2 mm per mm of depth (as network toes do along their viewing rays): the normal the
// estimator ends with, given estimated_prior_variance_mm2.
Eigen::Vector3d NormalAfterDepthWander(const Floor& floor, double estimated_prior_variance_mm2,
                                       Eigen::Vector3d* estimated_normal) {
  GroundPlaneEstimatorOptions options;
  options.estimated_prior_variance_mm2 = estimated_prior_variance_mm2;
  GroundPlaneEstimator estimator(options);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 10.0);
  std::uniform_real_distribution<double> depth(-150.0, 150.0);
  const std::array<double, kNumFootPoints> still = {0, 0, 0, 0};
  int frame = 0;
  for (; estimator.estimate().state != GroundState::kEstimated; ++frame) {
    if (frame > 300) return Eigen::Vector3d::Zero();  // Never estimated: the caller's checks fail.
    Joints3D pose = StandingPose(floor.At(-150, 4000), floor.At(150, 4000), floor.up);
    for (auto& p : pose) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    estimator.Add(pose, still, frame * kFrameUs);
  }
  *estimated_normal = estimator.estimate().plane->normal;
  for (int end = frame + 300; frame < end; ++frame) {
    const double dz = depth(rng);
    const Eigen::Vector3d shift = dz * floor.forward + 0.2 * dz * floor.up;
    estimator.Add(StandingPose(floor.At(-150, 4000) + shift, floor.At(150, 4000) + shift, floor.up),
                  still, frame * kFrameUs);
  }
  return estimator.estimate().plane->normal;
}

TEST(GroundPlaneEstimator, AnEstimatedTiltIsHeldAgainstDepthWander) {
  const Floor floor = PitchedFloor();
  Eigen::Vector3d estimated;
  // The default (`vnect fit`): the body's up prior only, and the wander tilts the floor.
  const Eigen::Vector3d free = NormalAfterDepthWander(floor, 0.0, &estimated);
  EXPECT_LT(AngleDeg(estimated, floor.up), 1.0);
  EXPECT_GT(AngleDeg(free, estimated), 4.0);
  // `vnect run`'s setting: the tilt stays where it was estimated.
  const Eigen::Vector3d held = NormalAfterDepthWander(floor, 60000.0, &estimated);
  EXPECT_LT(AngleDeg(estimated, floor.up), 1.0);
  EXPECT_LT(AngleDeg(held, estimated), 1.5);
}

TEST(GroundPlaneEstimator, MovingFeetAreNoEvidence) {
  const Floor floor = PitchedFloor();
  GroundPlaneEstimator estimator({});
  const std::array<double, kNumFootPoints> moving = {900, 900, 900, 900};
  for (int frame = 0; frame < 200; ++frame) {
    estimator.Add(StandingPose(floor.At(0, 4000), floor.At(300, 4000), floor.up), moving,
                  frame * kFrameUs);
  }
  EXPECT_EQ(estimator.estimate().state, GroundState::kEstimating);
  EXPECT_FALSE(estimator.estimate().plane.has_value());
  EXPECT_LT(AngleDeg(estimator.UpPrior(), floor.up), 1e-6);
}

TEST(GroundPlaneEstimator, OptionsAreValidated) {
  GroundPlaneEstimatorOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.estimated_prior_variance_mm2 = -1.0;
  EXPECT_FALSE(options.Validate().ok());
  options.estimated_prior_variance_mm2 = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace vnect
