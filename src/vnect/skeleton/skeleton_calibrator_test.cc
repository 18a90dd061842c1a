#include "vnect/skeleton/skeleton_calibrator.h"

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
  const Skeleton subject = Skeleton::FromRestOffsets(offsets).value();

  SkeletonCalibrator calibrator(Skeleton::Default().value());
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 5.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<bool, kNumJoints> present;
  present.fill(true);
  for (int frame = 0; frame < 200; ++frame) {
    JointRotations r = IdentityRotations();
    for (int j = 0; j < kNumJoints; ++j) {
      r[j] = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.6);
    }
    Joints3D p = ForwardKinematics(subject, r, Eigen::Vector3d::Zero());
    for (auto& joint : p) joint += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    calibrator.Add(p, present);
  }
  const Skeleton calibrated = calibrator.Build().value();
  for (int j = 0; j < kNumJoints; ++j) {
    if (j == kRootJoint) continue;
    // Noise of 5 mm per coordinate lengthens one-child bones by about sigma^2 / length < 0.5 mm.
    EXPECT_NEAR(calibrated.bone_length_mm(j), subject.bone_length_mm(j), 1.5) << kJointName[j];
  }
  // Group shapes come out in the base's orientation, with the subject's geometry.
  EXPECT_NEAR((calibrated.rest_offset(kRightShoulder) - calibrated.rest_offset(kLeftShoulder)).norm(),
              380.0, 2.0);
  EXPECT_LT(calibrated.rest_offset(kRightShoulder).x(), 0.0);
}

TEST(SkeletonCalibrator, KeepsUnseenBonesAndFailsWithoutFrames) {
  const Skeleton base = Skeleton::Default().value();
  SkeletonCalibrator calibrator(base);
  EXPECT_FALSE(calibrator.Build().ok());
  std::array<bool, kNumJoints> present;
  present.fill(true);
  present[kLeftWrist] = false;
  Joints3D p = ForwardKinematics(Skeleton::Default(2000.0).value(), IdentityRotations(),
                                 Eigen::Vector3d::Zero());
  calibrator.Add(p, present);
  const Skeleton calibrated = calibrator.Build().value();
  EXPECT_NEAR(calibrated.bone_length_mm(kLeftWrist), base.bone_length_mm(kLeftWrist), 1e-9);
  EXPECT_NEAR(calibrated.bone_length_mm(kLeftHand), base.bone_length_mm(kLeftHand), 1e-9);
  EXPECT_NEAR(calibrated.bone_length_mm(kRightWrist),
              base.bone_length_mm(kRightWrist) * 2000.0 / 1700.0, 1e-9);
}

}  // namespace
}  // namespace vnect
