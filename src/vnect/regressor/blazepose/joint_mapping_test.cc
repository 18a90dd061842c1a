#include "vnect/regressor/blazepose/joint_mapping.h"

#include <gtest/gtest.h>

#include <vector>

namespace vnect::blazepose {
namespace {

// 33 landmarks where landmark i sits at (i, 2i) px and (i, −i, 2i) cm, all fully visible.
void MakeLandmarks(std::vector<Landmark>* image, std::vector<Landmark>* world) {
  for (int i = 0; i < kNumBodyLandmarks; ++i) {
    image->push_back({float(i), float(2 * i), 0.0f, 1.0f, 1.0f});
    world->push_back({i * 0.01f, -i * 0.01f, 2 * i * 0.01f, 1.0f, 1.0f});
  }
}

TEST(LandmarksToJoints, DirectJointsTakeTheirLandmarkAndThePelvisIsTheOrigin) {
  std::vector<Landmark> image, world;
  MakeLandmarks(&image, &world);
  Keypoints2D keypoints;
  Joints3D joints;
  LandmarksToJoints(image, world, &keypoints, &joints);
  EXPECT_DOUBLE_EQ(keypoints[kRightElbow].px.x(), 14.0);
  EXPECT_DOUBLE_EQ(keypoints[kLeftWrist].px.y(), 2.0 * 15);
  EXPECT_DOUBLE_EQ(keypoints[kRightToe].px.x(), 32.0);
  // Pelvis = midpoint of hips 23 and 24 = 23.5 in 2D; exactly 0 in 3D.
  EXPECT_DOUBLE_EQ(keypoints[kPelvis].px.x(), 23.5);
  EXPECT_TRUE(joints[kPelvis].isZero());
  // 3D in mm, root-relative: r_knee is landmark 26 → (26 − 23.5) cm in x.
  EXPECT_NEAR(joints[kRightKnee].x(), 25.0, 1e-4);
  EXPECT_NEAR(joints[kRightKnee].y(), -25.0, 1e-4);
  EXPECT_NEAR(joints[kRightKnee].z(), 50.0, 1e-4);
  // Hands: midpoint of pinky and index (18, 20 right; 17, 19 left).
  EXPECT_DOUBLE_EQ(keypoints[kRightHand].px.x(), 19.0);
  EXPECT_DOUBLE_EQ(keypoints[kLeftHand].px.x(), 18.0);
}

TEST(LandmarksToJoints, DerivedHeadNeckSpineAndHeadTop) {
  std::vector<Landmark> image, world;
  MakeLandmarks(&image, &world);
  Keypoints2D keypoints;
  Joints3D joints;
  LandmarksToJoints(image, world, &keypoints, &joints);
  const double head = 7.5, neck = 11.5, pelvis = 23.5;  // Ears, shoulders, hips midpoints.
  EXPECT_DOUBLE_EQ(keypoints[kHead].px.x(), head);
  EXPECT_DOUBLE_EQ(keypoints[kNeck].px.x(), neck);
  EXPECT_DOUBLE_EQ(keypoints[kSpine].px.x(), (neck + pelvis) / 2);
  EXPECT_NEAR(keypoints[kHeadTop].px.x(), head + kHeadTopExtension * (head - neck), 1e-12);
  EXPECT_NEAR(joints[kHeadTop].x(), 10.0 * (head + kHeadTopExtension * (head - neck) - pelvis), 1e-3);
}

TEST(LandmarksToJoints, ConfidenceIsTheWeakestSourceOfVisibilityAndPresence) {
  std::vector<Landmark> image, world;
  MakeLandmarks(&image, &world);
  image[landmark::kRightWrist].visibility = 0.3f;
  image[landmark::kLeftEar].presence = 0.2f;
  image[landmark::kLeftShoulder].visibility = 0.6f;
  Keypoints2D keypoints;
  Joints3D joints;
  LandmarksToJoints(image, world, &keypoints, &joints);
  EXPECT_FLOAT_EQ(keypoints[kRightWrist].confidence, 0.3f);
  EXPECT_FLOAT_EQ(keypoints[kHead].confidence, 0.2f);
  EXPECT_FLOAT_EQ(keypoints[kHeadTop].confidence, 0.2f);
  EXPECT_FLOAT_EQ(keypoints[kNeck].confidence, 0.6f);
  EXPECT_FLOAT_EQ(keypoints[kSpine].confidence, 0.6f);
  EXPECT_FLOAT_EQ(keypoints[kRightKnee].confidence, 1.0f);
}

}  // namespace
}  // namespace vnect::blazepose
