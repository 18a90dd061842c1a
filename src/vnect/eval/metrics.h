#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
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
  // Grounding, against the truth's floor, on the foot points (ankles, toes: kFootJoints). A true
  // foot point is in contact from frame t to t+1 when it moves less than contact_step_mm and is
  // at most contact_ankle_height_mm (ankles) / contact_toe_height_mm (toes) above the floor in t:
  // the rule of WHAM's and GVHMR's foot-skating measure (1 cm per frame at 30 fps; DESIGN.md).
  double contact_step_mm = 10.0;           // > 0.
  double contact_ankle_height_mm = 150.0;  // > 0.
  double contact_toe_height_mm = 80.0;     // > 0.
  double penetration_depth_mm = 30.0;  // A toe further below the floor than this is in it, >= 0.
  double airborne_height_mm = 100.0;   // A true foot point higher than this is in the air, >= 0.
  // A world-frame pose stands on its floor when its lowest foot point is within this of y = 0.
  double world_floor_tolerance_mm = 30.0;  // > 0.

  Status Validate() const;
};

// How pred's feet meet the truth's floor (docs/data_formats.md, "vnect eval"). Heights are
// above the truth's floor (GroundPlane::HeightMm), camera space.
struct GroundingMetrics {
  // Foot skating: the mean displacement ‖pred[t+1] − pred[t]‖ of the foot points over the
  // contact samples (point, t) of the truth (EvalOptions), mm/frame; the truth's own, and how many.
  int contact_samples = 0;
  double foot_skating_mm_per_frame = 0;
  double truth_foot_skating_mm_per_frame = 0;
  // Mean |h_pred − h_true| over the contact samples, mm.
  double planted_height_error_mm = 0;
  // Predicted toes more than penetration_depth_mm below the floor: as a fraction of the toe
  // samples (2 per matched frame), and of the matched frames with at least one such toe.
  double toe_penetration_fraction = 0;
  double toe_penetration_frame_fraction = 0;
  // Fraction of matched frames whose lowest true foot point is within world_floor_tolerance_mm
  // of the floor (how much of the clip stands on it: the reference for world_on_floor_fraction).
  double truth_on_floor_fraction = 0;

  // Pred's contact flags (only when pred has "contacts" in some matched frame): how many are
  // set, and how many of those while the true point is more than airborne_height_mm above the
  // floor (and their fraction of the set flags).
  bool has_contacts = false;
  int contact_flags = 0;
  int airborne_contact_flags = 0;
  double airborne_contact_fraction = 0;

  // Pred's own floor (only when some matched frame has a ground plane that is "estimated" or
  // "given"): at the last such frame, the angle between its normal and the truth's (degrees)
  // and its offset minus the truth's (mm); the largest angle between the normals of any two
  // frames from the first "estimated" one on (0 if never estimated).
  bool has_floor = false;
  double floor_normal_error_deg = 0;
  double floor_offset_error_mm = 0;
  double floor_normal_max_movement_deg = 0;

  // Pred's world joints (only when some matched frame has joints_3d_world): the fraction of
  // those frames whose lowest foot point has |y| <= world_floor_tolerance_mm (the BVH's feet on
  // the grid).
  int world_frames = 0;
  double world_on_floor_fraction = 0;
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
  // Pred's size over the truth's: StatureMm (eval/stature.h) of each one's root-relative joints
  // over the matched frames. It compares bone lengths, so it does not depend on the poses.
  double size_ratio = 0;
  // When every matched truth frame has a floor (a ground plane).
  std::optional<GroundingMetrics> grounding;
};

// Matches pred to truth by frame number. Fails if no frame matches (nothing to evaluate).
StatusOr<SequenceMetrics> EvaluateSequence(const std::vector<SkeletonPose>& pred,
                                           const std::vector<SkeletonPose>& truth,
                                           const EvalOptions& options = {});

}  // namespace vnect
