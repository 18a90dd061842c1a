#include "vnect/skeleton/skeleton.h"

#include <gtest/gtest.h>

namespace vnect {
namespace {

TEST(Skeleton, NormalizedHasThePapersKneeNeckHeight) {
  EXPECT_NEAR(Skeleton::Normalized().KneeNeckMm(), 920.0, 1e-9);
}

TEST(Skeleton, DefaultIsScaledToThePersonHeight) {
  for (double height : {1500.0, 1700.0, 1950.0}) {
    auto skeleton = Skeleton::Default(height);
    ASSERT_TRUE(skeleton.ok());
    EXPECT_NEAR(skeleton->HeightMm(), height, 1e-9);
    // Uniform scaling: knee–neck keeps its share of the height.
    EXPECT_NEAR(skeleton->KneeNeckMm() / height,
                Skeleton::Normalized().KneeNeckMm() / Skeleton::Normalized().HeightMm(), 1e-12);
  }
  EXPECT_FALSE(Skeleton::Default(0.0).ok());
  EXPECT_FALSE(Skeleton::Default(-1.0).ok());
}

TEST(Skeleton, DefaultProportionsArePlausible) {
  const Skeleton s = Skeleton::Default(1700.0).value();
  // Segment lengths within anthropometric ranges for a 1.7 m adult.
  EXPECT_GT(s.bone_length_mm(kRightKnee), 380);   // Thigh.
  EXPECT_LT(s.bone_length_mm(kRightKnee), 480);
  EXPECT_GT(s.bone_length_mm(kRightElbow), 250);  // Upper arm.
  EXPECT_LT(s.bone_length_mm(kRightElbow), 340);
  EXPECT_DOUBLE_EQ(s.bone_length_mm(kRightKnee), s.bone_length_mm(kLeftKnee));
  const auto rest = s.RestPositions();
  // Facing the camera in OpenCV axes: the person's right is −x, up is −y, toes point to −z.
  EXPECT_LT(rest[kRightShoulder].x(), 0.0);
  EXPECT_GT(rest[kLeftHip].x(), 0.0);
  EXPECT_LT(rest[kHeadTop].y(), rest[kNeck].y());
  EXPECT_LT(rest[kRightToe].z(), rest[kRightAnkle].z());
}

TEST(Skeleton, FromRestOffsetsRejectsDegenerateBones) {
  auto offsets = Skeleton::Normalized().rest_offsets();
  EXPECT_TRUE(Skeleton::FromRestOffsets(SkeletonTopology::Body(), offsets).ok());
  offsets[kLeftElbow] = Eigen::Vector3d::Zero();
  auto bad = Skeleton::FromRestOffsets(SkeletonTopology::Body(), offsets);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("l_elbow"), std::string::npos);
}

}  // namespace
}  // namespace vnect
