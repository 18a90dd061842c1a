#include "vnect/regressor/blazepose/search_regions.h"

#include <gtest/gtest.h>

namespace vnect::blazepose {
namespace {

TEST(SearchRegions, AWideImageIsSearchedWholeThenInOverlappingSquares) {
  const std::vector<RotatedRect> regions = SearchRegions(1280, 720);
  // (1280 − 720) / 360 = 1.56 half-sides: 3 squares, 280 px apart.
  ASSERT_EQ(regions.size(), 4u);
  EXPECT_FLOAT_EQ(regions[0].width, 1280);
  EXPECT_FLOAT_EQ(regions[0].height, 720);
  const float centers[] = {360, 640, 920};
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(regions[i + 1].center_x, centers[i]);
    EXPECT_FLOAT_EQ(regions[i + 1].center_y, 360);
    EXPECT_FLOAT_EQ(regions[i + 1].width, 720);
    EXPECT_FLOAT_EQ(regions[i + 1].height, 720);
  }
}

TEST(SearchRegions, ATallImageIsSearchedDownItsLength) {
  const std::vector<RotatedRect> regions = SearchRegions(400, 900);
  ASSERT_EQ(regions.size(), 5u);  // (900 − 400) / 200 = 2.5 → 4 squares.
  EXPECT_FLOAT_EQ(regions[1].center_y, 200);
  EXPECT_FLOAT_EQ(regions.back().center_y, 700);
  EXPECT_FLOAT_EQ(regions.back().center_x, 200);
}

TEST(SearchRegions, ASquareImageIsSearchedWholeOnly) {
  EXPECT_EQ(SearchRegions(500, 500).size(), 1u);
}

TEST(SearchRegions, DetectionsInASquareMapBackToTheImage) {
  const RotatedRect square{920, 360, 720, 720, 0};  // Columns 560–1280.
  PoseDetection in_square;
  in_square.x_min = 0.5f;
  in_square.y_min = 0.25f;
  in_square.width = 0.1f;
  in_square.height = 0.2f;
  in_square.keypoints[0] = Point2f{0.5f, 0.5f};
  const PoseDetection in_image = DetectionInImage(in_square, square, 1280, 720);
  EXPECT_FLOAT_EQ(in_image.x_min, (560 + 360) / 1280.0f);
  EXPECT_FLOAT_EQ(in_image.y_min, 0.25f);
  EXPECT_FLOAT_EQ(in_image.width, 72 / 1280.0f);
  EXPECT_FLOAT_EQ(in_image.height, 0.2f);
  EXPECT_FLOAT_EQ(in_image.keypoints[0].x, 920 / 1280.0f);
  EXPECT_FLOAT_EQ(in_image.keypoints[0].y, 0.5f);
}

}  // namespace
}  // namespace vnect::blazepose
