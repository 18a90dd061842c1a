#include "vnect/tracking/box_tracker.h"

#include <gtest/gtest.h>

namespace vnect::tracking {
namespace {

// Keypoints spanning x in [100, 200], y in [50, 350]; most of them at x = 100 so that the
// centroid (x = 100 + 420 / 21 = 120) differs from the rectangle's centre (x = 150).
Keypoints2D AsymmetricPose(double dx = 0.0) {
  Keypoints2D k{};
  for (int j = 0; j < kNumJoints; ++j) {
    k[j].px = {100.0 + dx, 50.0 + 300.0 * j / (kNumJoints - 1)};
    k[j].confidence = 0.9;
  }
  for (int j : {1, 5, 9, 13}) k[j].px.x() = 200.0 + dx;  // 4 × 100 px right of the rest...
  k[2].px.x() = 120.0 + dx;                              // ...and one 20 px right.
  return k;
}

double Centroid(const Keypoints2D& k) {
  double s = 0;
  for (const auto& p : k) s += p.px.x();
  return s / k.size();
}

TEST(BoxAroundKeypoints, MarginsAndHorizontalShiftToCentroid) {
  const Keypoints2D k = AsymmetricPose();
  const BoundingBox box = *BoxAroundKeypoints(k, BoxTrackerOptions{});
  // Width 100 grown by 0.4 → 140, centred on the centroid; height 300 grown by 0.2 → 360.
  EXPECT_NEAR(box.width(), 140.0, 1e-9);
  EXPECT_NEAR(box.height(), 360.0, 1e-9);
  EXPECT_NEAR(0.5 * (box.x_min + box.x_max), Centroid(k), 1e-9);
  EXPECT_NEAR(box.y_min, 50.0 - 30.0, 1e-9);
  EXPECT_NEAR(box.y_max, 350.0 + 30.0, 1e-9);
}

TEST(BoxAroundKeypoints, IgnoresUnconfidentKeypoints) {
  Keypoints2D k = AsymmetricPose();
  k[0].px = {5000, -5000};
  k[0].confidence = 0.05;  // Below min_confidence 0.1: not part of the box.
  const BoundingBox box = *BoxAroundKeypoints(k, BoxTrackerOptions{});
  EXPECT_LT(box.x_max, 300.0);
  EXPECT_GT(box.y_min, 0.0);
}

TEST(BoxTracker, MomentumAveragesCornersWithThePreviousBox) {
  BoxTracker tracker(BoxTrackerOptions{});
  ASSERT_TRUE(tracker.Update(AsymmetricPose()));
  const BoundingBox first = *tracker.box();
  ASSERT_TRUE(tracker.Update(AsymmetricPose(40.0)));
  // The fresh box moved 40 px right; with momentum 0.75 the tracked box moves a quarter of that.
  EXPECT_NEAR(tracker.box()->x_min - first.x_min, 10.0, 1e-9);
  EXPECT_NEAR(tracker.box()->x_max - first.x_max, 10.0, 1e-9);
  EXPECT_NEAR(tracker.box()->y_min, first.y_min, 1e-9);
  // Repeating the same keypoints converges geometrically to their box.
  for (int i = 0; i < 60; ++i) tracker.Update(AsymmetricPose(40.0));
  const BoundingBox target = *BoxAroundKeypoints(AsymmetricPose(40.0), BoxTrackerOptions{});
  EXPECT_NEAR(tracker.box()->x_min, target.x_min, 1e-6);
  EXPECT_NEAR(tracker.box()->x_max, target.x_max, 1e-6);
}

TEST(BoxTracker, SearchesTheFirstFramesThenTracks) {
  BoxTrackerOptions options;
  options.search_frames = 3;
  BoxTracker tracker(options);
  EXPECT_TRUE(tracker.searching());
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(tracker.Update(AsymmetricPose()));
    EXPECT_TRUE(tracker.searching()) << "frame " << i;
  }
  ASSERT_TRUE(tracker.Update(AsymmetricPose()));
  EXPECT_FALSE(tracker.searching());
}

TEST(BoxTracker, LossRestartsTheSearch) {
  BoxTrackerOptions options;
  options.search_frames = 1;
  BoxTracker tracker(options);
  ASSERT_TRUE(tracker.Update(AsymmetricPose()));
  ASSERT_FALSE(tracker.searching());
  Keypoints2D lost = AsymmetricPose();
  for (int j = 0; j < kNumJoints; ++j) lost[j].confidence = j < 3 ? 0.9 : 0.0;  // 3 < 4.
  EXPECT_FALSE(tracker.Update(lost));
  EXPECT_TRUE(tracker.searching());
  EXPECT_FALSE(tracker.box().has_value());
  // After the loss the first box is taken as is (no momentum towards the forgotten one).
  ASSERT_TRUE(tracker.Update(AsymmetricPose(500.0)));
  EXPECT_NEAR(tracker.box()->x_min,
              BoxAroundKeypoints(AsymmetricPose(500.0), options)->x_min, 1e-9);
}

TEST(RegionAround, GrowsTheShorterSideAboutTheCentre) {
  const BoundingBox tall{60, 20, 200, 380};  // 140 × 360.
  const BoundingBox square = RegionAround(tall, 1.0);
  EXPECT_NEAR(square.width(), 360.0, 1e-9);
  EXPECT_NEAR(square.height(), 360.0, 1e-9);
  EXPECT_NEAR(square.x_min + square.x_max, 260.0, 1e-9);
  const BoundingBox wide = RegionAround(BoundingBox{0, 0, 400, 100}, 2.0);
  EXPECT_NEAR(wide.width(), 400.0, 1e-9);
  EXPECT_NEAR(wide.height(), 200.0, 1e-9);
  EXPECT_NEAR(wide.y_min, -50.0, 1e-9);
}

TEST(BoxTrackerOptions, RejectsOutOfRangeValues) {
  EXPECT_TRUE(BoxTrackerOptions{}.Validate().ok());
  BoxTrackerOptions bad;
  bad.momentum = 1.0;
  EXPECT_EQ(bad.Validate().code(), StatusCode::kInvalidArgument);
  bad = {};
  bad.search_frames = 0;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.vertical_margin = -0.1;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.min_keypoints = 1;
  EXPECT_FALSE(bad.Validate().ok());
}

}  // namespace
}  // namespace vnect::tracking
