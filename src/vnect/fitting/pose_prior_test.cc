#include "vnect/fitting/pose_prior.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "vnect/fitting/cost_test_util.h"

#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/fitting/test_util.h"
#include "vnect/skeleton/hand_topology.h"
#include "vnect/geometry/rotation.h"

namespace vnect::fitting {
namespace {

double AngleRad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return LogSO3(a.transpose() * b).norm();
}

// An observation whose keypoints are all at the image centre with confidence 1.
Observation SeenObservation(int64_t timestamp_us) {
  Observation o;
  o.timestamp_us = timestamp_us;
  o.image_size = {640, 480};
  for (Keypoint2D& k : o.keypoints_2d) k = {Eigen::Vector2d(320, 240), 1.0};
  return o;
}

TEST(PosePriorCost, IsZeroAtTheTargetAndMatchesNumericDerivatives) {
  // On the body and on the body with both hands: the cost is sized by the model's topology.
  for (const auto& topology : {SkeletonTopology::Body(), BodyWithHandsTopology()}) {
  SCOPED_TRACE(topology->num_joints());
  std::mt19937 rng(3);
  PoseModel model(Skeleton::Default(1700.0, topology).value());
  model.SetReference(testing::RandomRotations(rng, 1.0, *topology));
  PosePriorTarget target(topology->num_joints());
  target.rotations = testing::RandomRotations(rng, 1.0, *topology);
  for (int j = 0; j < topology->num_joints(); ++j) target.weight[j] = 10.0 * (j + 1);
  PosePriorCost cost(&model);
  cost.SetTarget(target);
  ASSERT_EQ(cost.num_residuals(), 3 * model.num_rotated_joints());

  // At the x that reaches the target, every rotation is the target's and the residual is zero.
  Eigen::VectorXd x = testing::RandomParams(rng, 0.0, model);
  for (int i = 0; i < model.num_rotated_joints(); ++i) {
    const int j = model.RotatedJoint(i);
    x.segment<3>(3 + 3 * i) = LogSO3(model.reference()[j].transpose() * target.rotations[j]);
  }
  const JointRotations reached = model.Rotations(x.data());
  std::vector<double> r(cost.num_residuals());
  const double* parameters[] = {x.data()};
  ASSERT_TRUE(cost.Evaluate(parameters, r.data(), nullptr));
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-9);
  for (int i = 0; i < model.num_rotated_joints(); ++i) {
    const int j = model.RotatedJoint(i);
    EXPECT_LT(AngleRad(reached[j], target.rotations[j]), 1e-9);
  }

  // Elsewhere: the weighted distance, and the analytic Jacobian.
  x = testing::RandomParams(rng, 0.4, model);
  parameters[0] = x.data();  // The assignment may move x's storage.
  ASSERT_TRUE(cost.Evaluate(parameters, r.data(), nullptr));
  const int i = model.num_rotated_joints() - 1, j = model.RotatedJoint(i);
  EXPECT_NEAR(r[3 * i], std::sqrt(target.weight[j]) *
                            (x[3 + 3 * i] - LogSO3(model.reference()[j].transpose() *
                                                   target.rotations[j])[0]), 1e-9);
  testing::ExpectGradientsMatch(cost, x, 1e-7);
  }
}

TEST(NeutralPose, StandsSitsAndHangsTheArms) {
  const Skeleton skeleton = Skeleton::Default().value();
  const JointPositions stand = ForwardKinematics(skeleton, NeutralPose(LowerBodyPose::kStand),
                                           Eigen::Vector3d::Zero());
  const JointPositions sit = ForwardKinematics(skeleton, NeutralPose(LowerBodyPose::kSit),
                                         Eigen::Vector3d::Zero());
  for (auto [hip, knee, ankle, toe] : {std::array{kRightHip, kRightKnee, kRightAnkle, kRightToe},
                                       std::array{kLeftHip, kLeftKnee, kLeftAnkle, kLeftToe}}) {
    // Standing (y down, the person faces −z): knee and ankle straight below the hip.
    EXPECT_GT(stand[knee].y() - stand[hip].y(), 300.0);
    EXPECT_NEAR(stand[ankle].z(), stand[hip].z(), 1.0);
    EXPECT_LT(stand[toe].z(), stand[ankle].z() - 50.0);  // Feet forward.
    // Sitting: the knee in front of the hip at its height, the ankle below the knee.
    EXPECT_NEAR(sit[knee].y(), sit[hip].y(), 1.0);
    EXPECT_LT(sit[knee].z(), sit[hip].z() - 300.0);
    EXPECT_NEAR(sit[ankle].z(), sit[knee].z(), 1.0);
    EXPECT_GT(sit[ankle].y() - sit[knee].y(), 300.0);
    EXPECT_LT(sit[toe].z(), sit[ankle].z() - 50.0);
  }
  for (auto [shoulder, wrist] : {std::pair{kRightShoulder, kRightWrist},
                                 std::pair{kLeftShoulder, kLeftWrist}}) {
    EXPECT_GT(stand[wrist].y() - stand[shoulder].y(), 400.0);
    EXPECT_NEAR(stand[wrist].x(), stand[shoulder].x(), 1.0);
  }
}

TEST(JointObservedness, RampsWithConfidenceAndTowardsTheImageBorder) {
  PosePriorOptions options;  // Confidence 0.2 → 0, 0.5 → 1; margin 3 % of 480 = 14.4 px.
  Observation o = SeenObservation(0);
  o.keypoints_2d[kRightKnee].confidence = 0.35;
  o.keypoints_2d[kLeftKnee].confidence = 0.1;
  o.keypoints_2d[kRightAnkle].px = {320, 480 - 7.2};  // Half the margin inside the bottom.
  o.keypoints_2d[kLeftAnkle].px = {320, 500};          // Outside.
  o.keypoints_2d[kLeftWrist].px = {-3, 240};           // Outside.
  const std::array<double, kNumJoints> observed = JointObservedness(o, options);
  EXPECT_DOUBLE_EQ(observed[kNeck], 1.0);
  EXPECT_NEAR(observed[kRightKnee], 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(observed[kLeftKnee], 0.0);
  EXPECT_NEAR(observed[kRightAnkle], 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(observed[kLeftAnkle], 0.0);
  EXPECT_DOUBLE_EQ(observed[kLeftWrist], 0.0);
}

TEST(PosePrior, HoldsTheLastObservedPoseThenTurnsToTheNeutral) {
  PosePriorOptions options;  // Hold 0.5 s, blend 1 s.
  PosePrior prior(options);
  const JointRotations neutral = NeutralPose(options.lower_body);
  JointRotations fitted = neutral;
  fitted[kRightKnee] = ExpSO3(Eigen::Vector3d(1.2, 0.0, 0.0));  // A bent knee.

  prior.Observe(SeenObservation(0));
  EXPECT_DOUBLE_EQ(prior.Target().weight[kRightKnee], 0.0);  // Observed: no prior.
  prior.Remember(fitted);
  double previous_angle = 0.0;
  for (int64_t t_ms : {100, 400, 700, 1000, 1300, 1600, 2000}) {
    Observation o = SeenObservation(t_ms * 1000);
    o.keypoints_2d[kRightAnkle].confidence = 0.0;  // Nothing below the knee is seen.
    o.keypoints_2d[kRightToe].confidence = 0.0;
    const PartialView& view = prior.Observe(o);
    EXPECT_DOUBLE_EQ(view.observed[kRightAnkle], 0.0);
    prior.Remember(neutral);  // What a fit gives does not replace the held rotation.
    const PosePriorTarget target = prior.Target();
    EXPECT_DOUBLE_EQ(target.weight[kRightKnee], options.weight);
    EXPECT_DOUBLE_EQ(target.weight[kLeftKnee], 0.0);
    const double from_held = AngleRad(target.rotations[kRightKnee], fitted[kRightKnee]);
    if (t_ms <= 500) EXPECT_LT(from_held, 1e-9) << t_ms;
    if (t_ms >= 1500) EXPECT_LT(AngleRad(target.rotations[kRightKnee], neutral[kRightKnee]), 1e-9);
    EXPECT_GE(from_held, previous_angle - 1e-12) << t_ms;  // Monotone, no step back.
    previous_angle = from_held;
  }
  EXPECT_GT(previous_angle, 1.1);

  // Never observed since Reset(): at the neutral pose at once.
  prior.Reset();
  Observation o = SeenObservation(3'000'000);
  o.keypoints_2d[kRightAnkle].confidence = 0.0;
  o.keypoints_2d[kRightToe].confidence = 0.0;
  prior.Observe(o);
  EXPECT_LT(AngleRad(prior.Target().rotations[kRightKnee], neutral[kRightKnee]), 1e-9);
}

TEST(PosePrior, AJointSeenBelowObservesTheRotationsAboveIt) {
  const PosePriorOptions options;
  PosePrior prior(options);
  Observation o = SeenObservation(0);
  o.keypoints_2d[kRightElbow].confidence = 0.0;  // Below the image; the raised hand is in view.
  for (Joint j : {kRightKnee, kRightAnkle, kRightToe, kLeftKnee, kLeftAnkle, kLeftToe, kPelvis,
                  kRightHip, kLeftHip}) {
    o.keypoints_2d[j].confidence = 0.0;
  }
  prior.Observe(o);
  const PosePriorTarget target = prior.Target();
  EXPECT_DOUBLE_EQ(target.weight[kRightShoulder], 0.0);
  EXPECT_DOUBLE_EQ(target.weight[kRightElbow], 0.0);
  EXPECT_DOUBLE_EQ(target.weight[kSpine], 0.0);
  for (Joint j : {kRightHip, kRightKnee, kRightAnkle, kLeftHip, kLeftKnee, kLeftAnkle}) {
    EXPECT_DOUBLE_EQ(target.weight[j], options.weight) << kJointName[j];
  }
  EXPECT_DOUBLE_EQ(target.weight[kRootJoint], 0.0);  // The body's orientation has no prior.
}

// Legs the network cannot see: it still guesses them (here: a random, jumping guess with low
// confidence, and the feet below the image). Standing and sitting priors hold them steady in
// their pose; kFree fits the guess, as before partial views were handled.
struct LegsRun {
  double upper_error_mm = 0.0;          // Mean root-relative error of the upper body.
  double leg_second_difference_mm = 0.0;  // Mean |second difference| of knees and ankles.
  Eigen::Vector3d ankle_in_pelvis = Eigen::Vector3d::Zero();  // Last frame's r_ankle − r_hip.
  double leg_confidence = 0.0, upper_confidence = 0.0;  // Mean joint_confidence.
};

LegsRun TrackWithHiddenLegs(LowerBodyPose lower_body) {
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  SkeletonTrackerOptions options;
  options.camera = camera;
  options.pose_prior.lower_body = lower_body;
  auto tracker = SkeletonTracker::Create(options).value();
  testing::SyntheticMotion motion(skeleton, 11);
  std::mt19937 rng(12);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::array<Joint, 6> hidden = {kRightKnee, kRightAnkle, kRightToe,
                                       kLeftKnee,  kLeftAnkle,  kLeftToe};
  const std::array<Joint, 8> upper = {kHeadTop, kNeck, kRightShoulder, kRightElbow,
                                      kRightWrist, kLeftShoulder, kLeftElbow, kLeftWrist};
  LegsRun run;
  std::vector<Joints3D> outputs;
  int upper_count = 0;
  for (int frame = 0; frame < 60; ++frame) {
    const Joints3D truth = motion.Global(frame / 30.0);
    Observation o = testing::MakeObservation(camera, truth, frame, frame * 33'333, 2.0, 20.0, rng);
    for (Joint j : hidden) {
      o.keypoints_2d[j].confidence = 0.1;
      o.keypoints_2d[j].px += 40.0 * Eigen::Vector2d(n(rng), n(rng));
      o.joints_3d_mm[j] += 150.0 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    }
    auto pose = tracker->Process(o);
    EXPECT_TRUE(pose.ok() && pose->state == TrackingState::kTracked);
    if (!pose.ok() || pose->state != TrackingState::kTracked) return run;
    outputs.push_back(pose->joints_3d_mm);
    EXPECT_TRUE(pose->joint_confidence.has_value());
    for (Joint j : {kRightKnee, kRightAnkle, kLeftKnee, kLeftAnkle}) {
      run.leg_confidence += (*pose->joint_confidence)[j] / (4 * 60);
    }
    for (Joint j : upper) {
      run.upper_confidence += (*pose->joint_confidence)[j] / (upper.size() * 60);
      if (frame < 10) continue;
      run.upper_error_mm += (pose->joints_3d_mm[j] - (truth[j] - truth[kRootJoint])).norm();
      ++upper_count;
    }
    const Eigen::Matrix3d pelvis = pose->joint_rotations[kRootJoint].toRotationMatrix();
    run.ankle_in_pelvis =
        pelvis.transpose() * (pose->joints_3d_mm[kRightAnkle] - pose->joints_3d_mm[kRightHip]);
  }
  run.upper_error_mm /= upper_count;
  int count = 0;
  for (size_t t = 11; t + 1 < outputs.size(); ++t) {
    for (Joint j : {kRightKnee, kRightAnkle, kLeftKnee, kLeftAnkle}) {
      run.leg_second_difference_mm +=
          (outputs[t + 1][j] - 2.0 * outputs[t][j] + outputs[t - 1][j]).norm();
      ++count;
    }
  }
  run.leg_second_difference_mm /= count;
  return run;
}

TEST(PosePrior, HoldsHiddenLegsInTheChosenPoseWhileTheUpperBodyFollowsTheData) {
  const LegsRun stand = TrackWithHiddenLegs(LowerBodyPose::kStand);
  const LegsRun sit = TrackWithHiddenLegs(LowerBodyPose::kSit);
  const LegsRun free = TrackWithHiddenLegs(LowerBodyPose::kFree);
  std::printf("hidden legs' mean |second difference| (mm/frame²): stand %.2f, sit %.2f, free "
              "%.2f; upper-body error stand %.1f, free %.1f mm\n",
              stand.leg_second_difference_mm, sit.leg_second_difference_mm,
              free.leg_second_difference_mm, stand.upper_error_mm, free.upper_error_mm);
  for (const LegsRun* run : {&stand, &sit, &free}) {
    EXPECT_LT(run->upper_error_mm, 60.0);
    EXPECT_GT(run->upper_confidence, 0.99);
    EXPECT_LT(run->leg_confidence, 0.01);  // Marked unseen in every mode.
  }
  // Held: the legs are much steadier than the guess they were given.
  EXPECT_LT(stand.leg_second_difference_mm, 0.2 * free.leg_second_difference_mm);
  EXPECT_LT(sit.leg_second_difference_mm, 0.2 * free.leg_second_difference_mm);
  // In the pelvis's frame (rest axes: y down, front −z): standing, the ankle is below the hip;
  // sitting, in front of it.
  const double leg_mm = stand.ankle_in_pelvis.norm();
  EXPECT_GT(stand.ankle_in_pelvis.y(), 0.97 * leg_mm);
  EXPECT_LT(sit.ankle_in_pelvis.z(), -0.3 * leg_mm);
  EXPECT_GT(sit.ankle_in_pelvis.y(), 0.3 * leg_mm);
}

}  // namespace
}  // namespace vnect::fitting
