#pragma once

#include <vector>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/fitting/pose_cost_function.h"
#include "vnect/fitting/pose_model.h"
#include "vnect/fitting/pose_prior.h"
#include "vnect/geometry/camera.h"

namespace vnect::fitting {

// The per-frame measurements the energy of paper §4.2 compares P^G(θ, d) with, one entry per joint
// of the skeleton's topology (index = joint id: the body's 21 first, e.g. the fingers after them).
// A joint that nothing measures has weight 0.
struct FitTarget {
  // All zero, weights 0, for a topology of `num_joints` joints.
  explicit FitTarget(int num_joints = kNumJoints);
  int num_joints() const { return static_cast<int>(joints_3d_mm.size()); }

  // Retargeted P^L_t: root-relative, camera-aligned axes, mm.
  JointPositions joints_3d_mm;
  // Per-joint weight of the 3D term (the joint's confidence; 0 drops the joint).
  std::vector<double> joints_3d_weight;
  // K_t with lens distortion removed, pixels.
  std::vector<Eigen::Vector2d> keypoints_px;
  // Per-joint weight of the 2D term (the keypoint's confidence; 0 drops the joint).
  std::vector<double> keypoints_weight;
  // What holds the rotations the data above do not observe (pose_prior.h); weight 0: nothing.
  PosePriorTarget prior;
};

// The fitted poses of the frames before, for the temporal terms.
struct TemporalTarget {
  bool has_previous = false;         // P^G_{t−1} is known.
  bool has_before_previous = false;  // P^G_{t−2} is known (implies has_previous).
  JointPositions previous_mm;        // P^G_{t−1}, camera space (set with has_previous).
  JointPositions before_previous_mm; // P^G_{t−2} (set with has_before_previous).
  // Δt_t / Δt_{t−1}: 1 at a constant frame rate, 2 when one frame is missing.
  double dt_ratio = 1.0;
};

// Every term is a Ceres cost function of the one parameter block x (pose_model.h) with an analytic
// Jacobian, sized by the model's topology (pose_cost_function.h). Residuals are scaled by sqrt(weight · confidence), so that Ceres' cost 1/2 Σ r² is half
// the paper's weighted energy. Weights can be changed between solves (set_weight); the targets are
// read through pointers at every evaluation, so one Problem is reused for every frame.

// One joint's share of E_IK = Σ_j c_j ‖(P^G_j − d) − P^L_j‖² (mm²). A residual block per joint, so
// that a robust loss can act on each joint alone.
class IkCost final : public PoseCostFunction {
 public:
  IkCost(PoseModel* model, const FitTarget* target, int joint, double weight)
      : PoseCostFunction(3, model->num_params()),
        model_(model), target_(target), joint_(joint), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  void set_weight(double weight) { weight_ = weight; }

 private:
  PoseModel* model_;
  const FitTarget* target_;
  int joint_;
  double weight_;
};

// One joint's share of E_proj = Σ_j c_j ‖Π(P^G_j) − K_j‖² (px²), Π the pinhole projection. Fails
// the evaluation (so Ceres shrinks its step) if a joint with weight > 0 would lie less than 1 mm
// in front of the camera.
class ProjectionCost final : public PoseCostFunction {
 public:
  ProjectionCost(PoseModel* model, const PinholeCamera* camera, const FitTarget* target, int joint,
                 double weight)
      : PoseCostFunction(2, model->num_params()),
        model_(model), camera_(camera), target_(target), joint_(joint), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  void set_weight(double weight) { weight_ = weight; }

 private:
  PoseModel* model_;
  const PinholeCamera* camera_;
  const FitTarget* target_;
  int joint_;
  double weight_;
};

// E_smooth = Σ_j ‖Q_j,t − Q_j,t−1 − ρ (Q_j,t−1 − Q_j,t−2)‖² (mm²) with Q_j = P^G_j − d the
// root-relative positions: the acceleration, as the deviation from constant-velocity motion
// (ρ = Δt_t / Δt_t−1 handles missing frames). Zero until two previous frames exist. The paper
// puts it on P^G; on the root's depth, which the image constrains only weakly, that recursive
// prior is a barely damped second-order system that overshoots and trails a person who speeds up
// towards the camera by up to a metre (docs/fitting.md), so the root's motion is smoothed by the
// tracker's constant-velocity RootFilter instead, with a gain set by its measurement noise.
class SmoothnessCost final : public PoseCostFunction {
 public:
  SmoothnessCost(PoseModel* model, const TemporalTarget* temporal, double weight)
      : PoseCostFunction(3 * model->num_joints(), model->num_params()),
        model_(model), temporal_(temporal), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  void set_weight(double weight) { weight_ = weight; }

 private:
  PoseModel* model_;
  const TemporalTarget* temporal_;
  double weight_;
};

// E_depth = Σ_j ‖(z_j,t − z_j,t−1) / ρ‖² (mm²): the z-velocity per frame interval. Zero until a
// previous frame exists.
class DepthCost final : public PoseCostFunction {
 public:
  DepthCost(PoseModel* model, const TemporalTarget* temporal, double weight)
      : PoseCostFunction(model->num_joints(), model->num_params()),
        model_(model), temporal_(temporal), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  void set_weight(double weight) { weight_ = weight; }

 private:
  PoseModel* model_;
  const TemporalTarget* temporal_;
  double weight_;
};

// E_rot = Σ_j ‖ω_j‖² (rad²): how far each joint turns from its reference (the previous frame's
// rotation). Not in the paper: joint positions do not determine a bone's twist, and this small
// prior pins those unobservable directions to the previous frame instead of letting them drift,
// so joint angles (and BVH channels) stay continuous.
class RotationPriorCost final : public PoseCostFunction {
 public:
  RotationPriorCost(const PoseModel& model, double weight)
      : PoseCostFunction(3 * model.num_rotated_joints(), model.num_params()), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  void set_weight(double weight) { weight_ = weight; }

 private:
  double weight_;
};

}  // namespace vnect::fitting
