#pragma once

#include <array>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/observation.h"
#include "vnect/core/status.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// Adapts the skeleton's proportions to the subject by averaging 3D predictions over the first
// frames (paper §3, "Skeleton Initialization"). Bones of one-child joints get their mean observed
// length along the base skeleton's rest direction. The rigid groups of joints with several
// children (pelvis: spine and hips; neck: head and shoulders) get their mean observed shape: each
// frame's group is rotated onto the base skeleton's group (Kabsch) and the rotated bone vectors are
// averaged, which also keeps noise from lengthening those bones. Thread-compatible.
class SkeletonCalibrator {
 public:
  explicit SkeletonCalibrator(const Skeleton& base) : base_(base) {
    group_vector_sum_mm_.fill(Eigen::Vector3d::Zero());  // Eigen does not zero on construction.
  }

  // Adds one frame of root-relative 3D joints (mm); joints with present[j] false are skipped.
  void Add(const Joints3D& joints_mm, const std::array<bool, kNumJoints>& present);

  int frames() const { return frames_; }

  // The calibrated skeleton: every bone seen in at least one frame takes its average, the others
  // keep the base skeleton's. Fails if no frame was added.
  StatusOr<Skeleton> Build() const;

 private:
  Skeleton base_;
  int frames_ = 0;
  std::array<double, kNumJoints> length_sum_mm_{};
  std::array<Eigen::Vector3d, kNumJoints> group_vector_sum_mm_;  // For children in a group.
  std::array<int, kNumJoints> count_{};
};

}  // namespace vnect
