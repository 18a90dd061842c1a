#include "vnect/grounding/ground_plane_estimator.h"

#include <functional>
#include <limits>
#include <optional>
#include <utility>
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

// Adds still frames of pose() until the floor is "estimated": the number of frames added, or none
// if 300 were not enough.
std::optional<int> AddUntilEstimated(GroundPlaneEstimator& estimator,
                                     const std::function<Joints3D()>& pose) {
  const std::array<double, kNumFootPoints> still = {0, 0, 0, 0};
  for (int frame = 0; frame <= 300; ++frame) {
    if (estimator.estimate().state == GroundState::kEstimated) return frame;
    estimator.Add(pose(), still, frame * kFrameUs);
  }
  return std::nullopt;
}

// A camera `height_mm` above the floor pitched down by `pitch_deg`: the true floor, and a basis on
// it.
struct Floor {
  Eigen::Vector3d up, right, forward;
  double offset_mm;
  Eigen::Vector3d At(double x_mm, double z_mm) const {
    return -offset_mm * up + x_mm * right + z_mm * forward;
  }
};
Floor PitchedFloor(double pitch_deg = 15.0, double height_mm = 1400.0) {
  const double pitch = pitch_deg * M_PI / 180.0;
  Floor f;
  f.up = Eigen::Vector3d(0, -std::cos(pitch), -std::sin(pitch));
  f.right = Eigen::Vector3d::UnitX();
  f.forward = f.up.cross(f.right).normalized();  // Away from the camera, along the floor.
  if (f.forward.z() < 0) f.forward = -f.forward;
  f.offset_mm = height_mm;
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
  const std::optional<int> estimated_after = AddUntilEstimated(estimator, [&] {
    Joints3D pose = StandingPose(floor.At(-150, 4000), floor.At(150, 4000), floor.up);
    for (auto& p : pose) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    return pose;
  });
  if (!estimated_after.has_value()) return Eigen::Vector3d::Zero();  // The caller's checks fail.
  int frame = *estimated_after;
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

// The toes of a person standing 6 m from a level camera 0.8 m high wander ±300 mm along their
// viewing rays (depth noise) until the floor is "estimated": a plane tilted towards the rays. Then
// the person walks (feet swinging, no samples) to 4.5 m and on, in steps, to 2 m from the camera on
// the true floor, where the tilted plane stands 170 mm to 0.5 m above it. Returns the final
// floor's angle to the true one, degrees, and its height error where the walk ends, mm.
std::pair<double, double> FloorAfterAFarStartAndAWalk(double refit_support_ratio) {
  const Floor floor = PitchedFloor(0.0, 800.0);
  GroundPlaneEstimatorOptions options;
  options.refit_support_ratio = refit_support_ratio;
  GroundPlaneEstimator estimator(options);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 10.0);
  std::uniform_real_distribution<double> along_ray(-300.0, 300.0);
  const std::array<double, kNumFootPoints> still = {0, 0, 0, 0};
  const auto on_ray = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p + along_ray(rng) * p.normalized());
  };
  const std::optional<int> estimated_after = AddUntilEstimated(estimator, [&] {
    return StandingPose(on_ray(floor.At(-150, 6000)), on_ray(floor.At(150, 6000)), floor.up);
  });
  if (!estimated_after.has_value()) return {180.0, 1e9};  // The caller's checks fail.
  int frame = *estimated_after;
  for (int step = 0; step < 25; ++step) {  // 100 mm a step, each foot planted for 10 frames.
    for (int i = 0; i < 10; ++i, ++frame) {
      Joints3D pose = StandingPose(floor.At(-150, 4500 - 100 * step),
                                   floor.At(150, 4500 - 100 * step - 50), floor.up);
      for (auto& p : pose) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      estimator.Add(pose, still, frame * kFrameUs);
    }
  }
  const GroundPlane& plane = *estimator.estimate().plane;
  return {AngleDeg(plane.normal, floor.up), plane.HeightMm(floor.At(0, 2000))};
}

TEST(GroundPlaneEstimator, AFirstTiltIsCorrectedOnceTheFeetHaveWalkedOverTheFloor) {
  // Refits only from the plane found so far (support ratio beyond reach): the first tilt stays,
  // as it did on 05_01_walk, and the walk's end is far from that plane.
  const auto [stuck_deg, stuck_mm] = FloorAfterAFarStartAndAWalk(1e9);
  EXPECT_GT(stuck_deg, 2.0);
  EXPECT_GT(std::abs(stuck_mm), 50.0);
  const auto [angle_deg, height_mm] = FloorAfterAFarStartAndAWalk(1.5);
  EXPECT_LT(angle_deg, 1.0);
  EXPECT_NEAR(height_mm, 0.0, 15.0);
}

TEST(GroundPlaneEstimator, FeetLongerOnABoxThanOnTheFloorLeaveTheFloor) {
  const Floor floor = PitchedFloor();
  GroundPlaneEstimator estimator({});
  std::mt19937 rng(13);
  std::normal_distribution<double> noise(0.0, 15.0);
  const std::array<double, kNumFootPoints> still = {0, 0, 0, 0};
  const auto add = [&](int frame, const Eigen::Vector3d& lift) {
    Joints3D pose =
        StandingPose(floor.At(-150, 4000) + lift, floor.At(150, 4000) + lift, floor.up);
    for (auto& p : pose) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    estimator.Add(pose, still, frame * kFrameUs);
  };
  for (int frame = 0; frame < 150; ++frame) add(frame, Eigen::Vector3d::Zero());
  ASSERT_EQ(estimator.estimate().state, GroundState::kEstimated);
  // Then both feet on a box 300 mm high, three times as long: the box top explains more samples
  // but none of the floor's, so it is another level, not a better floor.
  for (int frame = 150; frame < 600; ++frame) add(frame, 300.0 * floor.up);
  EXPECT_LT(AngleDeg(estimator.estimate().plane->normal, floor.up), 3.0);
  EXPECT_NEAR(estimator.estimate().plane->HeightMm(floor.At(0, 4000)), 0.0, 10.0);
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

TEST(GroundPlaneEstimator, AStraightLeggedBodyUpsideDownOrLyingIsNoUp) {
  const Floor floor = PitchedFloor();
  GroundPlaneEstimator estimator({});
  const std::array<double, kNumFootPoints> moving = {900, 900, 900, 900};
  // A handstand (a cartwheel's top) and a body lying along the camera's x axis, legs straight.
  estimator.Add(StandingPose(floor.At(0, 4000), floor.At(300, 4000), -floor.up), moving, 0);
  estimator.Add(StandingPose(floor.At(0, 4000), floor.At(0, 4300), Eigen::Vector3d::UnitX()),
                moving, kFrameUs);
  EXPECT_LT(AngleDeg(estimator.UpPrior(), -Eigen::Vector3d::UnitY()), 1e-6);
  // Then one standing frame: its up is the prior.
  estimator.Add(StandingPose(floor.At(0, 4000), floor.At(300, 4000), floor.up), moving,
                2 * kFrameUs);
  EXPECT_LT(AngleDeg(estimator.UpPrior(), floor.up), 1e-6);
}

TEST(GroundPlaneEstimator, OptionsAreValidated) {
  GroundPlaneEstimatorOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.estimated_prior_variance_mm2 = -1.0;
  EXPECT_FALSE(options.Validate().ok());
  options.estimated_prior_variance_mm2 = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(options.Validate().ok());
  options = {};
  options.refit_support_ratio = 0.9;
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace vnect
