#include "vnect/regressor/blazepose/region_of_interest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "vnect/regressor/blazepose/mediapipe_reference.h"

namespace vnect::blazepose {
namespace {

TEST(RoiFromAlignmentPoints, UprightBodyGivesAnUnrotatedSquare) {
  // Hip centre at (100, 200) px, circle point 80 px above it, in a 400 × 300 image.
  const NormalizedRect roi =
      RoiFromAlignmentPoints({100.0f / 400, 200.0f / 300}, {100.0f / 400, 120.0f / 300}, 400, 300,
                             1.25f);
  EXPECT_FLOAT_EQ(roi.x_center * 400, 100.0f);
  EXPECT_FLOAT_EQ(roi.y_center * 300, 200.0f);
  EXPECT_NEAR(roi.width * 400, 2 * 80 * 1.25f, 1e-3);   // Square in pixels.
  EXPECT_NEAR(roi.height * 300, 2 * 80 * 1.25f, 1e-3);
  EXPECT_NEAR(roi.rotation, 0.0f, 1e-6);
}

TEST(RoiFromAlignmentPoints, BodyLyingToTheRightIsRotatedPlusNinetyDegrees) {
  const NormalizedRect roi = RoiFromAlignmentPoints({0.5f, 0.5f}, {0.75f, 0.5f}, 100, 100, 1.0f);
  EXPECT_NEAR(roi.rotation, std::numbers::pi / 2, 1e-6);
  const NormalizedRect down = RoiFromAlignmentPoints({0.5f, 0.5f}, {0.5f, 0.75f}, 100, 100, 1.0f);
  EXPECT_NEAR(std::abs(down.rotation), std::numbers::pi, 1e-6);  // Upside down.
}

TEST(NormalizeRadians, WrapsIntoMinusPiToPi) {
  EXPECT_NEAR(NormalizeRadians(3 * std::numbers::pi_v<float> / 2), -std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(NormalizeRadians(-3 * std::numbers::pi_v<float> / 2), std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(NormalizeRadians(0.25f), 0.25f, 1e-7);
}

// MediaPipe's recorded detection keypoints give MediaPipe's recorded region, on every photo.
TEST(RoiFromAlignmentPoints, ReproducesMediaPipesRegionsFromItsDetections) {
  int checked = 0;
  for (int complexity = 0; complexity < 3; ++complexity) {
    const std::string dir =
        testing::ReferenceDir() + "/static/complexity_" + std::to_string(complexity);
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const testing::ReferenceFrame ref = testing::ReadReference(entry.path().string());
      if (!ref.detection) continue;
      ASSERT_TRUE(ref.roi_from_detection.has_value());
      const NormalizedRect ours =
          RoiFromAlignmentPoints(ref.detection->keypoints[0], ref.detection->keypoints[1],
                                 ref.width, ref.height, 1.25f);
      const NormalizedRect& theirs = *ref.roi_from_detection;
      EXPECT_NEAR(ours.x_center, theirs.x_center, 1e-6) << ref.image;
      EXPECT_NEAR(ours.y_center, theirs.y_center, 1e-6) << ref.image;
      EXPECT_NEAR(ours.width, theirs.width, 1e-5) << ref.image;
      EXPECT_NEAR(ours.height, theirs.height, 1e-5) << ref.image;
      EXPECT_NEAR(ours.rotation, theirs.rotation, 1e-5) << ref.image;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15);  // 5 detected photos × 3 models.
}

}  // namespace
}  // namespace vnect::blazepose
