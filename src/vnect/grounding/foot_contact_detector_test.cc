#include "vnect/grounding/foot_contact_detector.h"

#include <vector>

#include <gtest/gtest.h>

namespace vnect {
namespace {

constexpr int64_t kFrameUs = 33'333;

TEST(FootContactDetector, PlantedFootIsInContactAndLiftedFootIsReleasedAtOnce) {
  FootContactDetector detector({});
  const GroundPlane floor{-Eigen::Vector3d::UnitY(), 1000.0};  // y = 1000 is the floor.
  Joints3D pose;
  for (auto& p : pose) p = Eigen::Vector3d(0, 0, 4000);
  std::vector<bool> right_toe;
  // 20 frames planted, then the right foot rises at 1.5 m/s.
  for (int frame = 0; frame < 30; ++frame) {
    const double lift_mm = frame < 20 ? 0.0 : (frame - 19) * 50.0;
    pose[kRightToe] = Eigen::Vector3d(0, 1000 - lift_mm, 4000);
    pose[kRightAnkle] = Eigen::Vector3d(0, 950 - lift_mm, 3900);
    pose[kLeftToe] = Eigen::Vector3d(300, 1000, 4000);
    pose[kLeftAnkle] = Eigen::Vector3d(300, 800, 3900);  // 200 mm up: never planted.
    detector.UpdateSpeeds(pose, frame * kFrameUs);
    right_toe.push_back(detector.Classify(pose, floor)[1]);
    EXPECT_FALSE(detector.contacts()[2]) << frame;
  }
  // No speed before 2 windows of frames; then on_frames of them meeting the conditions.
  const FootContactOptions options;
  const int first_contact = 2 * options.speed_window - 1 + options.on_frames - 1;
  for (int frame = 0; frame < first_contact; ++frame) EXPECT_FALSE(right_toe[frame]) << frame;
  for (int frame = first_contact; frame < 20; ++frame) EXPECT_TRUE(right_toe[frame]) << frame;
  // Released once the toe is 7 cm up (its off-height), at the latest.
  for (int frame = 22; frame < 30; ++frame) EXPECT_FALSE(right_toe[frame]) << frame;
}

// Runs a toe through `heights_mm` (above the floor), one per frame, sliding sideways by
// `slide_mm` a frame; returns the last contact.
bool LastToeContact(const std::vector<double>& heights_mm, double slide_mm = 0.0) {
  FootContactDetector detector({});
  const GroundPlane floor{-Eigen::Vector3d::UnitY(), 1000.0};
  Joints3D pose;
  for (auto& p : pose) p = Eigen::Vector3d(0, 0, 4000);
  for (size_t frame = 0; frame < heights_mm.size(); ++frame) {
    pose[kLeftToe] = Eigen::Vector3d(slide_mm * frame, 1000 - heights_mm[frame], 4000);
    detector.UpdateSpeeds(pose, static_cast<int64_t>(frame) * kFrameUs);
    detector.Classify(pose, floor);
  }
  return detector.contacts()[3];
}

TEST(FootContactDetector, HysteresisHoldsThroughNoiseButNotThroughMotion) {
  const FootContactOptions options;
  // Planted just under on_height_mm, then 40 mm of frame-to-frame jitter across it (heights below
  // off_height_mm): the windowed speed sees no motion and the contact holds.
  std::vector<double> jitter(10, options.toe_on_height_mm - 5.0);
  for (int i = 0; i < 30; ++i) jitter.push_back(options.toe_on_height_mm + (i % 2 ? 20.0 : -20.0));
  EXPECT_TRUE(LastToeContact(jitter));
  // A foot sliding sideways at 1.5 m/s is no contact, however low.
  EXPECT_FALSE(LastToeContact(std::vector<double>(40, 0.0), 50.0));
  EXPECT_TRUE(LastToeContact(std::vector<double>(40, 0.0), 3.0));
}

TEST(FootContactDetector, OptionsAreValidated) {
  FootContactOptions bad;
  bad.toe_on_height_mm = 90.0;  // Above toe_off_height_mm.
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.on_frames = 0;
  EXPECT_FALSE(bad.Validate().ok());
  EXPECT_TRUE(FootContactOptions().Validate().ok());
}

}  // namespace
}  // namespace vnect
