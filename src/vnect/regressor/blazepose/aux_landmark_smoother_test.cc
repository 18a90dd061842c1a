#include "vnect/regressor/blazepose/aux_landmark_smoother.h"

#include <gtest/gtest.h>

namespace vnect::blazepose {
namespace {

TEST(AuxLandmarkSmoother, FollowsMediaPipesOneEuroIncludingTheZeroTimestamp) {
  AuxLandmarkSmoother smoother;
  const std::array<Point2f, 2> rest = {Point2f{100, 100}, Point2f{100, 0}};
  // Timestamp 0 is skipped without state (MediaPipe: "last_time_ >= new_timestamp").
  EXPECT_FLOAT_EQ(smoother.Apply({Point2f{50, 50}, Point2f{50, 0}}, 0)[0].x, 50.0f);
  // The first real sample passes through.
  EXPECT_FLOAT_EQ(smoother.Apply(rest, 200'000)[0].x, 100.0f);
  // Then a 10 px step at 5 Hz with object scale 2·|(0, −100) − (10, 0)| = 201.0 px: speed
  // 10/201·5 = 0.2488 sizes/s, its low-pass (1 Hz cutoff) 0.13852, cutoff 0.01 + 10·0.13852 Hz,
  // alpha 0.63680 (computed independently from one_euro_filter.cc's formulas).
  const auto out = smoother.Apply({Point2f{110, 100}, Point2f{100, 0}}, 400'000);
  EXPECT_NEAR(out[0].x, 106.368021f, 1e-4);
  EXPECT_FLOAT_EQ(out[0].y, 100.0f);  // No motion, no change.
  EXPECT_FLOAT_EQ(out[1].x, 100.0f);
}

TEST(AuxLandmarkSmoother, RepeatedTimestampAndResetPassValuesThrough) {
  AuxLandmarkSmoother smoother;
  smoother.Apply({Point2f{100, 100}, Point2f{100, 0}}, 1000);
  EXPECT_FLOAT_EQ(smoother.Apply({Point2f{150, 100}, Point2f{100, 0}}, 1000)[0].x, 150.0f);
  smoother.Reset();
  EXPECT_FLOAT_EQ(smoother.Apply({Point2f{170, 100}, Point2f{100, 0}}, 2000)[0].x, 170.0f);
}

}  // namespace
}  // namespace vnect::blazepose
