#include "vnect/regressor/blazepose/ssd_anchors.h"

#include <gtest/gtest.h>

namespace vnect::blazepose {
namespace {

TEST(SsdAnchors, BlazePoseDetectorGridHas2254AnchorsInOutputOrder) {
  const std::vector<Anchor> anchors = GenerateSsdAnchors(SsdAnchorOptions{});
  ASSERT_EQ(anchors.size(), 2254u);  // The detector's output count: 28²·2 + 14²·2 + 7²·6.
  // Stride 8: 28 × 28 cells, two anchors each, row-major.
  EXPECT_FLOAT_EQ(anchors[0].x_center, 0.5f / 28);
  EXPECT_FLOAT_EQ(anchors[0].y_center, 0.5f / 28);
  EXPECT_FLOAT_EQ(anchors[1].x_center, 0.5f / 28);
  EXPECT_FLOAT_EQ(anchors[2].x_center, 1.5f / 28);
  EXPECT_FLOAT_EQ(anchors[2 * 28].y_center, 1.5f / 28);
  // Stride 16 starts at 1568.
  EXPECT_FLOAT_EQ(anchors[1568].x_center, 0.5f / 14);
  EXPECT_FLOAT_EQ(anchors[1567].x_center, 27.5f / 28);
  // The three stride-32 layers share one 7 × 7 grid with six anchors per cell.
  EXPECT_FLOAT_EQ(anchors[1960].x_center, 0.5f / 7);
  EXPECT_FLOAT_EQ(anchors[1965].x_center, 0.5f / 7);
  EXPECT_FLOAT_EQ(anchors[1966].x_center, 1.5f / 7);
  EXPECT_FLOAT_EQ(anchors[2253].x_center, 6.5f / 7);
  EXPECT_FLOAT_EQ(anchors[2253].y_center, 6.5f / 7);
  for (const Anchor& a : anchors) {
    EXPECT_EQ(a.width, 1.0f);  // Fixed anchor size.
    EXPECT_EQ(a.height, 1.0f);
  }
}

}  // namespace
}  // namespace vnect::blazepose
