#pragma once

#include <array>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/observation.h"
#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::fitting {

// The joints whose rotation moves something: every joint with children (16 of 21). Leaf joints
// (head top, hands, toes) keep the identity rotation.
inline constexpr int kNumRotatedJoints = 16;
// The fitter's parameter vector x: x[0..3) = d, the root in camera space (mm); then, for the i-th
// rotated joint j = RotatedJoint(i), x[3+3i .. 6+3i) = ω_j (radians), with θ_j = θ_ref,j · Exp(ω_j).
// Measuring θ from a reference (the previous frame's solution) keeps ω small and far from the
// singularity of the exponential map, and lets the solver work on a flat vector.
inline constexpr int kNumPoseParams = 3 + 3 * kNumRotatedJoints;

using PoseParams = Eigen::Matrix<double, kNumPoseParams, 1>;
// dP^G/dx: rows 3j..3j+2 are joint j's position.
using PoseJacobian = Eigen::Matrix<double, 3 * kNumJoints, kNumPoseParams, Eigen::RowMajor>;

// Joint id of the i-th rotated joint (parents first).
int RotatedJoint(int i);

// P^G(θ, d) of one skeleton as a function of x, with analytic derivatives. For a rotated joint j
// and a joint k below it: dp_k/dω_j = −[p_k − p_j]× G_j J_r(ω_j), with G_j joint j's global rotation
// and J_r the right Jacobian of SO(3); dp_k/dd = I. The last evaluation is cached, so the cost
// terms of one solver iteration share it. Thread-compatible.
class PoseModel {
 public:
  explicit PoseModel(const Skeleton& skeleton);

  void SetSkeleton(const Skeleton& skeleton);
  const Skeleton& skeleton() const { return skeleton_; }
  // The rotations θ_ref that ω is measured from.
  void SetReference(const JointRotations& reference);
  const JointRotations& reference() const { return reference_; }

  // Joint positions in camera space (mm) at x.
  const Joints3D& Positions(const double* x);
  // dP^G/dx at x.
  const PoseJacobian& Jacobian(const double* x);
  // θ at x (leaves: identity).
  JointRotations Rotations(const double* x) const;

 private:
  void Evaluate(const double* x, bool jacobian);

  Skeleton skeleton_;
  JointRotations reference_;
  // Below each rotated joint: the joints its rotation moves.
  std::array<std::array<int, kNumJoints>, kNumRotatedJoints> descendants_{};
  std::array<int, kNumRotatedJoints> num_descendants_{};

  PoseParams cached_x_;
  bool positions_valid_ = false;
  bool jacobian_valid_ = false;
  Joints3D positions_;
  PoseJacobian jacobian_;
};

}  // namespace vnect::fitting
