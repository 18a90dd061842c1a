#include "vnect/fitting/pose_model.h"

#include <gtest/gtest.h>

#include "vnect/fitting/test_util.h"

namespace vnect::fitting {
namespace {

TEST(PoseModel, PositionsAreForwardKinematicsOfItsRotations) {
  std::mt19937 rng(11);
  PoseModel model(Skeleton::Default().value());
  model.SetReference(testing::RandomRotations(rng, 1.5));
  const PoseParams x = testing::RandomParams(rng, 0.5);
  const Joints3D expected =
      ForwardKinematics(model.skeleton(), model.Rotations(x.data()), x.head<3>());
  const Joints3D& p = model.Positions(x.data());
  for (int j = 0; j < kNumJoints; ++j) EXPECT_LT((p[j] - expected[j]).norm(), 1e-9);
}

TEST(PoseModel, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(12);
  PoseModel model(Skeleton::Default().value());
  for (int trial = 0; trial < 5; ++trial) {
    model.SetReference(testing::RandomRotations(rng, 2.0));
    const PoseParams x = testing::RandomParams(rng, 1.0);
    const PoseJacobian jacobian = model.Jacobian(x.data());
    for (int c = 0; c < kNumPoseParams; ++c) {
      const double h = c < 3 ? 1e-3 : 1e-6;
      PoseParams plus = x, minus = x;
      plus[c] += h;
      minus[c] -= h;
      const Joints3D p_plus = model.Positions(plus.data());
      const Joints3D p_minus = model.Positions(minus.data());
      for (int j = 0; j < kNumJoints; ++j) {
        const Eigen::Vector3d numeric = (p_plus[j] - p_minus[j]) / (2 * h);
        EXPECT_LT((jacobian.block<3, 1>(3 * j, c) - numeric).norm(), 1e-4)
            << "trial " << trial << " joint " << kJointName[j] << " column " << c;
      }
    }
  }
}

TEST(PoseModel, CachesOnlyTheSamePoint) {
  PoseModel model(Skeleton::Default().value());
  PoseParams x = PoseParams::Zero();
  x[2] = 3000;
  const Eigen::Vector3d first = model.Positions(x.data())[kHeadTop];
  x[2] = 4000;
  EXPECT_NEAR(model.Positions(x.data())[kHeadTop].z() - first.z(), 1000.0, 1e-9);
}

}  // namespace
}  // namespace vnect::fitting
