#pragma once

#include <vector>

#include <Eigen/Core>

#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::fitting {

// dP^G/dx: rows 3k..3k+2 are joint k's position, one column per parameter.
using PoseJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// P^G(θ, d) of one skeleton as a function of the fitter's parameter vector x, with analytic
// derivatives, sized by the skeleton's topology at run time. The rotated joints are those whose
// rotation moves something: every joint with children, in the topology's parent-first order (16
// of the body's 21; leaves such as head top, toes and finger tips keep the identity). x[0..3) = d,
// the root in camera space (mm); then, for the i-th rotated joint j = RotatedJoint(i),
// x[3+3i .. 6+3i) = ω_j (radians), with θ_j = θ_ref,j · Exp(ω_j). Measuring θ from a reference
// (the previous frame's solution) keeps ω small and far from the singularity of the exponential
// map, and lets the solver work on a flat vector.
// For a rotated joint j and a joint k below it: dp_k/dω_j = −[p_k − p_j]× G_j J_r(ω_j), with G_j
// joint j's global rotation and J_r the right Jacobian of SO(3); dp_k/dd = I. The last evaluation
// is cached, so the cost terms of one solver iteration share it. Thread-compatible.
class PoseModel {
 public:
  explicit PoseModel(const Skeleton& skeleton);

  // Replaces the skeleton by one of the same topology (e.g. calibrated): the cost terms built on
  // this model are sized by it.
  void SetSkeleton(const Skeleton& skeleton);
  const Skeleton& skeleton() const { return skeleton_; }
  int num_joints() const { return skeleton_.num_joints(); }
  int num_rotated_joints() const { return static_cast<int>(rotated_joints_.size()); }
  // The length of x: 3 + 3 · num_rotated_joints().
  int num_params() const { return 3 + 3 * num_rotated_joints(); }
  // Joint id of the i-th rotated joint (parents first).
  int RotatedJoint(int i) const { return rotated_joints_[i]; }
  // Index among the rotated joints of `joint`, -1 for a leaf.
  int RotatedIndex(int joint) const { return rotated_index_[joint]; }

  // The rotations θ_ref that ω is measured from (one per joint).
  void SetReference(const JointRotations& reference);
  const JointRotations& reference() const { return reference_; }

  // Joint positions in camera space (mm) at x.
  const JointPositions& Positions(const double* x);
  // dP^G/dx at x.
  const PoseJacobian& Jacobian(const double* x);
  // θ at x (leaves: identity).
  JointRotations Rotations(const double* x) const;

 private:
  void Evaluate(const double* x, bool jacobian);

  Skeleton skeleton_;
  JointRotations reference_;
  std::vector<int> rotated_joints_;
  std::vector<int> rotated_index_;
  // Below each rotated joint: the joints its rotation moves.
  std::vector<std::vector<int>> descendants_;

  Eigen::VectorXd cached_x_;
  bool positions_valid_ = false;
  bool jacobian_valid_ = false;
  JointPositions positions_;
  JointRotations global_;
  PoseJacobian jacobian_;
};

}  // namespace vnect::fitting
