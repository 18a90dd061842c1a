#include "vnect/fitting/root_solver.h"

#include <random>

#include <gtest/gtest.h>

#include "vnect/fitting/test_util.h"

namespace vnect::fitting {
namespace {

struct Scene {
  PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 1280, 720).value();
  Joints3D relative;
  std::array<Eigen::Vector2d, kNumJoints> keypoints;
  std::array<double, kNumJoints> weights;
};

Scene MakeScene(const Eigen::Vector3d& root, std::mt19937& rng) {
  Scene s;
  s.relative = BodyJoints(ForwardKinematics(Skeleton::Default().value(),
                                           testing::RandomRotations(rng, 1.0), Eigen::Vector3d::Zero()));
  for (int j = 0; j < kNumJoints; ++j) {
    s.keypoints[j] = s.camera.Project<double>(Eigen::Vector3d(s.relative[j] + root));
    s.weights[j] = 1.0;
  }
  return s;
}

TEST(SolveRootPosition, RecoversTheRootFromExactProjections) {
  std::mt19937 rng(41);
  for (const Eigen::Vector3d& root : {Eigen::Vector3d(0, 0, 3000), Eigen::Vector3d(-800, 300, 5200),
                                      Eigen::Vector3d(400, -200, 1800)}) {
    Scene s = MakeScene(root, rng);
    auto d = SolveRootPosition(s.camera, s.relative, s.keypoints, s.weights);
    ASSERT_TRUE(d.ok()) << d.status().ToString();
    EXPECT_LT((*d - root).norm(), 1e-6);
  }
}

TEST(SolveRootPosition, MinimisesReprojectionErrorUnderNoise) {
  std::mt19937 rng(42);
  const Eigen::Vector3d root(100, 50, 4000);
  Scene s = MakeScene(root, rng);
  std::normal_distribution<double> noise(0.0, 2.0);
  for (auto& k : s.keypoints) k += Eigen::Vector2d(noise(rng), noise(rng));
  auto reprojection = [&](const Eigen::Vector3d& d) {
    double e = 0;
    for (int j = 0; j < kNumJoints; ++j) {
      e += (s.camera.Project<double>(Eigen::Vector3d(s.relative[j] + d)) - s.keypoints[j]).squaredNorm();
    }
    return e;
  };
  const Eigen::Vector3d d = SolveRootPosition(s.camera, s.relative, s.keypoints, s.weights).value();
  // A local minimum of the re-projection error: no nearby root does better.
  for (int axis = 0; axis < 3; ++axis) {
    for (double step : {-1.0, 1.0}) {
      Eigen::Vector3d probe = d;
      probe[axis] += step;
      EXPECT_GE(reprojection(probe), reprojection(d) - 1e-9);
    }
  }
  EXPECT_LT((d - root).norm(), 100.0);
}

TEST(SolveRootPosition, FailsWithTooFewJoints) {
  std::mt19937 rng(43);
  Scene s = MakeScene(Eigen::Vector3d(0, 0, 3000), rng);
  s.weights.fill(0.0);
  s.weights[kHeadTop] = 1.0;
  EXPECT_FALSE(SolveRootPosition(s.camera, s.relative, s.keypoints, s.weights).ok());
}

}  // namespace
}  // namespace vnect::fitting
