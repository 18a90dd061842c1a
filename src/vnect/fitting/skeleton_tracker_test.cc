#include "vnect/fitting/skeleton_tracker.h"

#include <gtest/gtest.h>

#include "vnect/fitting/test_util.h"

namespace vnect {
namespace {

using fitting::testing::MakeObservation;
using fitting::testing::SyntheticMotion;

SkeletonTrackerOptions OptionsFor(const PinholeCamera& camera) {
  SkeletonTrackerOptions options;
  options.camera = camera;
  return options;
}

TEST(SkeletonTracker, BeatsTheNoisyInputAndKeepsBoneLengths) {
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  auto tracker = SkeletonTracker::Create(OptionsFor(camera)).value();
  SyntheticMotion motion(skeleton, 7);
  std::mt19937 rng(8);
  double input_error = 0, output_error = 0;
  int n = 0;
  for (int frame = 0; frame < 90; ++frame) {
    const Joints3D truth = motion.Global(frame / 30.0);
    const Observation o = MakeObservation(camera, truth, frame, frame * 33'333, 3.0, 30.0, rng);
    auto pose = tracker->Process(o);
    ASSERT_TRUE(pose.ok()) << pose.status().ToString();
    ASSERT_EQ(pose->state, TrackingState::kTracked);
    for (int j = 0; j < kNumJoints; ++j) {
      if (kJointParent[j] >= 0) {
        EXPECT_NEAR((pose->joints_3d_global_mm[j] - pose->joints_3d_global_mm[kJointParent[j]]).norm(),
                    skeleton.bone_length_mm(j), 1e-6);
      }
    }
    // Rotations and root reproduce the output positions.
    JointRotations r(kNumJoints);
    for (int j = 0; j < kNumJoints; ++j) r[j] = pose->joint_rotations[j].toRotationMatrix();
    const JointPositions fk = ForwardKinematics(skeleton, r, pose->root_mm);
    for (int j = 0; j < kNumJoints; ++j) EXPECT_LT((fk[j] - pose->joints_3d_global_mm[j]).norm(), 1e-6);
    if (frame < 10) continue;
    for (int j = 0; j < kNumJoints; ++j) {
      input_error += o.joints_3d_mm[j].norm() > 0 ? (o.joints_3d_mm[j] - (truth[j] - truth[kRootJoint])).norm() : 0;
      output_error += (pose->joints_3d_mm[j] - (truth[j] - truth[kRootJoint])).norm();
      ++n;
    }
  }
  EXPECT_LT(output_error / n, 0.7 * input_error / n);
}

TEST(SkeletonTracker, HandlesFramesWithoutAPersonMissingFramesAndJoints) {
  const Skeleton skeleton = Skeleton::Default().value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 640, 480).value();
  auto tracker = SkeletonTracker::Create(OptionsFor(camera)).value();
  SyntheticMotion motion(skeleton, 9);
  std::mt19937 rng(10);
  for (int frame = 0; frame < 40; ++frame) {
    if (frame % 7 == 3) continue;  // Missing frames: a gap in the timestamps.
    const Joints3D truth = motion.Global(frame / 30.0);
    Observation o = MakeObservation(camera, truth, frame, frame * 33'333, 1.0, 10.0, rng);
    const bool nobody = frame >= 20 && frame < 24;
    if (nobody) {
      for (auto& k : o.keypoints_2d) k.confidence = 0.0;
    }
    if (frame % 5 == 0) o.keypoints_2d[kLeftKnee].confidence = 0.0;
    auto pose = tracker->Process(o);
    ASSERT_TRUE(pose.ok()) << pose.status().ToString();
    EXPECT_EQ(pose->state, nobody ? TrackingState::kUntracked : TrackingState::kTracked);
    if (nobody) continue;
    EXPECT_LT((pose->joints_3d_global_mm[kHeadTop] - truth[kHeadTop]).norm(), 150.0) << frame;
    if (frame == 24) EXPECT_TRUE(tracker->last_fit_summary().initialized);
  }
}

TEST(SkeletonTracker, RejectsNonFiniteObservationsAndWrongImageSize) {
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 640, 480).value();
  auto tracker = SkeletonTracker::Create(OptionsFor(camera)).value();
  SyntheticMotion motion(Skeleton::Default().value(), 11);
  std::mt19937 rng(12);
  Observation o = MakeObservation(camera, motion.Global(0), 0, 0, 0, 0, rng);
  o.joints_3d_mm[kRightKnee].y() = std::numeric_limits<double>::quiet_NaN();
  auto pose = tracker->Process(o);
  ASSERT_FALSE(pose.ok());
  EXPECT_NE(pose.status().message().find("r_knee"), std::string::npos);
  o = MakeObservation(camera, motion.Global(0), 0, 0, 0, 0, rng);
  o.image_size = {1280, 720};
  EXPECT_FALSE(tracker->Process(o).ok());
}

TEST(SkeletonTracker, CalibratesBoneLengthsFromTheFirstFrames) {
  auto offsets = Skeleton::Default(1850.0)->rest_offsets();
  offsets[kRightElbow] *= 1.1;
  offsets[kLeftElbow] *= 1.1;
  const Skeleton subject = Skeleton::FromRestOffsets(SkeletonTopology::Body(), offsets).value();
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  SyntheticMotion motion(subject, 13);
  std::mt19937 rng(14);
  std::vector<Observation> observations;
  for (int frame = 0; frame < 60; ++frame) {
    observations.push_back(
        MakeObservation(camera, motion.Global(frame / 30.0), frame, frame * 33'333, 2.0, 15.0, rng));
  }
  // Up front, as `vnect fit` does.
  auto tracker = SkeletonTracker::Create(OptionsFor(camera)).value();
  ASSERT_TRUE(tracker->CalibrateFrom(observations).ok());
  EXPECT_NEAR(tracker->skeleton().bone_length_mm(kRightElbow), subject.bone_length_mm(kRightElbow), 10.0);
  EXPECT_NEAR(tracker->skeleton().bone_length_mm(kLeftKnee), subject.bone_length_mm(kLeftKnee), 10.0);
  // Streaming, as `vnect run` does: replaced once at frame 30.
  SkeletonTrackerOptions options = OptionsFor(camera);
  options.calibration_frames = 30;
  auto streaming = SkeletonTracker::Create(options).value();
  for (const Observation& o : observations) ASSERT_TRUE(streaming->Process(o).ok());
  EXPECT_NEAR(streaming->skeleton().bone_length_mm(kRightElbow), subject.bone_length_mm(kRightElbow), 10.0);
}

}  // namespace
}  // namespace vnect
