#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "vnect/core/joints.h"
#include "vnect/core/observation.h"
#include "vnect/core/pose.h"
#include "vnect/core/status.h"

namespace vnect {

// Per-frame pose error measures on a joint subset (default: the MPI-INF-3DHP 14-joint set of
// kEvalJoints, paper §5.2). Positions in mm; pred and truth in the same frame.

// Mean Euclidean distance over `joints`.
double MeanJointError(const Joints3D& pred, const Joints3D& truth,
                      std::span<const Joint> joints = kEvalJoints);

// Both poses with their own pelvis subtracted.
Joints3D RootRelative(const Joints3D& joints);

// `pred` aligned to `truth` over `joints` by the similarity transform (rotation, translation and
// uniform scale) that minimises the squared error [Umeyama 1991]; the result is the aligned pred.
Joints3D ProcrustesAligned(const Joints3D& pred, const Joints3D& truth,
                           std::span<const Joint> joints = kEvalJoints);

// Fraction of joints in `joints` whose error is strictly below threshold_mm.
double PckFraction(const Joints3D& pred, const Joints3D& truth, double threshold_mm,
                   std::span<const Joint> joints = kEvalJoints);

// How to evaluate a sequence.
struct EvalOptions {
  double pck_threshold_mm = 150.0;  // 3D PCK threshold (MPI-INF-3DHP: 150 mm), strict <.
  double auc_step_mm = 5.0;         // AUC: mean PCK over thresholds 0, step, ..., auc_max_mm.
  double auc_max_mm = 150.0;

  Status Validate() const;
};

// Results over a sequence. Position metrics are means over matched frames of per-frame means over
// the 14 evaluation joints. See docs/data_formats.md ("vnect eval") for the precise definitions.
struct SequenceMetrics {
  int truth_frames = 0;
  int matched_frames = 0;     // Truth frames with a tracked pred frame of the same number.
  int missing_frames = 0;     // Truth frames without one (not fatal; excluded from the means).
  int extra_pred_frames = 0;  // Pred frames whose number is not in the truth.
  std::vector<int64_t> missing_frame_numbers;

  double mpjpe_mm = 0;                // Global: camera space, no alignment.
  double root_relative_mpjpe_mm = 0;  // Both pelvises moved to the origin.
  double pa_mpjpe_mm = 0;             // After Procrustes alignment with scale.
  double pck = 0;                     // Root-relative 3D PCK at pck_threshold_mm, in [0, 1].
  double auc = 0;                     // Root-relative, mean PCK over the AUC thresholds, [0, 1].
  // Mean over interior frames t (t−1, t, t+1 all matched and consecutive) and the 14 joints of
  // ‖(p[t+1] − 2p[t] + p[t−1]) − (g[t+1] − 2g[t] + g[t−1])‖, camera space, mm/frame².
  double accel_error_mm_per_frame2 = 0;
  int accel_frames = 0;
  // Standard deviation over matched frames of each of the 20 bone lengths of pred (all 21 joints);
  // the mean and the max over bones, mm.
  double bone_length_std_mean_mm = 0;
  double bone_length_std_max_mm = 0;
  double root_depth_error_mm = 0;  // Mean |z_pred − z_truth| of the pelvis, camera space.
};

// Matches pred to truth by frame number. Fails if no frame matches (nothing to evaluate).
StatusOr<SequenceMetrics> EvaluateSequence(const std::vector<SkeletonPose>& pred,
                                           const std::vector<SkeletonPose>& truth,
                                           const EvalOptions& options = {});

}  // namespace vnect
