#include "vnect/fitting/height_from_floor.h"

#include <random>

#include <gtest/gtest.h>

#include "vnect/geometry/floor_frame.h"

namespace vnect::fitting {
namespace {

constexpr int64_t kFrameUs = 33'333;

// Toes planted on the floor of a camera 1.3 m up, pitched down 10°, seen by a fit whose skeleton
// is `assumed / true` times the person's size: it puts them that much farther along their rays.
TEST(HeightFromFloor, APersonTenPercentSmallerThanAssumedIsScaledByTheirRatio) {
  const GroundPlane toes = ToePlaneFromCameraPose(1300.0, 10.0).value();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> across(-800.0, 800.0), along(2500.0, 5000.0);
  std::normal_distribution<double> noise(0.0, 20.0);
  HeightFromFloor height;
  const double assumed_over_true = 1.0 / 0.9;
  const Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d forward = toes.normal.cross(right).normalized();  // Along the floor, away.
  if (forward.z() < 0.0) forward = -forward;
  for (int frame = 0; frame < 90; ++frame) {
    // A point on the toe plane: the camera's foot plus offsets along the floor.
    const Eigen::Vector3d on_floor =
        -toes.offset_mm * toes.normal + across(rng) * right + along(rng) * forward;
    const Eigen::Vector3d fitted =
        assumed_over_true * on_floor + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    height.Add(toes, fitted, frame * kFrameUs);
    if (frame < 59) EXPECT_FALSE(height.Scale().has_value()) << frame;
  }
  ASSERT_TRUE(height.Scale().has_value());
  EXPECT_NEAR(*height.Scale(), 0.9, 0.01);
}

TEST(HeightFromFloor, AFloorThatIsNotThePersonsGivesNothing) {
  // Toes fitted 60 % farther along their ray than the floor is (a camera height given far too
  // small, or feet on a box): a change beyond max_change.
  const GroundPlane toes = ToePlaneFromCameraPose(1300.0, 10.0).value();
  const Eigen::Vector3d ray = Eigen::Vector3d(0.0, 0.3, 1.0).normalized();
  const double to_floor_mm = toes.offset_mm / -toes.normal.dot(ray);
  HeightFromFloor height;
  for (int frame = 0; frame < 90; ++frame) height.Add(toes, 1.6 * to_floor_mm * ray, frame * kFrameUs);
  EXPECT_FALSE(height.Scale().has_value());
}

}  // namespace
}  // namespace vnect::fitting
