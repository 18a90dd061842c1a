#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vnect {

// A change of frame of reference: p_to = linear · p_from + translation, with `linear` orthogonal.
// det(linear) = +1 is a rigid motion (a rotation and a shift); det(linear) = −1 also swaps
// handedness, as going from camera space (right-handed) to Unity's left-handed axes does. Units are
// the caller's (the project's frames are in mm). Named by its frames, `to_from_from`, as the
// transforms of geometry/output_frames.h are (docs/architecture.md, "Frames of reference").
// Value type.
class FrameTransform {
 public:
  // The identity.
  FrameTransform() = default;
  // CHECKs that `linear` is orthogonal (to 1e-9) and that both are finite.
  explicit FrameTransform(const Eigen::Matrix3d& linear,
                          const Eigen::Vector3d& translation = Eigen::Vector3d::Zero());

  const Eigen::Matrix3d& linear() const { return linear_; }
  const Eigen::Vector3d& translation() const { return translation_; }
  // False when the transform swaps handedness (det(linear) = −1).
  bool PreservesHandedness() const { return linear_.determinant() > 0.0; }

  // A point of the `from` frame in the `to` frame.
  Eigen::Vector3d Point(const Eigen::Vector3d& p) const { return linear_ * p + translation_; }
  // A direction or offset (translation does not apply).
  Eigen::Vector3d Direction(const Eigen::Vector3d& v) const { return linear_ * v; }
  // The same physical rotation, written in the `to` frame's axes: linear · r · linearᵀ. Always a
  // proper rotation, even when the transform swaps handedness (e.g. p ↦ −p leaves r as it is).
  Eigen::Matrix3d Rotation(const Eigen::Matrix3d& r) const {
    return linear_ * r * linear_.transpose();
  }

  // from_from_to.
  FrameTransform Inverse() const;
  // Composition: a_from_b * b_from_c = a_from_c.
  FrameTransform operator*(const FrameTransform& b_from_c) const;

 private:
  Eigen::Matrix3d linear_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
};

}  // namespace vnect
