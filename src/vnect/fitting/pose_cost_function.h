#pragma once

#include <ceres/cost_function.h>
#include <Eigen/Core>

namespace vnect::fitting {

// A Ceres cost function of the one parameter block x of a PoseModel (pose_model.h), whose sizes
// (x's length, the number of residuals) are set at construction from the skeleton's topology
// instead of at compile time, as ceres::SizedCostFunction would. The analytic Jacobians are
// checked by ceres::GradientChecker in the tests.
class PoseCostFunction : public ceres::CostFunction {
 protected:
  using JacobianMap =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

  PoseCostFunction(int num_residuals, int num_params) {
    set_num_residuals(num_residuals);
    mutable_parameter_block_sizes()->push_back(num_params);
  }
  int num_params() const { return parameter_block_sizes()[0]; }
  // Ceres' row-major d residuals / dx, for the Jacobian pointer it passes.
  JacobianMap Jacobian(double* jacobian) const {
    return JacobianMap(jacobian, num_residuals(), num_params());
  }
};

}  // namespace vnect::fitting
