#include "vnect/fitting/ground_cost_terms.h"

#include <gtest/gtest.h>

#include "vnect/fitting/cost_test_util.h"
#include "vnect/fitting/test_util.h"

namespace vnect::fitting {
namespace {

class GroundCostTermsTest : public ::testing::Test {
 protected:
  GroundCostTermsTest() : rng_(7), model_(Skeleton::Default().value()) {
    model_.SetReference(testing::RandomRotations(rng_, 1.0));
    x_ = testing::RandomParams(rng_, 0.3, model_);
  }

  std::mt19937 rng_;
  PoseModel model_;
  Eigen::VectorXd x_;
};

TEST_F(GroundCostTermsTest, FootLockPullsThePointToItsAnchorWithTheBlendedWeight) {
  Eigen::Vector3d anchor = model_.Positions(x_.data())[kLeftToe];
  double blend = 0.5;
  FootLockCost lock(&model_, kLeftToe, &anchor, &blend, 100.0);
  EXPECT_NEAR(testing::TermCost(lock, x_), 0.0, 1e-12);
  anchor.y() += 4.0;
  EXPECT_NEAR(testing::TermCost(lock, x_), 0.5 * 100.0 * 0.5 * 16.0, 1e-9);
  // Unlike E_IK it is global: moving the root moves the foot away from its anchor.
  Eigen::VectorXd shifted = x_;
  shifted[2] += 10.0;
  EXPECT_GT(testing::TermCost(lock, shifted), testing::TermCost(lock, x_));
  testing::ExpectGradientsMatch(lock, x_);
  blend = 0.0;
  EXPECT_NEAR(testing::TermCost(lock, x_), 0.0, 1e-12);
}

TEST_F(GroundCostTermsTest, FloorIsAOneSidedWall) {
  const Eigen::Vector3d toe = model_.Positions(x_.data())[kRightToe];
  const Eigen::Vector3d up = Eigen::Vector3d(0.1, -1.0, -0.2).normalized();
  double min_height_mm = 0.0;
  // The floor 30 mm below the toe: no cost.
  GroundPlane floor{up, -up.dot(toe) + 30.0};
  FloorCost wall(&model_, kRightToe, &floor, &min_height_mm, 100.0);
  EXPECT_EQ(testing::TermCost(wall, x_), 0.0);
  // The floor 20 mm above the toe: the toe is 20 mm through it.
  floor.offset_mm = -up.dot(toe) - 20.0;
  EXPECT_NEAR(testing::TermCost(wall, x_), 0.5 * 100.0 * 400.0, 1e-6);
  // GradientChecker differentiates by Ridders' method, whose first steps are 1 % of each
  // parameter (32 mm of the root's depth here): probe away from the kink on both sides.
  floor.offset_mm = -up.dot(toe) - 300.0;
  testing::ExpectGradientsMatch(wall, x_);
  floor.offset_mm = -up.dot(toe) + 300.0;
  testing::ExpectGradientsMatch(wall, x_);
  // A wall at 50 mm (an ankle's) with the floor 30 mm below: 20 mm short.
  floor.offset_mm = -up.dot(toe) + 30.0;
  min_height_mm = 50.0;
  EXPECT_NEAR(testing::TermCost(wall, x_), 0.5 * 100.0 * 400.0, 1e-6);
}

TEST_F(GroundCostTermsTest, ViewRayCostsOnlyWhatLeavesTheRay) {
  const Eigen::Vector3d knee = model_.Positions(x_.data())[kRightKnee];
  Eigen::Vector3d ray_point = 0.5 * knee;  // Any point of the ray.
  ViewRayCost ray(&model_, kRightKnee, &ray_point, 10.0);
  EXPECT_NEAR(testing::TermCost(ray, x_), 0.0, 1e-9);
  // Along the ray: still nothing. Across it by 3 mm: 0.5 · 10 · 9.
  ray_point = 2.0 * knee;
  EXPECT_NEAR(testing::TermCost(ray, x_), 0.0, 1e-9);
  const Eigen::Vector3d across = knee.cross(Eigen::Vector3d::UnitX()).normalized();
  ray_point = knee - 3.0 * across;
  EXPECT_NEAR(testing::TermCost(ray, x_), 0.5 * 10.0 * 9.0, 0.05);  // The ray turns a little.
  testing::ExpectGradientsMatch(ray, x_);
  ray_point.setZero();  // No ray: no term.
  EXPECT_EQ(testing::TermCost(ray, x_), 0.0);
}

TEST_F(GroundCostTermsTest, RootPriorWeighsEachAxisByItsSigma) {
  Eigen::Vector3d prior = x_.head<3>();
  RootPriorCost root(model_, &prior, Eigen::Vector3d(2.0, 2.0, 50.0));
  EXPECT_NEAR(testing::TermCost(root, x_), 0.0, 1e-12);
  prior += Eigen::Vector3d(2.0, 0.0, 100.0);  // 1 σ across, 2 σ in depth.
  EXPECT_NEAR(testing::TermCost(root, x_), 0.5 * (1.0 + 4.0), 1e-9);
  testing::ExpectGradientsMatch(root, x_);
}

}  // namespace
}  // namespace vnect::fitting
