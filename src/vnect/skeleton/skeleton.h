#pragma once

#include <array>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/status.h"

namespace vnect {

// The 21-joint kinematic skeleton S of the paper (§3, §4.2; tree and order in core/joints.h): the
// rest-pose offset of every joint from its parent. Rest pose and axes: camera space (x right, y
// down, z forward, mm) with the person standing upright, facing the camera (their front is −z, their
// right is −x), arms stretched sideways (T-pose). A joint's rotation turns the offsets of its
// children (as in BVH), so a joint with several children (pelvis, neck) carries them as one rigid
// group. Immutable value type.
class Skeleton {
 public:
  // The paper's training data are height-normalised so that the knee–neck height is 920 mm (§4.1).
  static constexpr double kNormalizedKneeNeckMm = 920.0;
  // The default person height (head top to the ground), mm.
  static constexpr double kDefaultPersonHeightMm = 1700.0;

  // Default human proportions, scaled so that HeightMm() == person_height_mm (in (0, 5000)).
  static StatusOr<Skeleton> Default(double person_height_mm = kDefaultPersonHeightMm);
  // The default proportions in the paper's normalisation: knee–neck height exactly 920 mm.
  static Skeleton Normalized();

  // A skeleton with the given rest offsets (joint_in_parent at rest, mm; the root's entry is
  // ignored and set to zero). Every non-root offset must be finite with length > 1 mm.
  static StatusOr<Skeleton> FromRestOffsets(const std::array<Eigen::Vector3d, kNumJoints>& offsets);

  // The same proportions scaled uniformly so that HeightMm() == person_height_mm.
  StatusOr<Skeleton> ScaledToHeight(double person_height_mm) const;

  // Offset of `joint` from its parent in the parent's frame at rest, mm; zero for the root.
  const Eigen::Vector3d& rest_offset(int joint) const { return rest_offsets_[joint]; }
  const std::array<Eigen::Vector3d, kNumJoints>& rest_offsets() const { return rest_offsets_; }
  // Length of the bone from `joint`'s parent to `joint`, mm; 0 for the root.
  double bone_length_mm(int joint) const { return rest_offsets_[joint].norm(); }

  // Rest-pose joint positions relative to the pelvis, mm.
  std::array<Eigen::Vector3d, kNumJoints> RestPositions() const;
  // Standing height: head top to the ground, where the ground lies below the lower ankle by the
  // ankle height of average anthropometry (kAnkleHeightFraction of the height).
  double HeightMm() const;
  // Vertical distance from the lower knee to the neck at rest, mm (the paper's normalisation).
  double KneeNeckMm() const;

  // Ankle (lateral malleolus) height over standing height, from anthropometric tables.
  static constexpr double kAnkleHeightFraction = 0.039;

 private:
  explicit Skeleton(const std::array<Eigen::Vector3d, kNumJoints>& offsets) : rest_offsets_(offsets) {}

  std::array<Eigen::Vector3d, kNumJoints> rest_offsets_;
};

}  // namespace vnect
