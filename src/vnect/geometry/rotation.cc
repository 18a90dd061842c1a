#include "vnect/geometry/rotation.h"

#include <cmath>
#include <numbers>

namespace vnect {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// Below this angle the closed forms lose precision; their Taylor series are used instead.
constexpr double kSmallAngleRad = 1e-6;
}  // namespace

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& omega) {
  const double theta2 = omega.squaredNorm();
  const Eigen::Matrix3d k = Skew(omega);
  if (theta2 < kSmallAngleRad * kSmallAngleRad) {
    return Eigen::Matrix3d::Identity() + k + 0.5 * k * k;
  }
  const double theta = std::sqrt(theta2);
  return Eigen::Matrix3d::Identity() + (std::sin(theta) / theta) * k +
         ((1.0 - std::cos(theta)) / theta2) * k * k;
}

Eigen::Vector3d LogSO3(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d RightJacobianSO3(const Eigen::Vector3d& omega) {
  const double theta2 = omega.squaredNorm();
  const Eigen::Matrix3d k = Skew(omega);
  if (theta2 < kSmallAngleRad * kSmallAngleRad) {
    return Eigen::Matrix3d::Identity() - 0.5 * k + (1.0 / 6.0) * k * k;
  }
  const double theta = std::sqrt(theta2);
  return Eigen::Matrix3d::Identity() - ((1.0 - std::cos(theta)) / theta2) * k +
         ((theta - std::sin(theta)) / (theta2 * theta)) * k * k;
}

Eigen::Matrix3d RotationFromEulerZxyDeg(const Eigen::Vector3d& zxy_deg) {
  return (Eigen::AngleAxisd(zxy_deg[0] * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(zxy_deg[1] * kRadPerDeg, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(zxy_deg[2] * kRadPerDeg, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Vector3d EulerZxyDegFromRotation(const Eigen::Matrix3d& r) {
  // R = Rz(a) Rx(b) Ry(c):  R(2,1) = sin b,  R(2,0) = -cos b sin c,  R(2,2) = cos b cos c,
  //                         R(0,1) = -sin a cos b,  R(1,1) = cos a cos b.
  // atan2 rather than asin: asin is ill-conditioned near +-90 degrees.
  const double cos_b = std::hypot(r(0, 1), r(1, 1));
  const double b = std::atan2(r(2, 1), cos_b);
  double a, c;
  if (cos_b > 1e-9) {
    a = std::atan2(-r(0, 1), r(1, 1));
    c = std::atan2(-r(2, 0), r(2, 2));
  } else {
    // Gimbal lock: only a ± c is determined; put it all into a.
    c = 0.0;
    a = std::atan2(r(1, 0), r(0, 0));
  }
  return Eigen::Vector3d(a, b, c) / kRadPerDeg;
}

}  // namespace vnect
