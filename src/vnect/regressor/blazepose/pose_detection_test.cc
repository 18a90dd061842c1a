#include "vnect/regressor/blazepose/pose_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vnect::blazepose {
namespace {

PoseDetection Box(float x, float y, float w, float h, float score, float kp_x = 0.0f) {
  PoseDetection d;
  d.x_min = x;
  d.y_min = y;
  d.width = w;
  d.height = h;
  d.score = score;
  for (auto& kp : d.keypoints) kp = {kp_x, kp_x};
  return d;
}

TEST(DecodeDetections, OffsetsAreInInputPixelsRelativeToTheAnchor) {
  const std::vector<Anchor> anchors = {{0.25f, 0.75f, 1.0f, 1.0f}, {0.5f, 0.5f, 1.0f, 1.0f}};
  std::vector<float> boxes(24, 0.0f);
  // Anchor 0: centre moved by (22.4, −11.2) px of 224, box 44.8 × 22.4 px, keypoint 0 at +(0, 0).
  boxes[0] = 22.4f;
  boxes[1] = -11.2f;
  boxes[2] = 44.8f;
  boxes[3] = 22.4f;
  boxes[4] = 11.2f;
  boxes[5] = 0.0f;
  const std::vector<float> scores = {2.0f, -3.0f};  // Anchor 1 scores sigmoid(−3) < 0.5.
  const auto detections = DecodeDetections(boxes, scores, anchors, DetectionDecodingOptions{});
  ASSERT_EQ(detections.size(), 1u);
  const PoseDetection& d = detections[0];
  EXPECT_FLOAT_EQ(d.score, 1.0f / (1.0f + std::exp(-2.0f)));
  EXPECT_NEAR(d.x_min, 0.35f - 0.1f, 1e-6);
  EXPECT_NEAR(d.y_min, 0.70f - 0.05f, 1e-6);
  EXPECT_NEAR(d.width, 0.2f, 1e-6);
  EXPECT_NEAR(d.height, 0.1f, 1e-6);
  EXPECT_NEAR(d.keypoints[0].x, 0.30f, 1e-6);
  EXPECT_NEAR(d.keypoints[0].y, 0.75f, 1e-6);
  EXPECT_NEAR(d.keypoints[1].x, 0.25f, 1e-6);  // Zero offset: the anchor centre.
}

TEST(DecodeDetections, ClipsLogitsBeforeTheSigmoid) {
  const std::vector<Anchor> anchors = {{0.5f, 0.5f, 1.0f, 1.0f}};
  const std::vector<float> boxes(12, 0.0f);
  DetectionDecodingOptions options;
  options.score_clipping = 1.0f;
  options.min_score = 0.1f;
  const auto detections = DecodeDetections(boxes, std::vector<float>{50.0f}, anchors, options);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_FLOAT_EQ(detections[0].score, 1.0f / (1.0f + std::exp(-1.0f)));
}

TEST(BoxIou, OverlapOfShiftedSquares) {
  EXPECT_FLOAT_EQ(BoxIou(Box(0, 0, 2, 2, 1), Box(1, 0, 2, 2, 1)), 2.0f / 6.0f);
  EXPECT_FLOAT_EQ(BoxIou(Box(0, 0, 1, 1, 1), Box(2, 2, 1, 1, 1)), 0.0f);
  EXPECT_FLOAT_EQ(BoxIou(Box(0, 0, 1, 1, 1), Box(0, 0, 1, 1, 1)), 1.0f);
}

TEST(WeightedNonMaxSuppression, MergesOverlapsByScoreAndKeepsTheBestScore) {
  std::vector<PoseDetection> in = {Box(0.1f, 0, 1, 1, 0.6f, 0.4f), Box(5, 5, 1, 1, 0.7f, 9.0f),
                                   Box(0, 0, 1, 1, 0.9f, 0.1f)};
  const auto out = WeightedNonMaxSuppression(in, 0.3f);
  ASSERT_EQ(out.size(), 2u);
  // Best first: the 0.9 box merged with the 0.6 box (IoU 0.9 / 1.1 > 0.3), weights 0.9 : 0.6.
  EXPECT_FLOAT_EQ(out[0].score, 0.9f);
  EXPECT_NEAR(out[0].x_min, (0.0f * 0.9f + 0.1f * 0.6f) / 1.5f, 1e-6);
  EXPECT_NEAR(out[0].width, 1.0f, 1e-6);
  EXPECT_NEAR(out[0].keypoints[2].x, (0.1f * 0.9f + 0.4f * 0.6f) / 1.5f, 1e-6);
  // The disjoint box is untouched.
  EXPECT_FLOAT_EQ(out[1].score, 0.7f);
  EXPECT_FLOAT_EQ(out[1].x_min, 5.0f);
  EXPECT_FLOAT_EQ(out[1].keypoints[0].y, 9.0f);
}

TEST(WeightedNonMaxSuppression, BelowThresholdOverlapStaysSeparate) {
  const auto out = WeightedNonMaxSuppression({Box(0, 0, 2, 2, 0.9f), Box(1, 0, 2, 2, 0.8f)}, 0.4f);
  EXPECT_EQ(out.size(), 2u);  // IoU 1/3 ≤ 0.4.
}

TEST(RemoveDetectionLetterbox, MapsThePaddedSquareBackToTheImage) {
  // A 368 × 538 photo letterboxed into a square: (1 − 368/538)/2 of padding left and right.
  const float pad = (1.0f - 368.0f / 538.0f) / 2.0f;
  PoseDetection d = Box(pad, 0.25f, 0.5f * (1 - 2 * pad), 0.5f, 0.9f, 0.5f);
  d.keypoints[1] = {pad, 1.0f};
  const PoseDetection out = RemoveDetectionLetterbox(d, {pad, 0.0f, pad, 0.0f});
  EXPECT_NEAR(out.x_min, 0.0f, 1e-6);
  EXPECT_NEAR(out.width, 0.5f, 1e-6);
  EXPECT_NEAR(out.y_min, 0.25f, 1e-6);
  EXPECT_NEAR(out.keypoints[0].x, 0.5f, 1e-6);  // The centre stays the centre.
  EXPECT_NEAR(out.keypoints[1].x, 0.0f, 1e-6);  // The letterbox edge is the image edge.
  EXPECT_NEAR(out.keypoints[1].y, 1.0f, 1e-6);
}

}  // namespace
}  // namespace vnect::blazepose
