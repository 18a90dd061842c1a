#include "vnect/geometry/rotation.h"

#include <gtest/gtest.h>

namespace vnect {
namespace {

TEST(Rotation, ExpAndLogAreInverse) {
  for (const Eigen::Vector3d& omega :
       {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(2.0, 1.0, -0.5), Eigen::Vector3d(1e-9, 0, 0)}) {
    const Eigen::Matrix3d r = ExpSO3(omega);
    EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT((LogSO3(r) - omega).norm(), 1e-9);
    EXPECT_LT((r - Eigen::Matrix3d(Eigen::AngleAxisd(omega.norm(), omega.normalized()))).norm(),
              1e-9);
  }
}

TEST(Rotation, RightJacobianMatchesFiniteDifferences) {
  for (const Eigen::Vector3d& omega :
       {Eigen::Vector3d(0.4, -0.7, 1.1), Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(3.0, 0.1, 0)}) {
    const Eigen::Matrix3d jr = RightJacobianSO3(omega);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h[k] = 1e-6;
      // ExpSO3(omega)^T ExpSO3(omega + h) = ExpSO3(Jr h).
      const Eigen::Vector3d numeric = LogSO3(ExpSO3(omega).transpose() * ExpSO3(omega + h)) / 1e-6;
      EXPECT_LT((jr.col(k) - numeric).norm(), 1e-5) << "column " << k;
    }
  }
}

TEST(Rotation, EulerZxyComposesInListedOrder) {
  const Eigen::Matrix3d r = RotationFromEulerZxyDeg({30.0, 0.0, 0.0});
  // A pure Z rotation of 30 degrees turns x towards y.
  EXPECT_NEAR((r * Eigen::Vector3d::UnitX()).y(), 0.5, 1e-12);
  const Eigen::Matrix3d zxy = RotationFromEulerZxyDeg({20.0, 30.0, 40.0});
  const Eigen::Matrix3d expected = RotationFromEulerZxyDeg({20.0, 0.0, 0.0}) *
                                   RotationFromEulerZxyDeg({0.0, 30.0, 0.0}) *
                                   RotationFromEulerZxyDeg({0.0, 0.0, 40.0});
  EXPECT_LT((zxy - expected).norm(), 1e-12);
}

TEST(Rotation, EulerZxyRoundTripsIncludingGimbalLock) {
  for (const Eigen::Vector3d& zxy : {Eigen::Vector3d(20.0, 30.0, 40.0), Eigen::Vector3d(-170.0, -80.0, 175.0),
                                     Eigen::Vector3d(45.0, 90.0, 10.0), Eigen::Vector3d(5.0, -90.0, 30.0)}) {
    const Eigen::Matrix3d r = RotationFromEulerZxyDeg(zxy);
    const Eigen::Vector3d back = EulerZxyDegFromRotation(r);
    EXPECT_LT((RotationFromEulerZxyDeg(back) - r).norm(), 1e-9) << zxy.transpose();
    EXPECT_LE(std::abs(back[1]), 90.0);
  }
}

}  // namespace
}  // namespace vnect
