#include "vnect/fitting/skeleton_fitter.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vnect/fitting/retarget.h"
#include "vnect/fitting/test_util.h"
#include "vnect/geometry/rotation.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect::fitting {
namespace {

FitTarget TargetFrom(const Observation& o, const Skeleton& skeleton) {
  FitTarget t(kNumJoints);
  std::array<bool, kNumJoints> present;
  for (int j = 0; j < kNumJoints; ++j) present[j] = o.keypoints_2d[j].confidence > 0;
  std::array<bool, kNumJoints> retargeted;
  const Joints3D retargeted_mm = Retarget(skeleton, o.joints_3d_mm, present, &retargeted);
  t.joints_3d_mm.assign(retargeted_mm.begin(), retargeted_mm.end());
  for (int j = 0; j < kNumJoints; ++j) {
    t.keypoints_px[j] = o.keypoints_2d[j].px;
    t.keypoints_weight[j] = o.keypoints_2d[j].confidence;
    t.joints_3d_weight[j] = retargeted[j] ? o.keypoints_2d[j].confidence : 0.0;
  }
  return t;
}

TEST(SkeletonFitter, ReproducesExactObservationsOfItsOwnSkeleton) {
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  // Without the temporal terms, which bias moving joints (next test).
  SkeletonFitterOptions options;
  options.smoothness_weight = 0.0;
  options.depth_weight = 0.0;
  auto fitter = SkeletonFitter::Create(skeleton, camera, options).value();
  testing::SyntheticMotion motion(skeleton, 1);
  std::mt19937 rng(2);
  for (int frame = 0; frame < 30; ++frame) {
    const double t = frame / 30.0;
    const Joints3D truth = motion.Global(t);
    const Observation o = testing::MakeObservation(camera, truth, frame, frame * 33'333, 0, 0, rng);
    auto result = fitter->Fit(TargetFrom(o, skeleton), o.timestamp_us);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    EXPECT_EQ(result->summary.initialized, frame == 0);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_LT((result->joints_3d_global_mm[j] - truth[j]).norm(), 0.5)
          << "frame " << frame << " " << kJointName[j];
    }
    EXPECT_LT((result->root_in_cam - truth[kRootJoint]).norm(), 0.5);
    EXPECT_LE(result->summary.iterations, 10);
    EXPECT_FALSE(result->summary.termination.empty());
  }
}

TEST(SkeletonFitter, DepthTermDampsMotionAlongTheOpticalAxis) {
  // E_depth penalises z-velocity itself, so a person walking away is followed with a lag (paper
  // §4.2: it "limits sliding of the character away"); here at 300 mm/s, 30 Hz.
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  testing::SyntheticMotion motion(skeleton, 1);
  std::mt19937 rng(2);
  double lag_mm[2];
  for (double depth_weight : {0.0, 0.11}) {
    SkeletonFitterOptions options;
    options.depth_weight = depth_weight;
    auto fitter = SkeletonFitter::Create(skeleton, camera, options).value();
    FitResult result;
    Joints3D truth;
    for (int frame = 0; frame < 30; ++frame) {
      truth = motion.Global(frame / 30.0);
      const Observation o = testing::MakeObservation(camera, truth, frame, frame * 33'333, 0, 0, rng);
      result = fitter->Fit(TargetFrom(o, skeleton), o.timestamp_us).value();
    }
    lag_mm[depth_weight > 0] = truth[kRootJoint].z() - result.root_in_cam.z();
  }
  EXPECT_LT(std::abs(lag_mm[0]), 10.0);
  EXPECT_GT(lag_mm[1], 20.0);
}

TEST(SkeletonFitter, DropsMissingJointsAndReinitialisesAfterAGap) {
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  SkeletonFitterOptions options;  // Without the temporal terms' lag.
  options.smoothness_weight = 0.0;
  options.depth_weight = 0.0;
  auto fitter = SkeletonFitter::Create(skeleton, camera, options).value();
  testing::SyntheticMotion motion(skeleton, 3);
  std::mt19937 rng(4);
  for (int frame = 0; frame < 10; ++frame) {
    const Joints3D truth = motion.Global(frame / 30.0);
    Observation o = testing::MakeObservation(camera, truth, frame, frame * 33'333, 0, 0, rng);
    // The left wrist is garbage with confidence 0.
    o.keypoints_2d[kLeftWrist] = {Eigen::Vector2d(-5000, 9000), 0.0};
    o.joints_3d_mm[kLeftWrist] = Eigen::Vector3d(1e5, 0, 0);
    auto result = fitter->Fit(TargetFrom(o, skeleton), o.timestamp_us);
    ASSERT_TRUE(result.ok());
    EXPECT_LT((result->joints_3d_global_mm[kRightWrist] - truth[kRightWrist]).norm(), 5.0);
    // Only the hand's 2D keypoint still constrains the wrist (the hand's 3D bone needs both
    // ends), so its depth is loose, but the garbage never pulls.
    EXPECT_LT((result->joints_3d_global_mm[kLeftWrist] - truth[kLeftWrist]).norm(), 200.0);
  }
  const Joints3D truth = motion.Global(2.0);
  const Observation later = testing::MakeObservation(camera, truth, 60, 2'000'000, 0, 0, rng);
  auto result = fitter->Fit(TargetFrom(later, skeleton), later.timestamp_us);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->summary.initialized);  // 1.7 s gap > max_gap_us.
  EXPECT_LT((result->joints_3d_global_mm[kHeadTop] - truth[kHeadTop]).norm(), 3.0);
}

TEST(SkeletonFitter, FailsWithoutKeypointsAndRecovers) {
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 640, 480).value();
  auto fitter = SkeletonFitter::Create(skeleton, camera, {}).value();
  FitTarget empty;
  EXPECT_FALSE(fitter->Fit(empty, 0).ok());
  testing::SyntheticMotion motion(skeleton, 5);
  std::mt19937 rng(6);
  const Observation o = testing::MakeObservation(camera, motion.Global(0.0), 1, 33'333, 0, 0, rng);
  auto result = fitter->Fit(TargetFrom(o, skeleton), o.timestamp_us);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->summary.initialized);
}

// Mean joint error over a person spinning about the vertical at 1.5 turns per second (18° per
// frame, a back flip's rate), observed exactly, with one LM iteration per frame.
double SpinErrorMm(double warm_start_fraction) {
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  SkeletonFitterOptions options;
  options.max_iterations = 1;
  options.warm_start_angular_velocity_fraction = warm_start_fraction;
  auto fitter = SkeletonFitter::Create(skeleton, camera, options).value();
  std::mt19937 rng(4);
  double sum = 0.0;
  int n = 0;
  for (int frame = 0; frame < 20; ++frame) {
    JointRotations rotations = IdentityRotations();
    rotations[kRootJoint] = ExpSO3(Eigen::Vector3d(0.0, frame * 3.0 * M_PI / 30.0, 0.0));
    const Joints3D truth =
        BodyJoints(ForwardKinematics(skeleton, rotations, Eigen::Vector3d(0.0, 0.0, 4000.0)));
    const Observation o = testing::MakeObservation(camera, truth, frame, frame * 33'333, 0, 0, rng);
    auto result = fitter->Fit(TargetFrom(o, skeleton), o.timestamp_us);
    EXPECT_TRUE(result.ok()) << result.status().ToString();
    if (!result.ok() || frame < 3) continue;
    for (int j = 0; j < kNumJoints; ++j) sum += (result->joints_3d_global_mm[j] - truth[j]).norm();
    n += kNumJoints;
  }
  return sum / n;
}

TEST(SkeletonFitter, WarmStartFromTheLastAngularVelocityFollowsAFastTurn) {
  // From θ_t−1, a few iterations per frame trail a whole-body turn (the back flip restarted from
  // closed form mid-turn); turned on by the last frame-to-frame rotation, the start is near.
  const double from_previous = SpinErrorMm(0.0);
  const double damped = SpinErrorMm(0.5);
  // Measured: 23.8 mm from θ_t−1 (the previous warm start), 7.3 with half the last step (the
  // default), 0.05 with the full step (which on noisy input carries the noise on).
  EXPECT_LT(damped, 0.5 * from_previous);
  EXPECT_LT(SpinErrorMm(1.0), 1.0);
}

TEST(SkeletonFitterOptions, RejectsBadValues) {
  SkeletonFitterOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.projection_weight = -1;
  EXPECT_FALSE(options.Validate().ok());
  options = {};
  options.max_iterations = 0;
  EXPECT_FALSE(options.Validate().ok());
  options = {};
  options.warm_start_angular_velocity_fraction = 1.5;
  EXPECT_FALSE(options.Validate().ok());
  options.warm_start_angular_velocity_fraction = -0.1;
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace vnect::fitting
