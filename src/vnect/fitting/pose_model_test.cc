#include "vnect/fitting/pose_model.h"

#include <gtest/gtest.h>

#include "vnect/fitting/test_util.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect::fitting {
namespace {

// Every test runs on the body and on the body with both hands.
class PoseModelTest : public ::testing::TestWithParam<std::shared_ptr<const SkeletonTopology>> {
 protected:
  Skeleton MakeSkeleton() const { return Skeleton::Default(1700.0, GetParam()).value(); }
};

TEST_P(PoseModelTest, IsSizedByTheTopology) {
  const PoseModel model(MakeSkeleton());
  const int rotated = static_cast<int>(testing::RotatedJoints(*GetParam()).size());
  EXPECT_EQ(model.num_rotated_joints(), rotated);
  EXPECT_EQ(model.num_params(), 3 + 3 * rotated);
  for (int i = 0; i < rotated; ++i) EXPECT_EQ(model.RotatedIndex(model.RotatedJoint(i)), i);
}

TEST_P(PoseModelTest, PositionsAreForwardKinematicsOfItsRotations) {
  std::mt19937 rng(11);
  PoseModel model(MakeSkeleton());
  model.SetReference(testing::RandomRotations(rng, 1.5, *GetParam()));
  const Eigen::VectorXd x = testing::RandomParams(rng, 0.5, model);
  const JointPositions expected =
      ForwardKinematics(model.skeleton(), model.Rotations(x.data()), x.head<3>());
  const JointPositions& p = model.Positions(x.data());
  ASSERT_EQ(p.size(), expected.size());
  for (size_t j = 0; j < p.size(); ++j) EXPECT_LT((p[j] - expected[j]).norm(), 1e-9);
}

TEST_P(PoseModelTest, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(12);
  PoseModel model(MakeSkeleton());
  const SkeletonTopology& topology = *GetParam();
  for (int trial = 0; trial < 3; ++trial) {
    model.SetReference(testing::RandomRotations(rng, 2.0, topology));
    const Eigen::VectorXd x = testing::RandomParams(rng, 1.0, model);
    const PoseJacobian jacobian = model.Jacobian(x.data());
    ASSERT_EQ(jacobian.rows(), 3 * topology.num_joints());
    ASSERT_EQ(jacobian.cols(), model.num_params());
    for (int c = 0; c < model.num_params(); ++c) {
      const double h = c < 3 ? 1e-3 : 1e-6;
      Eigen::VectorXd plus = x, minus = x;
      plus[c] += h;
      minus[c] -= h;
      const JointPositions p_plus = model.Positions(plus.data());
      const JointPositions p_minus = model.Positions(minus.data());
      for (int j = 0; j < topology.num_joints(); ++j) {
        const Eigen::Vector3d numeric = (p_plus[j] - p_minus[j]) / (2 * h);
        EXPECT_LT((jacobian.block<3, 1>(3 * j, c) - numeric).norm(), 1e-4)
            << "trial " << trial << " joint " << topology.name(j) << " column " << c;
      }
    }
  }
}

TEST_P(PoseModelTest, CachesOnlyTheSamePoint) {
  PoseModel model(MakeSkeleton());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(model.num_params());
  x[2] = 3000;
  const Eigen::Vector3d first = model.Positions(x.data())[kHeadTop];
  x[2] = 4000;
  EXPECT_NEAR(model.Positions(x.data())[kHeadTop].z() - first.z(), 1000.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Topologies, PoseModelTest,
                         ::testing::Values(SkeletonTopology::Body(), BodyWithHandsTopology()),
                         [](const auto& info) {
                           return info.param->num_joints() == kNumJoints ? "Body" : "BodyWithHands";
                         });

}  // namespace
}  // namespace vnect::fitting
