#include "vnect/eval/mocap_floor.h"

#include <gtest/gtest.h>

namespace vnect {
namespace {

// A clip of `frames` frames at 100 Hz whose joints all sit at the origin except the toes.
MocapClip StillClip(int frames) {
  MocapClip clip;
  clip.path = "test";
  clip.frame_time_s = 0.01;
  Joints3D zero;
  zero.fill(Eigen::Vector3d::Zero());
  clip.frames_mm.assign(frames, zero);
  return clip;
}

// Planted toes on a floor at 40 mm, a foot on a step at 240 mm and a toe swinging low through the
// air (fast): the floor is where the planted toes stand, not the lowest point nor the step.
TEST(MocapFloorHeightMm, IsWherePlantedToesStand) {
  MocapClip clip = StillClip(100);
  for (int t = 0; t < 100; ++t) {
    // The right toe: planted on the floor for 60 frames (heel lifting: up to 15 mm higher), then
    // on a step.
    clip.frames_mm[t][kRightToe] = {0, t < 60 ? 40.0 + 0.25 * t : 240.0, 0};
    // The left toe swings 10 mm above the origin at 5 m/s: never planted.
    clip.frames_mm[t][kLeftToe] = {50.0 * t, 10.0, 0};
  }
  const auto floor = MocapFloorHeightMm(clip);
  ASSERT_TRUE(floor.ok()) << floor.status().ToString();
  // The 10th percentile (index 9) of the 98 planted samples' heights: frames 0–58 on the floor
  // (40 to 54.5 mm), 60–98 on the step (the jump between is fast; the last frame has no next).
  EXPECT_NEAR(*floor, 40.0 + 0.25 * 9, 1e-9);
}

TEST(MocapFloorHeightMm, FailsWithoutAPlantedToe) {
  MocapClip clip = StillClip(10);
  for (int t = 0; t < 10; ++t) {
    clip.frames_mm[t][kRightToe] = {10.0 * t, 0, 0};  // 1 m/s.
    clip.frames_mm[t][kLeftToe] = {0, 0, 10.0 * t};
  }
  EXPECT_FALSE(MocapFloorHeightMm(clip).ok());
  MocapFloorOptions bad;
  bad.quantile = 1.0;
  EXPECT_FALSE(MocapFloorHeightMm(StillClip(10), bad).ok());
}

}  // namespace
}  // namespace vnect
