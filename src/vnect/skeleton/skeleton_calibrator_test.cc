#include "vnect/skeleton/skeleton_calibrator.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "vnect/geometry/rotation.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect {
namespace {

TEST(SkeletonCalibrator, RecoversTheSubjectsProportionsFromNoisyFrames) {
  // The subject: longer legs, wider shoulders and a lower neck than the default.
  auto offsets = Skeleton::Default(1800.0)->rest_offsets();
  offsets[kRightKnee] *= 1.1;
  offsets[kLeftKnee] *= 1.1;
  offsets[kRightShoulder] = {-190, 40, 10};
  offsets[kLeftShoulder] = {190, 40, 10};
  const Skeleton subject = Skeleton::FromRestOffsets(SkeletonTopology::Body(), offsets).value();

  SkeletonCalibrator calibrator(Skeleton::Default().value());
  std::mt19937 rng(5);
  // CNN-like noise: 25 mm across the view, 50 mm in depth. Averaged lengths would come out
  // 5-20 mm too long.
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<Eigen::Vector3d, kNumJoints> axis;
  std::array<double, kNumJoints> phase;
  for (int j = 0; j < kNumJoints; ++j) {
    axis[j] = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    phase[j] = 3 * u(rng);
  }
  std::array<bool, kNumJoints> present;
  present.fill(true);
  for (int frame = 0; frame < 300; ++frame) {
    // Smooth motion at 30 Hz: every joint swings by up to 0.5 rad at 0.5 Hz.
    JointRotations r = IdentityRotations();
    for (int j = 0; j < kNumJoints; ++j) {
      r[j] = ExpSO3(axis[j] * 0.5 * std::sin(M_PI * frame / 30.0 + phase[j]));
    }
    JointPositions p = ForwardKinematics(subject, r, Eigen::Vector3d::Zero());
    for (auto& joint : p) joint += Eigen::Vector3d(25 * noise(rng), 25 * noise(rng), 50 * noise(rng));
    calibrator.Add(p, present);
  }
  const Skeleton calibrated = calibrator.Build().value();
  double sum_error = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    if (j == kRootJoint) continue;
    // Group bones are short and their alignment absorbs part of the noise: looser.
    const bool in_group = SkeletonTopology::Body()->children(kJointParent[j]).size() > 1;
    EXPECT_NEAR(calibrated.bone_length_mm(j), subject.bone_length_mm(j), in_group ? 20.0 : 10.0)
        << kJointName[j];
    sum_error += calibrated.bone_length_mm(j) - subject.bone_length_mm(j);
  }
  // No bias: the signed errors cancel (one-sided averaging gives > +5 mm per bone).
  EXPECT_LT(std::abs(sum_error / (kNumJoints - 1)), 3.0);
  // Group shapes come out in the base's orientation, with the subject's geometry.
  EXPECT_NEAR((calibrated.rest_offset(kRightShoulder) - calibrated.rest_offset(kLeftShoulder)).norm(),
              380.0, 20.0);
  EXPECT_LT(calibrated.rest_offset(kRightShoulder).x(), 0.0);
}

TEST(SkeletonCalibrator, KeepsTheLengthsOfFastTurningBones) {
  // A back flip: the whole body turns once about the x axis within a second, with the angular speed
  // ramping up to about 0.4 rad per frame at 30 Hz and down again, while the forearms and shins swing
  // fast. A rigid turn does not change a bone's length, so neither may the estimate; projecting each
  // bone onto its direction a few frames away (the previous estimator) came out 17 % short in all
  // here, the shins by half.
  const Skeleton subject = Skeleton::Default(1800.0).value();
  SkeletonCalibrator calibrator(Skeleton::Default().value());
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::array<bool, kNumJoints> present;
  present.fill(true);
  for (int frame = 0; frame < 60; ++frame) {
    const double t = std::clamp((frame - 15) / 30.0, 0.0, 1.0);
    const double flip = 2.0 * M_PI * t * t * (3.0 - 2.0 * t);  // Smoothstep: 0 -> 2π.
    const double swing = 1.2 * std::sin(2.0 * M_PI * 2.5 * frame / 30.0);
    JointRotations r = IdentityRotations();
    r[kPelvis] = ExpSO3(Eigen::Vector3d(flip, 0.0, 0.0));
    for (Joint j : {kRightElbow, kLeftElbow, kRightKnee, kLeftKnee}) {
      r[j] = ExpSO3(Eigen::Vector3d(swing, 0.3 * swing, 0.0));
    }
    // Root-relative, as P^L is: the pelvis is exactly 0, every other joint is noisy.
    JointPositions p = ForwardKinematics(subject, r, Eigen::Vector3d::Zero());
    for (int j = 0; j < kNumJoints; ++j) {
      if (j != kRootJoint) p[j] += Eigen::Vector3d(25 * noise(rng), 25 * noise(rng), 50 * noise(rng));
    }
    calibrator.Add(p, present);
  }
  const Skeleton calibrated = calibrator.Build().value();
  double calibrated_sum = 0.0, subject_sum = 0.0;
  for (int j = 0; j < kNumJoints; ++j) {
    if (j == kRootJoint || SkeletonTopology::Body()->children(kJointParent[j]).size() != 1) continue;
    // Hands and toes are shorter than the noise: looser.
    const double tolerance = subject.bone_length_mm(j) < 200.0 ? 0.3 : 0.08;
    EXPECT_NEAR(calibrated.bone_length_mm(j) / subject.bone_length_mm(j), 1.0, tolerance) << kJointName[j];
    calibrated_sum += calibrated.bone_length_mm(j);
    subject_sum += subject.bone_length_mm(j);
  }
  // The overall size sets the depth the fit puts the body at: within 2 %.
  EXPECT_NEAR(calibrated_sum / subject_sum, 1.0, 0.02);
}

TEST(SkeletonCalibrator, KeepsUnseenBonesAndFailsWithoutFrames) {
  const Skeleton base = Skeleton::Default().value();
  SkeletonCalibrator calibrator(base);
  EXPECT_FALSE(calibrator.Build().ok());
  std::array<bool, kNumJoints> present;
  present.fill(true);
  present[kLeftWrist] = false;
  JointPositions p = ForwardKinematics(Skeleton::Default(2000.0).value(), IdentityRotations(),
                                 Eigen::Vector3d::Zero());
  for (int frame = 0; frame < 5; ++frame) calibrator.Add(p, present);
  const Skeleton calibrated = calibrator.Build().value();
  EXPECT_NEAR(calibrated.bone_length_mm(kLeftWrist), base.bone_length_mm(kLeftWrist), 1e-9);
  EXPECT_NEAR(calibrated.bone_length_mm(kLeftHand), base.bone_length_mm(kLeftHand), 1e-9);
  EXPECT_NEAR(calibrated.bone_length_mm(kRightWrist),
              base.bone_length_mm(kRightWrist) * 2000.0 / 1700.0, 1e-9);
}

}  // namespace
}  // namespace vnect
