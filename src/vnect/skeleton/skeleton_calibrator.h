#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/observation.h"
#include "vnect/core/status.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// Adapts the skeleton's proportions to the subject by averaging 3D predictions over the first
// frames (paper §3, "Skeleton Initialization"). Averaging noisy bone lengths directly would make
// every bone too long (E|b + n| > |b|: with 25–50 mm of noise per joint, 5–10 %, and the root depth
// that a bigger skeleton implies just as much too far), so neither estimate below takes a norm of
// a noisy vector:
// * A bone of a one-child joint: the mean over frames of the observed bone vector projected onto
//   its direction in the neighbouring frames (2 to kDirectionWindow frames away on both sides,
//   skipping the adjacent ones whose noise is correlated with this frame's). The projection is
//   linear in this frame's noise, so the noise averages out; for smooth motion the symmetric
//   window's direction matches this frame's to second order.
// * The rigid group of a joint with several children (pelvis: spine and hips; neck: head and
//   shoulders): each frame's group is rotated onto the base skeleton's (Kabsch) and the rotated
//   bone vectors are averaged, which is again linear in the noise.
// Bones never seen keep the base skeleton's. Frames are kept until Build(). Thread-compatible.
class SkeletonCalibrator {
 public:
  // Frames on each side whose bone directions are averaged (see above).
  static constexpr int kDirectionWindow = 4;

  explicit SkeletonCalibrator(const Skeleton& base) : base_(base) {}

  // Adds one frame of root-relative 3D joints (mm); joints with present[j] false are skipped.
  void Add(const Joints3D& joints_mm, const std::array<bool, kNumJoints>& present);

  int frames() const { return static_cast<int>(frames_.size()); }

  // The calibrated skeleton. Fails if no frame was added.
  StatusOr<Skeleton> Build() const;

 private:
  struct Frame {
    Joints3D joints_mm;
    std::array<bool, kNumJoints> present;
  };
  Skeleton base_;
  std::vector<Frame> frames_;
};

}  // namespace vnect
