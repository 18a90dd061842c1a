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
  const Joints3D& p = model_->Positions(x);
  const Eigen::Map<const Eigen::Vector3d> root(x);
  for (int j = 0; j < kNumJoints; ++j) {
    const double s = std::sqrt(weight_ * target_->joints_3d_weight[j]);
    Eigen::Map<Eigen::Vector3d>(residuals + 3 * j) = s * ((p[j] - root) - target_->joints_3d_mm[j]);
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    const PoseJacobian& dp = model_->Jacobian(x);
    RowJacobian jac(jacobians[0], 3 * kNumJoints, kNumPoseParams);
    for (int j = 0; j < kNumJoints; ++j) {
      const double s = std::sqrt(weight_ * target_->joints_3d_weight[j]);
      jac.middleRows<3>(3 * j) = s * dp.middleRows<3>(3 * j);
      // d(p_j − d)/dd = I − I.
      jac.block<3, 3>(3 * j, 0).setZero();
    }
  }
  return true;
}

bool ProjectionCost::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  const double* x = parameters[0];
  const Joints3D& p = model_->Positions(x);
  for (int j = 0; j < kNumJoints; ++j) {
    if (!(p[j].z() >= kMinDepthMm)) return false;
    const double s = std::sqrt(weight_ * target_->keypoints_weight[j]);
    Eigen::Map<Eigen::Vector2d>(residuals + 2 * j) =
        s * (camera_->Project<double>(p[j]) - target_->keypoints_px[j]);
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    const PoseJacobian& dp = model_->Jacobian(x);
    RowJacobian jac(jacobians[0], 2 * kNumJoints, kNumPoseParams);
    for (int j = 0; j < kNumJoints; ++j) {
      const double s = std::sqrt(weight_ * target_->keypoints_weight[j]);
      jac.middleRows<2>(2 * j) = s * camera_->ProjectJacobian(p[j]) * dp.middleRows<3>(3 * j);
    }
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
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Vector3d predicted =
        active ? Eigen::Vector3d(temporal_->previous_mm[j] +
                                 rho * (temporal_->previous_mm[j] - temporal_->before_previous_mm[j]))
               : p[j];
    Eigen::Map<Eigen::Vector3d>(residuals + 3 * j) = s * (p[j] - predicted);
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    RowJacobian jac(jacobians[0], 3 * kNumJoints, kNumPoseParams);
    if (active) {
      jac = s * model_->Jacobian(x);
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
