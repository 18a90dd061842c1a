#include "vnect/fitting/cost_terms.h"


#include <cmath>

namespace vnect::fitting {

namespace {

using RowJacobian = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, kNumPoseParams, Eigen::RowMajor>>;

// The smallest depth a joint may have for the projection to be evaluated, mm.
constexpr double kMinDepthMm = 1.0;

}  // namespace

bool IkCost::Evaluate(double const* const* parameters, double* residuals,
                      double** jacobians) const {
  const double* x = parameters[0];
  const Eigen::Vector3d& p = model_->Positions(x)[joint_];
  const Eigen::Map<const Eigen::Vector3d> root(x);
  const double s = std::sqrt(weight_ * target_->joints_3d_weight[joint_]);
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = s * ((p - root) - target_->joints_3d_mm[joint_]);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    RowJacobian jac(jacobians[0], 3, kNumPoseParams);
    jac = s * model_->Jacobian(x).middleRows<3>(3 * joint_);
    jac.leftCols<3>().setZero();  // d(p_j − d)/dd = I − I.
  }
  return true;
}

bool ProjectionCost::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  const double* x = parameters[0];
  const double s = std::sqrt(weight_ * target_->keypoints_weight[joint_]);
  Eigen::Map<Eigen::Vector2d> r(residuals);
  if (s == 0.0) {
    // A joint without a keypoint may lie anywhere, also behind the camera: failing here would
    // fail the whole solve (before, a close-up's unseen legs stopped every fit at its start).
    r.setZero();
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      RowJacobian(jacobians[0], 2, kNumPoseParams).setZero();
    }
    return true;
  }
  const Eigen::Vector3d& p = model_->Positions(x)[joint_];
  if (!(p.z() >= kMinDepthMm)) return false;
  r = s * (camera_->Project<double>(p) - target_->keypoints_px[joint_]);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    RowJacobian jac(jacobians[0], 2, kNumPoseParams);
    jac = s * camera_->ProjectJacobian(p) * model_->Jacobian(x).middleRows<3>(3 * joint_);
  }
  return true;
}

bool SmoothnessCost::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  const double* x = parameters[0];
  const bool active = temporal_->has_before_previous;
  const double s = active ? std::sqrt(weight_) : 0.0;
  const Joints3D& p = model_->Positions(x);
  const double rho = temporal_->dt_ratio;
  // Root-relative positions: the root's own motion is left to the tracker's RootFilter.
  const Eigen::Vector3d root = p[kRootJoint];
  const Eigen::Vector3d& previous_root = temporal_->previous_mm[kRootJoint];
  const Eigen::Vector3d& before_previous_root = temporal_->before_previous_mm[kRootJoint];
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Vector3d relative = p[j] - root;
    const Eigen::Vector3d previous = temporal_->previous_mm[j] - previous_root;
    const Eigen::Vector3d before_previous = temporal_->before_previous_mm[j] - before_previous_root;
    const Eigen::Vector3d predicted =
        active ? Eigen::Vector3d(previous + rho * (previous - before_previous)) : relative;
    Eigen::Map<Eigen::Vector3d>(residuals + 3 * j) = s * (relative - predicted);
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    RowJacobian jac(jacobians[0], 3 * kNumJoints, kNumPoseParams);
    if (active) {
      jac = s * model_->Jacobian(x);
      jac.leftCols<3>().setZero();  // d(P^G_j − d)/dd = 0.
    } else {
      jac.setZero();
    }
  }
  return true;
}

bool DepthCost::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  const double* x = parameters[0];
  const bool active = temporal_->has_previous;
  const double s = active ? std::sqrt(weight_) / temporal_->dt_ratio : 0.0;
  const Joints3D& p = model_->Positions(x);
  for (int j = 0; j < kNumJoints; ++j) {
    residuals[j] = active ? s * (p[j].z() - temporal_->previous_mm[j].z()) : 0.0;
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    RowJacobian jac(jacobians[0], kNumJoints, kNumPoseParams);
    if (active) {
      const PoseJacobian& dp = model_->Jacobian(x);
      for (int j = 0; j < kNumJoints; ++j) jac.row(j) = s * dp.row(3 * j + 2);
    } else {
      jac.setZero();
    }
  }
  return true;
}

bool RotationPriorCost::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  const double s = std::sqrt(weight_);
  for (int i = 0; i < 3 * kNumRotatedJoints; ++i) residuals[i] = s * parameters[0][3 + i];
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    RowJacobian jac(jacobians[0], 3 * kNumRotatedJoints, kNumPoseParams);
    jac.setZero();
    jac.rightCols<3 * kNumRotatedJoints>().diagonal().setConstant(s);
  }
  return true;
}

}  // namespace vnect::fitting
