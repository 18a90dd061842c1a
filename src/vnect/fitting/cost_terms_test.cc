#include "vnect/fitting/cost_terms.h"

#include <gtest/gtest.h>

#include "vnect/fitting/cost_test_util.h"
#include "vnect/fitting/test_util.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect::fitting {
namespace {

// Every term on the body and on the body with both hands (the terms are sized at run time).
class CostTermsTest : public ::testing::TestWithParam<std::shared_ptr<const SkeletonTopology>> {
 protected:
  CostTermsTest()
      : rng_(21),
        model_(Skeleton::Default(1700.0, GetParam()).value()),
        camera_(PinholeCamera::FromVerticalFov(54.0, 1280, 720).value()),
        target_(model_.num_joints()) {
    model_.SetReference(testing::RandomRotations(rng_, 1.0, *GetParam()));
    x_ = testing::RandomParams(rng_, 0.3, model_);
    const JointPositions& p = model_.Positions(x_.data());
    // Targets that the pose at x_ matches exactly.
    for (int j = 0; j < n(); ++j) {
      target_.joints_3d_mm[j] = p[j] - x_.head<3>();
      target_.keypoints_px[j] = camera_.Project<double>(p[j]);
      target_.joints_3d_weight[j] = 1.0;
      target_.keypoints_weight[j] = 1.0;
    }
  }

  int n() const { return model_.num_joints(); }
  // A finger tip on the hand topology (the right index tip), the left wrist on the body.
  int Extremity() const {
    return n() > kNumJoints ? HandJointId(HandSide::kRight, 7) : static_cast<int>(kLeftWrist);
  }

  std::mt19937 rng_;
  PoseModel model_;
  PinholeCamera camera_;
  Eigen::VectorXd x_;
  FitTarget target_;
};

TEST_P(CostTermsTest, AreSizedByTheTopology) {
  const TemporalTarget temporal;
  EXPECT_EQ(IkCost(&model_, &target_, 0, 1.0).parameter_block_sizes(),
            std::vector<int32_t>{model_.num_params()});
  EXPECT_EQ(SmoothnessCost(&model_, &temporal, 1.0).num_residuals(), 3 * n());
  EXPECT_EQ(DepthCost(&model_, &temporal, 1.0).num_residuals(), n());
  EXPECT_EQ(RotationPriorCost(model_, 1.0).num_residuals(), 3 * model_.num_rotated_joints());
}

TEST_P(CostTermsTest, IkIsZeroAtTheTargetAndWeighted) {
  const int joint = Extremity();
  IkCost ik(&model_, &target_, joint, 2.0);
  EXPECT_NEAR(testing::TermCost(ik, x_), 0.0, 1e-12);
  // Moving the root alone does not change a root-relative term.
  Eigen::VectorXd shifted = x_;
  shifted.head<3>() += Eigen::Vector3d(100, 50, 300);
  EXPECT_NEAR(testing::TermCost(ik, shifted), 0.0, 1e-12);
  // A 10 mm error on one joint costs 1/2 · ω · c · 100.
  target_.joints_3d_mm[joint].x() += 10.0;
  target_.joints_3d_weight[joint] = 0.5;
  EXPECT_NEAR(testing::TermCost(ik, x_), 0.5 * 2.0 * 0.5 * 100.0, 1e-9);
  testing::ExpectGradientsMatch(ik, x_);
  // Confidence 0 drops the joint.
  target_.joints_3d_weight[joint] = 0.0;
  EXPECT_NEAR(testing::TermCost(ik, x_), 0.0, 1e-12);
}

TEST_P(CostTermsTest, ProjectionIsZeroAtTheKeypointsAndSeesTheRoot) {
  const int joint = n() > kNumJoints ? Extremity() : static_cast<int>(kHeadTop);
  ProjectionCost proj(&model_, &camera_, &target_, joint, 44.0);
  EXPECT_NEAR(testing::TermCost(proj, x_), 0.0, 1e-12);
  target_.keypoints_px[joint].y() += 3.0;
  EXPECT_NEAR(testing::TermCost(proj, x_), 0.5 * 44.0 * 9.0, 1e-6);
  target_.keypoints_px[joint].y() -= 3.0;
  Eigen::VectorXd shifted = x_;
  shifted[0] += 50.0;
  EXPECT_GT(testing::TermCost(proj, shifted), 1.0);
  testing::ExpectGradientsMatch(proj, shifted);
  // Behind the camera the evaluation fails, so the solver rejects the step.
  Eigen::VectorXd behind = x_;
  behind[2] = -100.0;
  std::vector<double> r(proj.num_residuals());
  const double* parameters[] = {behind.data()};
  EXPECT_FALSE(proj.Evaluate(parameters, r.data(), nullptr));
  // Unless the joint has no keypoint (weight 0): then it may lie anywhere.
  target_.keypoints_weight[joint] = 0.0;
  EXPECT_TRUE(proj.Evaluate(parameters, r.data(), nullptr));
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[1], 0.0);
}

TEST_P(CostTermsTest, SmoothnessPenalisesRootRelativeDeviationFromConstantVelocity) {
  TemporalTarget temporal;
  SmoothnessCost smooth(&model_, &temporal, 0.07);
  EXPECT_EQ(testing::TermCost(smooth, x_), 0.0);  // Inactive without history.
  const JointPositions p = model_.Positions(x_.data());
  temporal.has_previous = temporal.has_before_previous = true;
  temporal.previous_mm.resize(n());
  temporal.before_previous_mm.resize(n());
  // The root is still; every other joint moves at a constant (5, 0, 0) mm per frame relative to
  // it and arrives exactly at p.
  for (int j = 0; j < n(); ++j) {
    const Eigen::Vector3d step = j == kRootJoint ? Eigen::Vector3d::Zero() : Eigen::Vector3d(5, 0, 0);
    temporal.previous_mm[j] = p[j] - step;
    temporal.before_previous_mm[j] = p[j] - 2.0 * step;
  }
  EXPECT_NEAR(testing::TermCost(smooth, x_), 0.0, 1e-9);
  // A missed frame (Δt doubled): constant velocity predicts twice the step.
  temporal.dt_ratio = 2.0;
  EXPECT_NEAR(testing::TermCost(smooth, x_), 0.5 * 0.07 * (n() - 1) * 25.0, 1e-6);
  testing::ExpectGradientsMatch(smooth, x_);
  // The whole body accelerating (the root's motion) costs nothing: that is the RootFilter's job.
  for (int j = 0; j < n(); ++j) {
    temporal.previous_mm[j] = p[j] - Eigen::Vector3d(0, 0, 40);
    temporal.before_previous_mm[j] = p[j] - Eigen::Vector3d(0, 0, 50);
  }
  EXPECT_NEAR(testing::TermCost(smooth, x_), 0.0, 1e-9);
  testing::ExpectGradientsMatch(smooth, x_);
}

TEST_P(CostTermsTest, DepthPenalisesOnlyZVelocity) {
  TemporalTarget temporal;
  DepthCost depth(&model_, &temporal, 0.11);
  EXPECT_EQ(testing::TermCost(depth, x_), 0.0);
  const JointPositions p = model_.Positions(x_.data());
  temporal.has_previous = true;
  temporal.previous_mm.resize(n());
  for (int j = 0; j < n(); ++j) temporal.previous_mm[j] = p[j] - Eigen::Vector3d(40, -30, 0);
  EXPECT_NEAR(testing::TermCost(depth, x_), 0.0, 1e-9);  // x and y motion are free.
  for (int j = 0; j < n(); ++j) temporal.previous_mm[j] = p[j] - Eigen::Vector3d(0, 0, 20);
  EXPECT_NEAR(testing::TermCost(depth, x_), 0.5 * 0.11 * n() * 400.0, 1e-6);
  testing::ExpectGradientsMatch(depth, x_);
}

TEST_P(CostTermsTest, RotationPriorIsTheSquaredOffsetFromTheReference) {
  RotationPriorCost prior(model_, 100.0);
  Eigen::VectorXd x = x_;
  x.tail(3 * model_.num_rotated_joints()).setZero();
  EXPECT_EQ(testing::TermCost(prior, x), 0.0);
  x[3] = 0.1;
  EXPECT_NEAR(testing::TermCost(prior, x), 0.5 * 100.0 * 0.01, 1e-12);
  testing::ExpectGradientsMatch(prior, x_);
}

INSTANTIATE_TEST_SUITE_P(Topologies, CostTermsTest,
                         ::testing::Values(SkeletonTopology::Body(), BodyWithHandsTopology()),
                         [](const auto& info) {
                           return info.param->num_joints() == kNumJoints ? "Body" : "BodyWithHands";
                         });

}  // namespace
}  // namespace vnect::fitting
