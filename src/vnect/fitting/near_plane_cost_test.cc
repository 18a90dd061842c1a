#include "vnect/fitting/near_plane_cost.h"

#include <gtest/gtest.h>

#include "vnect/fitting/cost_test_util.h"

#include "vnect/fitting/test_util.h"

namespace vnect::fitting {
namespace {

TEST(NearPlaneCost, IsZeroInFrontAndPushesJointsBackBeyondThePlane) {
  std::mt19937 rng(4);
  PoseModel model(Skeleton::Default().value());
  model.SetReference(testing::RandomRotations(rng, 1.0));
  Eigen::VectorXd x = testing::RandomParams(rng, 0.3, model);  // Root 3–4 m away.
  NearPlaneCost cost(&model, 10.0);
  std::vector<double> r(cost.num_residuals());
  std::vector<double> jacobian(cost.num_residuals() * model.num_params());
  const double* parameters[] = {x.data()};
  double* jacobians[] = {jacobian.data()};
  ASSERT_TRUE(cost.Evaluate(parameters, r.data(), jacobians));
  for (double v : r) EXPECT_EQ(v, 0.0);
  for (double v : jacobian) EXPECT_EQ(v, 0.0);

  // The root 50 mm from the camera: the joints nearer than 100 mm pull, by sqrt(w)·(100 − z).
  x[2] = 50.0;
  ASSERT_TRUE(cost.Evaluate(parameters, r.data(), nullptr));
  const JointPositions& p = model.Positions(x.data());
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(r[j], p[j].z() < kNearPlaneMm ? std::sqrt(10.0) * (kNearPlaneMm - p[j].z()) : 0.0,
                1e-9);
  }
  EXPECT_NEAR(r[kRootJoint], std::sqrt(10.0) * 50.0, 1e-9);
  // The analytic Jacobian matches numeric derivatives where the barrier is smooth: every joint
  // beyond the plane (at the kink z = 100 mm a central difference sees half the slope).
  x[2] = -500.0;
  testing::ExpectGradientsMatch(cost, x);
}

}  // namespace
}  // namespace vnect::fitting
