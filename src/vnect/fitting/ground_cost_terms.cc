#include "vnect/fitting/ground_cost_terms.h"

#include <cmath>

namespace vnect::fitting {

bool FootLockCost::Evaluate(double const* const* parameters, double* residuals,
                            double** jacobians) const {
  const double* x = parameters[0];
  const double s = std::sqrt(weight_ * *blend_);
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = s * (model_->Positions(x)[joint_] - *anchor_);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    Jacobian(jacobians[0]) = s * model_->Jacobian(x).middleRows<3>(3 * joint_);
  }
  return true;
}

bool FloorCost::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  const double* x = parameters[0];
  const double s = std::sqrt(weight_);
  const double depth_below_mm = *min_height_mm_ - floor_->HeightMm(model_->Positions(x)[joint_]);
  const bool active = depth_below_mm > 0.0;
  residuals[0] = active ? s * depth_below_mm : 0.0;
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
    if (active) {
      jac = -s * floor_->normal.transpose() * model_->Jacobian(x).middleRows<3>(3 * joint_);
    } else {
      jac.setZero();
    }
  }
  return true;
}

bool ViewRayCost::Evaluate(double const* const* parameters, double* residuals,
                           double** jacobians) const {
  const double* x = parameters[0];
  // A ray through the camera centre itself has no direction: no term then.
  const double s = ray_point_mm_->norm() > 1.0 ? std::sqrt(weight_) : 0.0;
  const Eigen::Vector3d ray = ray_point_mm_->normalized();
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - ray * ray.transpose();
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = s * across * model_->Positions(x)[joint_];
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    Jacobian(jacobians[0]) = s * across * model_->Jacobian(x).middleRows<3>(3 * joint_);
  }
  return true;
}

bool RootPriorCost::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> root(parameters[0]);
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = inverse_sigma_.cwiseProduct(root - *root_prior_mm_);
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
    jac.setZero();
    jac.leftCols<3>() = inverse_sigma_.asDiagonal();
  }
  return true;
}

}  // namespace vnect::fitting
