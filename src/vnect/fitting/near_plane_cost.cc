#include "vnect/fitting/near_plane_cost.h"

#include <cmath>

namespace vnect::fitting {

bool NearPlaneCost::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const double* x = parameters[0];
  const double s = std::sqrt(weight_);
  const JointPositions& p = model_->Positions(x);
  bool any_active = false;
  for (int j = 0; j < model_->num_joints(); ++j) {
    const double inside_mm = near_mm_ - p[j].z();
    residuals[j] = inside_mm > 0.0 ? s * inside_mm : 0.0;
    any_active |= inside_mm > 0.0;
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
    jac.setZero();
    if (any_active) {
      const PoseJacobian& dp = model_->Jacobian(x);
      for (int j = 0; j < model_->num_joints(); ++j) {
        if (near_mm_ - p[j].z() > 0.0) jac.row(j) = -s * dp.row(3 * j + 2);
      }
    }
  }
  return true;
}

}  // namespace vnect::fitting
