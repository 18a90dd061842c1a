#include "vnect/filter/joints_filter.h"

#include <gtest/gtest.h>

namespace vnect {
namespace {

TEST(Keypoints2DFilter, MissingKeypointHoldsItsLastPosition) {
  Keypoints2DFilter filter({.min_cutoff_hz = 1.7, .beta = 0.3});
  Keypoints2D k{};
  for (int j = 0; j < kNumJoints; ++j) k[j] = {{100.0 + j, 200.0}, 1.0};
  filter.Filter(k, 0);
  Keypoints2D moved = k;
  for (auto& kp : moved) kp.px += Eigen::Vector2d(50.0, -20.0);
  moved[kLeftWrist].confidence = 0.0;
  const Keypoints2D out = filter.Filter(moved, 33'333);
  EXPECT_EQ(out[kLeftWrist].px, k[kLeftWrist].px);
  EXPECT_EQ(out[kLeftWrist].confidence, 0.0);
  EXPECT_GT(out[kRightWrist].px.x(), k[kRightWrist].px.x());
  EXPECT_LT(out[kRightWrist].px.x(), moved[kRightWrist].px.x());
}

TEST(Joints3DFilter, FiltersEachCoordinateIndependently) {
  const OneEuroOptions options{.min_cutoff_hz = 0.8, .beta = 0.4};
  Joints3DFilter filter(options);
  OneEuroFilter reference(options);
  Joints3D p{};
  for (int step = 0; step < 5; ++step) {
    for (int j = 0; j < kNumJoints; ++j) p[j] = Eigen::Vector3d(j, 10.0 * step, -j * step);
    const Joints3D out = filter.Filter(p, step * 33'333);
    EXPECT_DOUBLE_EQ(out[0].y(), reference.Filter(10.0 * step, step * 33'333));
    EXPECT_DOUBLE_EQ(out[7].x(), 7.0);  // A constant coordinate stays constant.
  }
}

}  // namespace
}  // namespace vnect
