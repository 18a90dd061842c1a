#include "vnect/fitting/cost_terms.h"

#include <gtest/gtest.h>

#include "vnect/fitting/cost_test_util.h"
#include "vnect/fitting/test_util.h"

namespace vnect::fitting {
namespace {

class CostTermsTest : public ::testing::Test {
 protected:
  CostTermsTest()
      : rng_(21),
        model_(Skeleton::Default().value()),
        camera_(PinholeCamera::FromVerticalFov(54.0, 1280, 720).value()) {
    model_.SetReference(testing::RandomRotations(rng_, 1.0));
    x_ = testing::RandomParams(rng_, 0.3);
    const Joints3D& p = model_.Positions(x_.data());
    // Targets that the pose at x_ matches exactly.
    for (int j = 0; j < kNumJoints; ++j) {
      target_.joints_3d_mm[j] = p[j] - x_.head<3>();
      target_.keypoints_px[j] = camera_.Project<double>(p[j]);
      target_.joints_3d_weight[j] = 1.0;
      target_.keypoints_weight[j] = 1.0;
    }
  }

  std::mt19937 rng_;
  PoseModel model_;
  PinholeCamera camera_;
  PoseParams x_;
  FitTarget target_;
};

TEST_F(CostTermsTest, IkIsZeroAtTheTargetAndWeighted) {
  IkCost ik(&model_, &target_, kLeftWrist, 2.0);
  EXPECT_NEAR(testing::TermCost(ik, x_), 0.0, 1e-12);
  // Moving the root alone does not change a root-relative term.
  PoseParams shifted = x_;
  shifted.head<3>() += Eigen::Vector3d(100, 50, 300);
  EXPECT_NEAR(testing::TermCost(ik, shifted), 0.0, 1e-12);
  // A 10 mm error on one joint costs 1/2 · ω · c · 100.
  target_.joints_3d_mm[kLeftWrist].x() += 10.0;
  target_.joints_3d_weight[kLeftWrist] = 0.5;
  EXPECT_NEAR(testing::TermCost(ik, x_), 0.5 * 2.0 * 0.5 * 100.0, 1e-9);
  // Confidence 0 drops the joint.
  target_.joints_3d_weight[kLeftWrist] = 0.0;
  EXPECT_NEAR(testing::TermCost(ik, x_), 0.0, 1e-12);
  testing::ExpectGradientsMatch(ik, x_);
}

TEST_F(CostTermsTest, ProjectionIsZeroAtTheKeypointsAndSeesTheRoot) {
  ProjectionCost proj(&model_, &camera_, &target_, kHeadTop, 44.0);
  EXPECT_NEAR(testing::TermCost(proj, x_), 0.0, 1e-12);
  target_.keypoints_px[kHeadTop].y() += 3.0;
  EXPECT_NEAR(testing::TermCost(proj, x_), 0.5 * 44.0 * 9.0, 1e-6);
  target_.keypoints_px[kHeadTop].y() -= 3.0;
  PoseParams shifted = x_;
  shifted[0] += 50.0;
  EXPECT_GT(testing::TermCost(proj, shifted), 1.0);
  testing::ExpectGradientsMatch(proj, shifted);
  // Behind the camera the evaluation fails, so the solver rejects the step.
  PoseParams behind = x_;
  behind[2] = -100.0;
  std::vector<double> r(proj.num_residuals());
  const double* parameters[] = {behind.data()};
  EXPECT_FALSE(proj.Evaluate(parameters, r.data(), nullptr));
  // Unless the joint has no keypoint (weight 0): then it may lie anywhere.
  target_.keypoints_weight[kHeadTop] = 0.0;
  EXPECT_TRUE(proj.Evaluate(parameters, r.data(), nullptr));
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[1], 0.0);
}

TEST_F(CostTermsTest, SmoothnessPenalisesRootRelativeDeviationFromConstantVelocity) {
  TemporalTarget temporal;
  SmoothnessCost smooth(&model_, &temporal, 0.07);
  EXPECT_EQ(testing::TermCost(smooth, x_), 0.0);  // Inactive without history.
  const Joints3D p = model_.Positions(x_.data());
  temporal.has_previous = temporal.has_before_previous = true;
  // The root is still; every other joint moves at a constant (5, 0, 0) mm per frame relative to
  // it and arrives exactly at p.
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Vector3d step = j == kRootJoint ? Eigen::Vector3d::Zero() : Eigen::Vector3d(5, 0, 0);
    temporal.previous_mm[j] = p[j] - step;
    temporal.before_previous_mm[j] = p[j] - 2.0 * step;
  }
  EXPECT_NEAR(testing::TermCost(smooth, x_), 0.0, 1e-9);
  // A missed frame (Δt doubled): constant velocity predicts twice the step.
  temporal.dt_ratio = 2.0;
  EXPECT_NEAR(testing::TermCost(smooth, x_), 0.5 * 0.07 * (kNumJoints - 1) * 25.0, 1e-6);
  testing::ExpectGradientsMatch(smooth, x_);
  // The whole body accelerating (the root's motion) costs nothing: that is the RootFilter's job.
  for (int j = 0; j < kNumJoints; ++j) {
    temporal.previous_mm[j] = p[j] - Eigen::Vector3d(0, 0, 40);
    temporal.before_previous_mm[j] = p[j] - Eigen::Vector3d(0, 0, 50);
  }
  EXPECT_NEAR(testing::TermCost(smooth, x_), 0.0, 1e-9);
  testing::ExpectGradientsMatch(smooth, x_);
}

TEST_F(CostTermsTest, DepthPenalisesOnlyZVelocity) {
  TemporalTarget temporal;
  DepthCost depth(&model_, &temporal, 0.11);
  EXPECT_EQ(testing::TermCost(depth, x_), 0.0);
  const Joints3D p = model_.Positions(x_.data());
  temporal.has_previous = true;
  for (int j = 0; j < kNumJoints; ++j) temporal.previous_mm[j] = p[j] - Eigen::Vector3d(40, -30, 0);
  EXPECT_NEAR(testing::TermCost(depth, x_), 0.0, 1e-9);  // x and y motion are free.
  for (int j = 0; j < kNumJoints; ++j) temporal.previous_mm[j] = p[j] - Eigen::Vector3d(0, 0, 20);
  EXPECT_NEAR(testing::TermCost(depth, x_), 0.5 * 0.11 * kNumJoints * 400.0, 1e-6);
  testing::ExpectGradientsMatch(depth, x_);
}

TEST_F(CostTermsTest, RotationPriorIsTheSquaredOffsetFromTheReference) {
  RotationPriorCost prior(100.0);
  PoseParams x = x_;
  x.tail<3 * kNumRotatedJoints>().setZero();
  EXPECT_EQ(testing::TermCost(prior, x), 0.0);
  x[3] = 0.1;
  EXPECT_NEAR(testing::TermCost(prior, x), 0.5 * 100.0 * 0.01, 1e-12);
  testing::ExpectGradientsMatch(prior, x_);
}

}  // namespace
}  // namespace vnect::fitting
