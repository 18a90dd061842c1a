#include "vnect/geometry/frame_transform.h"

#include <random>

#include <gtest/gtest.h>

#include "vnect/geometry/rotation.h"

namespace vnect {
namespace {

FrameTransform RandomTransform(std::mt19937& rng, bool reflect) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::Matrix3d linear = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)));
  if (reflect) linear = -linear;
  return FrameTransform(linear, 1000.0 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
}

TEST(FrameTransform, InverseAndCompositionRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3000.0, 3000.0);
  for (int trial = 0; trial < 20; ++trial) {
    const FrameTransform a_from_b = RandomTransform(rng, trial % 2 == 1);
    const FrameTransform b_from_c = RandomTransform(rng, trial % 3 == 1);
    const Eigen::Vector3d p_in_c(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p_in_a = (a_from_b * b_from_c).Point(p_in_c);
    EXPECT_LT((p_in_a - a_from_b.Point(b_from_c.Point(p_in_c))).norm(), 1e-9);
    EXPECT_LT(((a_from_b * b_from_c).Inverse().Point(p_in_a) - p_in_c).norm(), 1e-9);
    const FrameTransform identity = a_from_b.Inverse() * a_from_b;
    EXPECT_LT((identity.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT(identity.translation().norm(), 1e-9);
    // Directions ignore the shift; distances are kept.
    EXPECT_LT((a_from_b.Direction(p_in_c) - (a_from_b.Point(p_in_c) - a_from_b.Point({0, 0, 0}))).norm(),
              1e-9);
    EXPECT_NEAR(a_from_b.Direction(p_in_c).norm(), p_in_c.norm(), 1e-9);
  }
}

TEST(FrameTransform, HandednessIsTheDeterminantsSign) {
  std::mt19937 rng(2);
  EXPECT_TRUE(FrameTransform().PreservesHandedness());
  EXPECT_TRUE(RandomTransform(rng, false).PreservesHandedness());
  EXPECT_FALSE(RandomTransform(rng, true).PreservesHandedness());
  EXPECT_TRUE((RandomTransform(rng, true) * RandomTransform(rng, true)).PreservesHandedness());
}

TEST(FrameTransformDeathTest, RejectsANonOrthogonalMatrix) {
  EXPECT_DEATH(FrameTransform(Eigen::Matrix3d::Identity() * 2.0), "not orthogonal");
}

}  // namespace
}  // namespace vnect
