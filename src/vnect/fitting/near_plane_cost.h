#pragma once

#include "vnect/fitting/pose_cost_function.h"
#include "vnect/fitting/pose_model.h"

namespace vnect::fitting {

// How near the camera a fitted joint may come, mm: about a webcam's nearest focus. A webcam
// close-up's hand raised to the lens is that near; a joint nearer (or behind the camera) has no
// usable projection, and a millimetre of depth there is tens of pixels.
inline constexpr double kNearPlaneMm = 100.0;

// E_near = Σ_j max(0, z_near − z_j)² (mm²) over every joint, seen or not: a one-sided barrier that
// keeps the whole skeleton in front of the camera (issue 14: on a webcam close-up the network's 3D
// put a raised hand further forward than the head is from the lens). Zero, with a zero Jacobian,
// wherever every joint is at least z_near away, so it changes nothing for people a metre or more
// from the camera. Not in the paper.
class NearPlaneCost final : public PoseCostFunction {
 public:
  NearPlaneCost(PoseModel* model, double weight, double near_mm = kNearPlaneMm)
      : PoseCostFunction(model->num_joints(), model->num_params()),
        model_(model), weight_(weight), near_mm_(near_mm) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  PoseModel* model_;
  double weight_;   // mm⁻² scale of the barrier; >= 0.
  double near_mm_;  // z_near, mm.
};

}  // namespace vnect::fitting
