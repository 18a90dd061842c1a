#pragma once

#include <span>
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
// that a bigger skeleton implies just as much too far); projecting each bone onto its direction in
// neighbouring frames (the estimator before this one) makes bones that turn fast too short (by
// cos of the angle the bone turns: 8 % on a dance clip, 30 % in a back flip, and a smaller
// skeleton is placed closer). Both estimates below are unbiased whatever the bones' rotation:
// * The noise variance of an observed bone vector along each camera axis is estimated from the
//   spread of the bone lengths (a rigid bone's length changes only by noise along the bone), one
//   level for all one-child bones (least squares, >= 0).
// * A bone of a one-child joint: E|b + n|² = |b|² + tr Σ_n for any orientation of b, so its
//   length is the root of the mean squared observed length less that variance (frames whose
//   length is an outlier, beyond 3 median absolute deviations, left out).
// * The rigid group of a joint with several children (pelvis: spine and hips; neck: head and
//   shoulders; a hand: its fingers): every pairwise distance of its four points is debiased in the same way (the
//   noise of the joint-to-child vectors fitted from their own spread, since the root has none in
//   root-relative P^L), classical multidimensional scaling turns the distances into the
//   children's offsets, and these are turned onto the mean of the frames' groups after rotating
//   each onto the base skeleton's (Kabsch), which gives them the base's orientation. That mean
//   alone is biased towards the base's shape.
// Bones never seen keep the base skeleton's. Frames are kept until Build(). Thread-compatible.
class SkeletonCalibrator {
 public:
  explicit SkeletonCalibrator(const Skeleton& base) : base_(base) {}

  // Adds one frame of root-relative 3D joints (mm, one per joint of the base skeleton's topology;
  // a body Joints3D for the body); joints with present[j] false are skipped.
  void Add(std::span<const Eigen::Vector3d> joints_mm, std::span<const bool> present);

  int frames() const { return static_cast<int>(frames_.size()); }

  // The calibrated skeleton. Fails if no frame was added.
  StatusOr<Skeleton> Build() const;

 private:
  struct Frame {
    std::vector<Eigen::Vector3d> joints_mm;
    std::vector<bool> present;
  };
  Skeleton base_;
  std::vector<Frame> frames_;
};

}  // namespace vnect
