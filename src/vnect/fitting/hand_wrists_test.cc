#include "vnect/fitting/hand_wrists.h"

#include <gtest/gtest.h>

namespace vnect::fitting {
namespace {

// A hand seen with its wrist at `wrist` and its knuckles 100 px above it (hand length 100 px):
// index MCP 20 px left of the middle one, pinky MCP 20 px right.
HandObservation HandAt(const Eigen::Vector2d& wrist, double score = 0.99) {
  HandObservation hand;
  hand.tracked = true;
  hand.score = score;
  for (auto& p : hand.landmarks_px) p = Eigen::Vector3d(wrist.x(), wrist.y() - 100, 0);
  hand.landmarks_px[0] = Eigen::Vector3d(wrist.x(), wrist.y(), 0);
  hand.landmarks_px[5] = Eigen::Vector3d(wrist.x() - 20, wrist.y() - 100, 0);
  hand.landmarks_px[17] = Eigen::Vector3d(wrist.x() + 20, wrist.y() - 100, 0);
  return hand;
}

Observation BodyWithWrists(const Eigen::Vector2d& right, const Eigen::Vector2d& left) {
  Observation observation;
  for (Keypoint2D& k : observation.keypoints_2d) k = {Eigen::Vector2d(500, 500), 0.9};
  observation.keypoints_2d[kRightWrist] = {right, 0.2};
  observation.keypoints_2d[kLeftWrist] = {left, 0.2};
  return observation;
}

TEST(WithWristsFromHands, ASeenHandGivesItsArmsWristAndKnuckles) {
  Observation observation = BodyWithWrists({300, 400}, {700, 400});
  observation.hands.right = HandAt({340, 410});  // 41 px from the body's guess.
  const Observation out = WithWristsFromHands(observation, 0.5, 1.0);
  EXPECT_EQ(out.keypoints_2d[kRightWrist].px, Eigen::Vector2d(340, 410));
  EXPECT_DOUBLE_EQ(out.keypoints_2d[kRightWrist].confidence, 0.99);
  EXPECT_EQ(out.keypoints_2d[kRightHand].px, Eigen::Vector2d(340, 310));
  EXPECT_DOUBLE_EQ(out.keypoints_2d[kRightHand].confidence, 0.99);
  // The other arm and every other joint as they were.
  EXPECT_EQ(out.keypoints_2d[kLeftWrist].px, Eigen::Vector2d(700, 400));
  EXPECT_EQ(out.keypoints_2d[kLeftHand].px, observation.keypoints_2d[kLeftHand].px);
  EXPECT_EQ(out.keypoints_2d[kHead].px, observation.keypoints_2d[kHead].px);
}

TEST(WithWristsFromHands, AHandNotSeenFarOffOrUnsureChangesNothing) {
  Observation observation = BodyWithWrists({300, 400}, {700, 400});
  observation.hands.right = HandAt({340, 410});
  observation.hands.right->tracked = false;           // Looked for, not found.
  observation.hands.left = HandAt({700, 560});         // 1.6 hand lengths from the left wrist.
  Observation out = WithWristsFromHands(observation, 0.5, 1.0);
  EXPECT_EQ(out.keypoints_2d[kRightWrist].px, Eigen::Vector2d(300, 400));
  EXPECT_EQ(out.keypoints_2d[kLeftWrist].px, Eigen::Vector2d(700, 400));
  observation.hands.left = HandAt({700, 420}, /*score=*/0.3);
  out = WithWristsFromHands(observation, 0.5, 1.0);
  EXPECT_EQ(out.keypoints_2d[kLeftWrist].px, Eigen::Vector2d(700, 400));
}

TEST(WithWristsFromHands, OneHandFoundAsBothIsTheNearerArms) {
  // The left arm out of view: both regions landed on the right hand.
  Observation observation = BodyWithWrists({300, 400}, {380, 480});
  observation.hands.right = HandAt({340, 410});
  observation.hands.left = HandAt({345, 412});
  const Observation out = WithWristsFromHands(observation, 0.5, 1.0);
  EXPECT_EQ(out.keypoints_2d[kRightWrist].px, Eigen::Vector2d(340, 410));
  EXPECT_EQ(out.keypoints_2d[kLeftWrist].px, Eigen::Vector2d(380, 480));
}

}  // namespace
}  // namespace vnect::fitting
