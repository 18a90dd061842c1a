#include "vnect/fitting/hand_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "vnect/fitting/finger_limits.h"
#include "vnect/fitting/hand_fit.h"
#include "vnect/fitting/hand_wrists.h"
#include "vnect/fitting/near_plane_cost.h"
#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/fitting/test_util.h"
#include "vnect/geometry/rotation.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect::fitting {
namespace {

constexpr double kDeg = M_PI / 180.0;

const PinholeCamera& Camera() {
  static const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 960, 540).value();
  return camera;
}

Skeleton HandsSkeleton() { return Skeleton::Default(1700.0, BodyWithHandsTopology()).value(); }

// A hand pose within the joints' ranges: each finger curled by `curl` (a fraction of a fist), the
// wrist turned (the twist the body cannot see).
HandPose CurledHand(HandSide side, double curl) {
  HandPose pose;
  pose.wrist = ExpSO3(Eigen::Vector3d(0.9, 0.3, -0.2));
  for (int i = 0; i < kNumHandJoints; ++i) {
    pose.fingers[i] = Eigen::Matrix3d::Identity();
    if (!IsRotatedHandJoint(i)) continue;
    const FingerAxes axes = AxesOfHandJoint(side, i);
    const double flexion = i < 4 ? 0.3 * curl : curl * (1.2 - 0.2 * (i % 4));
    const double spread = i % 4 == 0 && i >= 4 ? 0.05 * (i / 4 - 2.5) : 0.0;
    pose.fingers[i] = ExpSO3(flexion * axes.flexion + spread * axes.spread);
  }
  return pose;
}

HandAnchor AnchorAt(const Eigen::Vector3d& wrist) {
  return HandAnchor{wrist, ExpSO3(Eigen::Vector3d(0.0, 0.0, -1.2))};
}

// What a perfect hand network would see of `pose`: world landmarks from the wrist, pixels.
HandLandmarks LandmarksOf(const HandBones& bones, const HandAnchor& anchor, const HandPose& pose) {
  const HandPositions p = HandForwardKinematics(bones, anchor, pose);
  HandLandmarks landmarks;
  landmarks.world_mm[0] = Eigen::Vector3d::Zero();
  landmarks.image_px[0] = Camera().Project<double>(anchor.wrist_in_cam);
  for (int i = 0; i < kNumHandJoints; ++i) {
    landmarks.world_mm[i + 1] = p.joints[i] - anchor.wrist_in_cam;
    landmarks.image_px[i + 1] = Camera().Project<double>(p.joints[i]);
  }
  return landmarks;
}

double WorstJointError(const HandPositions& a, const HandPositions& b) {
  double worst = (a.hand - b.hand).norm();
  for (int i = 0; i < kNumHandJoints; ++i) worst = std::max(worst, (a.joints[i] - b.joints[i]).norm());
  return worst;
}

TEST(FingerLimits, AxesAreOrthonormalAndFlexionCurlsTowardsThePalm) {
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    for (int i = 0; i < kNumHandJoints; ++i) {
      if (!IsRotatedHandJoint(i)) continue;
      const FingerAxes a = AxesOfHandJoint(side, i);
      EXPECT_NEAR(a.flexion.cross(a.twist).dot(a.spread), 1.0, 1e-12);  // Orthonormal.
      // A positive flexion moves the bone's end towards the palm (+y at rest).
      const Eigen::Vector3d bent = ExpSO3(0.5 * a.flexion) * a.twist;
      EXPECT_GT(bent.y(), 0.4) << i;
    }
  }
}

TEST(HandFit, RecoversAKnownHandPoseFromClosedForm) {
  const Skeleton skeleton = HandsSkeleton();
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const HandBones bones = HandBones::FromSkeleton(skeleton, side);
    const HandAnchor anchor = AnchorAt({150.0, 50.0, 1200.0});
    const HandPose truth = CurledHand(side, 0.6);
    const HandLandmarks landmarks = LandmarksOf(bones, anchor, truth);
    const HandPose start = InitialHandPose(bones, anchor, landmarks);
    HandFitSummary summary;
    const HandPose fitted = FitHand(side, bones, anchor, landmarks, Camera(), HandFitWeights(),
                                    start, false, 20, &summary);
    const double error = WorstJointError(HandForwardKinematics(bones, anchor, fitted),
                                         HandForwardKinematics(bones, anchor, truth));
    // The weak pull towards the relaxed hand is all that keeps the fit off the truth.
    EXPECT_LT(error, 1.0) << summary.termination;
    EXPECT_LT(LogSO3(fitted.wrist.transpose() * truth.wrist).norm(), 1.0 * kDeg);
  }
}

TEST(HandFit, FingersDoNotBendBackwards) {
  const Skeleton skeleton = HandsSkeleton();
  const HandSide side = HandSide::kRight;
  const HandBones bones = HandBones::FromSkeleton(skeleton, side);
  const HandAnchor anchor = AnchorAt({0.0, 0.0, 1000.0});
  // Landmarks of index and middle fingers bent 40° backwards at the PIP and DIP.
  HandPose bent = CurledHand(side, 0.0);
  for (int i : {5, 6, 9, 10}) bent.fingers[i] = ExpSO3(-40 * kDeg * AxesOfHandJoint(side, i).flexion);
  const HandLandmarks landmarks = LandmarksOf(bones, anchor, bent);
  const HandPose fitted = FitHand(side, bones, anchor, landmarks, Camera(), HandFitWeights(),
                                  InitialHandPose(bones, anchor, landmarks), false, 20, nullptr);
  for (int i : {5, 6, 9, 10}) {
    const FingerJointLimits& limits = LimitsOfHandJoint(i);
    const Eigen::Vector3d fst =
        FlexionSpreadTwist<double>(AxesOfHandJoint(side, i), LogSO3(fitted.fingers[i]));
    EXPECT_GT(fst[0], limits.min_flexion_rad - 2 * kDeg) << kHandJointName[i];
  }
}

// A webcam close-up: the body's wrist 120 mm from the lens and the landmarks' fingers pointing
// straight at it, 160-190 mm long. The solve is not given up (the start has joints behind the
// camera) and the near-plane barrier keeps every joint about kNearPlaneMm in front of it, where
// its projection means something.
TEST(HandFit, KeepsTheFingersInFrontOfTheLens) {
  const Skeleton skeleton = HandsSkeleton();
  const HandSide side = HandSide::kRight;
  const HandBones bones = HandBones::FromSkeleton(skeleton, side);
  HandPose open = CurledHand(side, 0.0);
  open.wrist.setIdentity();
  const HandPositions rest = HandForwardKinematics(bones, HandAnchor{}, open);
  // The forearm turned so that the open hand's middle finger points at the camera (−z).
  const Eigen::Matrix3d at_lens =
      Eigen::Quaterniond::FromTwoVectors(rest.joints[11], -Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  const HandAnchor near{{0.0, 0.0, 120.0}, at_lens};
  // What the network sees: the same hand, far enough to project, read relative to the wrist.
  const HandLandmarks landmarks = LandmarksOf(bones, HandAnchor{{0.0, 0.0, 1000.0}, at_lens}, open);
  ASSERT_LT(HandForwardKinematics(bones, near, open).joints[11].z(), 0.0);  // Behind the lens.
  HandFitSummary summary;
  const HandPose fitted = FitHand(side, bones, near, landmarks, Camera(), HandFitWeights(), open,
                                  false, 20, &summary);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_GT(summary.total_cost, 0.0);
  const HandPositions p = HandForwardKinematics(bones, near, fitted);
  for (int i = 0; i < kNumHandJoints; ++i) {
    EXPECT_GT(p.joints[i].z(), kNearPlaneMm - 15.0) << kHandJointName[i];
  }
}

// A synthetic person with both hands: the body of test_util's motion, hands curling over time.
class Person {
 public:
  Person() : skeleton_(HandsSkeleton()), body_(Skeleton::Default().value()), motion_(body_, 3) {}

  Observation At(int frame, bool right_visible, std::mt19937& rng, double hand_sigma_mm = 0.0) {
    const double t = frame / 30.0;
    JointRotations body_rotations;
    const Joints3D body = motion_.Global(t, &body_rotations);
    Observation o = testing::MakeObservation(Camera(), body, frame, frame * 33'333, 1.0, 10.0, rng);
    JointRotations r = IdentityRotations(skeleton_.num_joints());
    std::copy(body_rotations.begin(), body_rotations.end(), r.begin());
    for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
      const HandPose hand = CurledHand(side, 0.5 + 0.4 * std::sin(2.0 * t));
      for (int i = 0; i < kNumHandJoints; ++i) r[HandJointId(side, i)] = hand.fingers[i];
    }
    const JointPositions p = ForwardKinematics(skeleton_, r, testing::SyntheticMotion::Root(t));
    std::normal_distribution<double> n(0.0, hand_sigma_mm);
    for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
      if (side == HandSide::kRight && !right_visible) continue;
      HandObservation hand;
      const int wrist = side == HandSide::kRight ? kRightWrist : kLeftWrist;
      for (int k = 0; k < kNumHandLandmarks; ++k) {
        const Eigen::Vector3d& q = k == 0 ? p[wrist] : p[HandJointId(side, k - 1)];
        hand.world_landmarks_mm[k] = q - p[wrist] + Eigen::Vector3d(n(rng), n(rng), n(rng));
        hand.landmarks_px[k] << Camera().Project<double>(q), 0.0;
      }
      hand.tracked = true;
      hand.score = 0.99;
      (side == HandSide::kRight ? o.hands.right : o.hands.left) = hand;
    }
    return o;
  }

 private:
  Skeleton skeleton_, body_;
  testing::SyntheticMotion motion_;
};

SkeletonTrackerOptions HandsOn() {
  SkeletonTrackerOptions options;
  options.camera = Camera();
  options.hands.enabled = true;
  return options;
}

// The angle between two hand poses' finger rotations, largest over the joints (rad).
double LargestFingerTurn(const SkeletonPose& a, const SkeletonPose& b, HandSide side) {
  double worst = 0.0;
  for (int i = 0; i < kNumHandJoints; ++i) {
    const int e = HandJointId(side, i) - kNumJoints;
    worst = std::max(worst, a.extra_joint_rotations[e].angularDistance(b.extra_joint_rotations[e]));
  }
  return worst;
}

TEST(SkeletonTrackerHands, AHandThatDisappearsTurnsSmoothlyToTheRelaxedPose) {
  auto tracker = SkeletonTracker::Create(HandsOn()).value();
  Person person;
  std::mt19937 rng(1);
  std::vector<SkeletonPose> poses;
  for (int frame = 0; frame < 60; ++frame) {
    auto pose = tracker->Process(person.At(frame, frame < 20, rng));
    ASSERT_TRUE(pose.ok()) << pose.status().ToString();
    ASSERT_TRUE(pose->hands_tracked.has_value());
    EXPECT_EQ(pose->hands_tracked->right, frame < 20) << frame;
    EXPECT_TRUE(pose->hands_tracked->left) << frame;
    ASSERT_EQ(pose->extra_joint_rotations.size(), 2u * kNumHandJoints);
    poses.push_back(*pose);
  }
  // Smooth: the relaxation (0.5 s, 15 frames) turns no joint by more than 0.1 rad a frame.
  for (int frame = 21; frame < 60; ++frame) {
    EXPECT_LT(LargestFingerTurn(poses[frame], poses[frame - 1], HandSide::kRight), 0.1) << frame;
  }
  // And ends on the relaxed hand.
  const auto relaxed = RelaxedHandPose(HandSide::kRight);
  for (int i = 0; i < kNumHandJoints; ++i) {
    const Eigen::Quaterniond q = poses.back().extra_joint_rotations[HandJointId(HandSide::kRight, i) - kNumJoints];
    EXPECT_LT(q.angularDistance(Eigen::Quaterniond(relaxed[i])), 1e-6) << kHandJointName[i];
  }
}

TEST(SkeletonTrackerHands, FollowsTheFingersWithConstantBonesAndLeavesTheBodyAlone) {
  SkeletonTrackerOptions off = HandsOn();
  off.hands.enabled = false;
  auto with_hands = SkeletonTracker::Create(HandsOn()).value();
  auto body_only = SkeletonTracker::Create(off).value();
  Person person;
  std::mt19937 rng_a(5), rng_b(5);
  std::vector<double> errors;
  for (int frame = 0; frame < 90; ++frame) {
    const Observation o = person.At(frame, true, rng_a, 2.0);
    auto hands = with_hands->Process(o);
    const HandFitOptions fit = HandsOn().hands;
    auto body = body_only->Process(WithWristsFromHands(person.At(frame, true, rng_b, 2.0),
                                                       fit.min_score, fit.max_wrist_offset));
    ASSERT_TRUE(hands.ok() && body.ok());
    // The body's fit sees the hands only through its wrists and knuckles (hand_wrists.h): every
    // joint but the hand joints (which the fingers' bones now carry) is where the body-only fit
    // of the same wrists puts it.
    for (int j = 0; j < kNumJoints; ++j) {
      if (j == kRightHand || j == kLeftHand) continue;
      EXPECT_LT((hands->joints_3d_global_mm[j] - body->joints_3d_global_mm[j]).norm(), 1e-9);
    }
    const Skeleton& skeleton = with_hands->skeleton();
    ASSERT_EQ(skeleton.num_joints(), kNumJoints + 2 * kNumHandJoints);
    for (int e = 0; e < 2 * kNumHandJoints; ++e) {
      const int j = kNumJoints + e;
      const int parent = skeleton.topology().parent(j);
      const Eigen::Vector3d from = parent < kNumJoints ? hands->joints_3d_global_mm[parent]
                                                       : hands->extra_joints_3d_global_mm[parent - kNumJoints];
      if (frame > HandFitOptions().calibration_frames) {
        EXPECT_NEAR((hands->extra_joints_3d_global_mm[e] - from).norm(), skeleton.bone_length_mm(j), 1e-6);
      }
    }
    // The fingers against the landmarks, from the fitted wrist.
    if (frame < 40) continue;
    for (int k = 1; k < kNumHandLandmarks; ++k) {
      const Eigen::Vector3d fitted = hands->extra_joints_3d_global_mm[k - 1] - hands->joints_3d_global_mm[kRightWrist];
      errors.push_back((fitted - o.hands.right->world_landmarks_mm[k]).norm());
    }
  }
  std::sort(errors.begin(), errors.end());
  std::printf("fingers vs landmarks from the wrist: median %.2f mm, worst %.2f mm\n",
              errors[errors.size() / 2], errors.back());
  // Landmarks with 2 mm of noise, the body's 2D and 3D with 1 px and 10 mm (measured at the
  // commit that set these bounds: median 6.1 mm).
  EXPECT_LT(errors[errors.size() / 2], 8.0);
  EXPECT_LT(errors.back(), 25.0);
}

// With one hand in view, MediaPipe's two hand regions can both land on it (the shared webcam
// close-up: a raised right thumb, the left arm out of view, found as both hands): the copy whose
// own arm's wrist is farther from it is not fitted, even where the wrist-offset check lets both
// through (a close-up's hand is many hand lengths of nothing; here: any offset is accepted).
TEST(SkeletonTrackerHands, OneHandFoundAsBothIsFittedOnlyAsTheNearerArmsHand) {
  SkeletonTrackerOptions options = HandsOn();
  options.hands.max_wrist_offset = 1e6;
  auto tracker = SkeletonTracker::Create(options).value();
  Person person;
  std::mt19937 rng(3);
  for (int frame = 0; frame < 10; ++frame) {
    Observation o = person.At(frame, true, rng);
    o.hands.left = o.hands.right;
    auto pose = tracker->Process(o);
    ASSERT_TRUE(pose.ok()) << pose.status().ToString();
    ASSERT_TRUE(pose->hands_tracked.has_value());
    EXPECT_TRUE(pose->hands_tracked->right) << frame;
    EXPECT_FALSE(pose->hands_tracked->left) << frame;
  }
}

}  // namespace
}  // namespace vnect::fitting
