#include "vnect/regressor/blazepose/landmark_decoding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace vnect::blazepose {
namespace {

TEST(DecodeLandmarks, NormalisesByTheCropAndAppliesSigmoids) {
  std::vector<float> raw(kNumModelLandmarks * 5, 0.0f);
  raw[5 * 2 + 0] = 128.0f;
  raw[5 * 2 + 1] = 64.0f;
  raw[5 * 2 + 2] = -25.6f;
  raw[5 * 2 + 3] = 2.0f;
  raw[5 * 2 + 4] = -1.0f;
  const auto landmarks = DecodeLandmarks(raw, 256);
  ASSERT_EQ(landmarks.size(), 39u);
  EXPECT_FLOAT_EQ(landmarks[2].x, 0.5f);
  EXPECT_FLOAT_EQ(landmarks[2].y, 0.25f);
  EXPECT_FLOAT_EQ(landmarks[2].z, -0.1f);
  EXPECT_FLOAT_EQ(landmarks[2].visibility, 1.0f / (1.0f + std::exp(-2.0f)));
  EXPECT_FLOAT_EQ(landmarks[2].presence, 1.0f / (1.0f + std::exp(1.0f)));
  EXPECT_FLOAT_EQ(landmarks[0].visibility, 0.5f);
}

// A 64 × 64 heatmap of 2 channels with logits −20 (sigmoid ≈ 0) except where set.
struct Heatmap {
  std::vector<float> logits = std::vector<float>(64 * 64 * 2, -20.0f);
  void Set(int row, int col, int channel, float logit) { logits[(row * 64 + col) * 2 + channel] = logit; }
};

TEST(RefineLandmarksFromHeatmap, MovesToTheWeightedCellIndexInsideTheKernel) {
  Heatmap hm;
  // Channel 0: two equal peaks at columns 10 and 12 of row 20 → mean column 11 (no +0.5).
  hm.Set(20, 10, 0, 5.0f);
  hm.Set(20, 12, 0, 5.0f);
  // A stronger peak outside the 7 × 7 window around the landmark is ignored.
  hm.Set(20, 30, 0, 10.0f);
  std::vector<Landmark> landmarks(2);
  landmarks[0] = {11.7f / 64, 21.2f / 64, 0, 1, 1};  // Falls in cell (row 21, col 11).
  landmarks[1] = {0.5f, 0.5f, 0, 1, 1};              // Channel 1 is flat: not confident.
  RefineLandmarksFromHeatmap(hm.logits, 64, 64, 7, 0.5f, &landmarks);
  EXPECT_NEAR(landmarks[0].x, 11.0f / 64, 1e-6);
  EXPECT_NEAR(landmarks[0].y, 20.0f / 64, 1e-6);
  EXPECT_FLOAT_EQ(landmarks[1].x, 0.5f);
  EXPECT_FLOAT_EQ(landmarks[1].y, 0.5f);
}

TEST(RefineLandmarksFromHeatmap, LeavesLandmarksLeftOfOrAboveTheCropAlone) {
  Heatmap hm;
  hm.Set(0, 0, 0, 5.0f);
  std::vector<Landmark> landmarks(2);
  landmarks[0] = {-0.02f, 0.01f, 0, 1, 1};  // Column −1.28 → truncates to −1: outside.
  landmarks[1] = {0.01f, -0.5f, 0, 1, 1};
  RefineLandmarksFromHeatmap(hm.logits, 64, 64, 7, 0.5f, &landmarks);
  EXPECT_FLOAT_EQ(landmarks[0].x, -0.02f);
  EXPECT_FLOAT_EQ(landmarks[1].y, -0.5f);
  // Not-a-number and absurd values pass through untouched (no undefined int conversion).
  landmarks[0] = {NAN, 0.5f, 0, 1, 1};
  landmarks[1] = {1e30f, 0.5f, 0, 1, 1};
  RefineLandmarksFromHeatmap(hm.logits, 64, 64, 7, 0.5f, &landmarks);
  EXPECT_TRUE(std::isnan(landmarks[0].x));
  EXPECT_FLOAT_EQ(landmarks[1].x, 1e30f);
}

TEST(ProjectLandmarksToImage, RotatesAndScalesAboutTheRegionCentre) {
  // A region of 0.5 × 0.5 (normalised) at (0.4, 0.6), turned 90°.
  const NormalizedRect roi{0.4f, 0.6f, 0.5f, 0.5f, std::numbers::pi_v<float> / 2};
  std::vector<Landmark> landmarks = {{0.5f, 0.0f, 0.2f, 1, 1}, {1.0f, 0.5f, 0, 1, 1}};
  ProjectLandmarksToImage(roi, &landmarks);
  // The crop's top centre (up) goes to +x in the image; the crop's right to +y.
  EXPECT_NEAR(landmarks[0].x, 0.4f + 0.25f, 1e-6);
  EXPECT_NEAR(landmarks[0].y, 0.6f, 1e-6);
  EXPECT_NEAR(landmarks[0].z, 0.1f, 1e-6);
  EXPECT_NEAR(landmarks[1].x, 0.4f, 1e-6);
  EXPECT_NEAR(landmarks[1].y, 0.6f + 0.25f, 1e-6);
}

TEST(DecodeWorldLandmarks, RotatesXYByTheRegionAndCopiesVisibility) {
  const NormalizedRect roi{0.5f, 0.5f, 1, 1, std::numbers::pi_v<float> / 2};
  std::vector<float> raw = {1.0f, 0.0f, 0.3f, 0.0f, -1.0f, 0.0f};
  const std::vector<Landmark> image = {{0, 0, 0, 0.9f, 0.8f}, {0, 0, 0, 0.1f, 0.2f}};
  const auto world = DecodeWorldLandmarks(raw, roi, image);
  EXPECT_NEAR(world[0].x, 0.0f, 1e-6);
  EXPECT_NEAR(world[0].y, 1.0f, 1e-6);
  EXPECT_FLOAT_EQ(world[0].z, 0.3f);
  EXPECT_NEAR(world[1].x, 1.0f, 1e-6);  // Crop "up" (−y) is image +x at 90°.
  EXPECT_NEAR(world[1].y, 0.0f, 1e-6);
  EXPECT_FLOAT_EQ(world[1].visibility, 0.1f);
  EXPECT_FLOAT_EQ(world[1].presence, 0.2f);
}

TEST(RemoveLandmarkLetterbox, UndoesSidePadding) {
  std::vector<Landmark> landmarks = {{0.25f, 0.5f, 0.1f, 1, 1}};
  RemoveLandmarkLetterbox({0.25f, 0.0f, 0.25f, 0.0f}, &landmarks);
  EXPECT_FLOAT_EQ(landmarks[0].x, 0.0f);
  EXPECT_FLOAT_EQ(landmarks[0].y, 0.5f);
  EXPECT_FLOAT_EQ(landmarks[0].z, 0.2f);
}

}  // namespace
}  // namespace vnect::blazepose
