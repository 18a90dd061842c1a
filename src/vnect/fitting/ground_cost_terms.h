#pragma once

#include <Eigen/Core>

#include "vnect/core/ground.h"
#include "vnect/fitting/pose_cost_function.h"
#include "vnect/fitting/pose_model.h"

namespace vnect::fitting {

// The grounding terms of the foot-lock solve (foot_lock_solver.h), in the style of cost_terms.h:
// functions of the one parameter block x with analytic Jacobians, targets read through pointers
// at every evaluation so one Problem serves every frame, residuals scaled by sqrt(weight).

// E_lock = w ‖p_j − a‖² (mm²): a planted foot point held at its anchor a, where it was planted.
// `blend` in [0, 1] fades the term in and out (the weight is weight · blend).
class FootLockCost final : public PoseCostFunction {
 public:
  FootLockCost(PoseModel* model, int joint, const Eigen::Vector3d* anchor, const double* blend,
               double weight)
      : PoseCostFunction(3, model->num_params()),
        model_(model), joint_(joint), anchor_(anchor), blend_(blend), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  PoseModel* model_;
  int joint_;
  const Eigen::Vector3d* anchor_;
  const double* blend_;
  double weight_;
};

// E_floor = w max(0, h_min − h(p_j))² (mm²), h the height above the floor: a one-sided wall that
// keeps a foot point from sinking below the floor (h_min = 0 for toes; for ankles a fraction of
// their standing height, as a foot can roll onto its toes but not through the floor). Zero,
// with a zero Jacobian, above the wall, so it costs nothing while the foot is clear.
class FloorCost final : public PoseCostFunction {
 public:
  FloorCost(PoseModel* model, int joint, const GroundPlane* floor, const double* min_height_mm,
            double weight)
      : PoseCostFunction(1, model->num_params()),
        model_(model), joint_(joint), floor_(floor), min_height_mm_(min_height_mm), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  PoseModel* model_;
  int joint_;
  const GroundPlane* floor_;
  const double* min_height_mm_;
  double weight_;
};

// E_ray = w ‖(I − r̂ r̂ᵀ) p_j‖² (mm²), r̂ the unit direction from the camera centre (the origin of
// camera space) to where the joint was before the solve: the joint kept on its viewing ray, free
// to move along it. With no lens distortion (it is removed before the fit) that is the joint's
// place in the image, measured in mm at its depth: the solve may change how deep a knee is, not
// where it is drawn.
class ViewRayCost final : public PoseCostFunction {
 public:
  ViewRayCost(PoseModel* model, int joint, const Eigen::Vector3d* ray_point_mm, double weight)
      : PoseCostFunction(3, model->num_params()),
        model_(model), joint_(joint), ray_point_mm_(ray_point_mm), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  PoseModel* model_;
  int joint_;
  const Eigen::Vector3d* ray_point_mm_;  // Any point on the ray other than the camera centre.
  double weight_;
};

// E_root = Σ_axes ((d − d_prior)_axis / σ_axis)² (dimensionless, weight 1 per σ²): the root held
// near the filtered root, firmly across the image (σ_xy) and loosely in depth (σ_z), which the
// image constrains only through the person's size, so that planted feet can set the depth.
class RootPriorCost final : public PoseCostFunction {
 public:
  RootPriorCost(const PoseModel& model, const Eigen::Vector3d* root_prior_mm,
                const Eigen::Vector3d& sigma_mm)
      : PoseCostFunction(3, model.num_params()),
        root_prior_mm_(root_prior_mm), inverse_sigma_(sigma_mm.cwiseInverse()) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const Eigen::Vector3d* root_prior_mm_;
  Eigen::Vector3d inverse_sigma_;
};

}  // namespace vnect::fitting
