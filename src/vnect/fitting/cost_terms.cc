#include "vnect/fitting/cost_terms.h"


#include <cmath>

namespace vnect::fitting {

namespace {

// The smallest depth a joint may have for the projection to be evaluated, mm.
constexpr double kMinDepthMm = 1.0;

}  // namespace

FitTarget::FitTarget(int num_joints)
    : joints_3d_mm(num_joints, Eigen::Vector3d::Zero()),
      joints_3d_weight(num_joints, 0.0),
      keypoints_px(num_joints, Eigen::Vector2d::Zero()),
      keypoints_weight(num_joints, 0.0),
      prior(num_joints) {}

bool IkCost::Evaluate(double const* const* parameters, double* residuals,
                      double** jacobians) const {
  const double* x = parameters[0];
  const Eigen::Vector3d& p = model_->Positions(x)[joint_];
  const Eigen::Map<const Eigen::Vector3d> root(x);
  const double s = std::sqrt(weight_ * target_->joints_3d_weight[joint_]);
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = s * ((p - root) - target_->joints_3d_mm[joint_]);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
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
      Jacobian(jacobians[0]).setZero();
    }
    return true;
  }
  const Eigen::Vector3d& p = model_->Positions(x)[joint_];
  if (!(p.z() >= kMinDepthMm)) return false;
  r = s * (camera_->Project<double>(p) - target_->keypoints_px[joint_]);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
    jac = s * camera_->ProjectJacobian(p) * model_->Jacobian(x).middleRows<3>(3 * joint_);
  }
  return true;
}

bool SmoothnessCost::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  const double* x = parameters[0];
  const bool active = temporal_->has_before_previous;
  const double s = active ? std::sqrt(weight_) : 0.0;
  const JointPositions& p = model_->Positions(x);
  const double rho = temporal_->dt_ratio;
  // Root-relative positions: the root's own motion is left to the tracker's RootFilter.
  const int root_joint = model_->skeleton().topology().root();
  const Eigen::Vector3d root = p[root_joint];
  for (int j = 0; j < model_->num_joints(); ++j) {
    const Eigen::Vector3d relative = p[j] - root;
    Eigen::Vector3d predicted = relative;
    if (active) {
      const Eigen::Vector3d previous = temporal_->previous_mm[j] - temporal_->previous_mm[root_joint];
      const Eigen::Vector3d before_previous =
          temporal_->before_previous_mm[j] - temporal_->before_previous_mm[root_joint];
      predicted = previous + rho * (previous - before_previous);
    }
    Eigen::Map<Eigen::Vector3d>(residuals + 3 * j) = s * (relative - predicted);
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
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
  const JointPositions& p = model_->Positions(x);
  for (int j = 0; j < model_->num_joints(); ++j) {
    residuals[j] = active ? s * (p[j].z() - temporal_->previous_mm[j].z()) : 0.0;
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
    if (active) {
      const PoseJacobian& dp = model_->Jacobian(x);
      for (int j = 0; j < model_->num_joints(); ++j) jac.row(j) = s * dp.row(3 * j + 2);
    } else {
      jac.setZero();
    }
  }
  return true;
}

bool RotationPriorCost::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  const double s = std::sqrt(weight_);
  for (int i = 0; i < num_residuals(); ++i) residuals[i] = s * parameters[0][3 + i];
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
    jac.setZero();
    jac.rightCols(num_residuals()).diagonal().setConstant(s);
  }
  return true;
}

}  // namespace vnect::fitting
