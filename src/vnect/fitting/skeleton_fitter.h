#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <ceres/loss_function.h>

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <Eigen/Core>

#include "vnect/core/status.h"
#include "vnect/fitting/cost_terms.h"
#include "vnect/fitting/near_plane_cost.h"
#include "vnect/fitting/pose_model.h"
#include "vnect/geometry/camera.h"
#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::fitting {

// The paper's weights (§4.2). Its units are not stated; see SkeletonFitterOptions for ours.
inline constexpr double kPaperIkWeight = 1.0;
inline constexpr double kPaperProjectionWeight = 44.0;
inline constexpr double kPaperSmoothnessWeight = 0.07;
inline constexpr double kPaperDepthWeight = 0.11;

struct SkeletonFitterOptions {
  // Weights of E_total = ω_IK E_IK + ω_proj E_proj + ω_smooth E_smooth + ω_depth E_depth, with
  // E_IK, E_smooth, E_depth in mm² and E_proj in px². >= 0. ω_IK and ω_proj are the paper's (1, 44).
  // The temporal weights are tuned on `vnect synth` data (docs/fitting.md): in mm and px the
  // paper's 0.07 and 0.11 damp the root's depth, which the image constrains only weakly (through
  // the person's apparent size), so strongly that the fit lags metres behind a person walking
  // towards the camera; the 1-Euro filters and the tracker's RootFilter do the smoothing instead.
  // Set kPaper*Weight to get the paper's energy (E_smooth stays root-relative, cost_terms.h).
  double ik_weight = kPaperIkWeight;
  double projection_weight = kPaperProjectionWeight;
  double smoothness_weight = 0.003;
  double depth_weight = 0.0;
  // Weight of the rotation prior (cost_terms.h, not in the paper), mm² per rad². >= 0. Small enough
  // that a 0.1 rad turn costs less than a 1 mm position error of one joint.
  double rotation_prior_weight = 100.0;
  // Weight of the near-plane barrier (near_plane_cost.h, not in the paper) per mm² that a joint
  // comes nearer the camera than kNearPlaneMm. >= 0. Strong enough to hold a hand raised to the
  // lens against its keypoint's pull (a few px per mm of depth there).
  double near_plane_weight = 1000.0;
  // Robust losses (not in the paper, which uses plain L2): a Huber loss per joint on E_proj and
  // E_IK with these scales, so that a gross outlier (a keypoint on the wrong limb) pulls with a
  // bounded force instead of dragging the whole body and its depth along. Residuals well below the
  // scale are unaffected. 0 = plain L2. px, mm; >= 0.
  double projection_robust_scale_px = 10.0;
  double ik_robust_scale_mm = 100.0;
  // Levenberg–Marquardt iterations per frame; > 0. Warm-started frames converge in a few; on the
  // shared clips 5 and 10 give the same accuracy (docs/fitting.md) and 5 halves the time.
  int max_iterations = 5;
  // The warm start (and the rotation prior's reference) turns each joint on from θ_t−1 by this
  // fraction of its last frame-to-frame rotation (a damped constant angular velocity); 0 starts
  // from θ_t−1. [0, 1]. From θ_t−1, 5 iterations did not catch up with a back flip's turn (warm
  // solve beyond max_mean_reprojection_px at frame 9, closed-form restart); the full step carries
  // the noise of the last two solves on, and 0.5 kept every clip's margin (docs/fitting.md).
  double warm_start_angular_velocity_fraction = 0.5;
  // Relative cost decrease below which a solve stops (Ceres' function_tolerance); > 0.
  double function_tolerance = 1e-7;
  // Tracking-failure detection: a warm-started solve whose mean re-projection error (weighted by
  // the keypoints' weights) exceeds this is replaced by a solve re-initialised from closed form,
  // if that one re-projects better (the temporal terms can carry a weakly observed depth away
  // after a jump in the input), px; > 0.
  double max_mean_reprojection_px = 25.0;
  // A timestamp gap longer than this ends the temporal terms and re-initialises from closed form,
  // µs; > 0.
  int64_t max_gap_us = 500'000;

  Status Validate() const;
};

// How the fit of one frame went (Ceres' Summary in small, STYLE.md rule 4).
struct FitSummary {
  bool initialized = false;  // This frame started from the closed-form initialisation.
  bool reinitialized = false;  // The warm-started solve failed and was replaced (see options).
  double mean_reprojection_px = 0.0;  // Over the joints, weighted by their keypoint weights.
  int iterations = 0;        // Levenberg–Marquardt iterations.
  // The weighted energy terms at the solution (ω · E, in the units of SkeletonFitterOptions; the
  // plain L2 values, before any robust loss).
  double ik_cost = 0.0;
  double projection_cost = 0.0;
  double smoothness_cost = 0.0;
  double depth_cost = 0.0;
  double rotation_prior_cost = 0.0;
  double pose_prior_cost = 0.0;
  double near_plane_cost = 0.0;
  double total_cost = 0.0;
  std::string termination;  // Ceres' termination type, e.g. "CONVERGENCE".
  int64_t time_us = 0;      // Wall time of Fit().

  // "init LM 4 it, E 1234.5 (ik 1.0e+02 proj ... ), CONVERGENCE, 210 us".
  std::string BriefReport() const;
};

struct FitResult {
  JointRotations rotations;               // θ_t (skeleton/kinematics.h).
  Eigen::Vector3d root_in_cam;            // d_t, mm.
  JointPositions joints_3d_global_mm;     // P^G_t(θ_t, d_t), camera space, mm.
  FitSummary summary;
};

// The kinematic skeleton fit of paper §4.2: per frame, Levenberg–Marquardt (Ceres) over the joint
// rotations θ and the root position d minimising E_total. The first frame (and the first after
// Reset() or a gap) starts from a closed-form pose: rotations aligning the skeleton's bones with
// P^L (AlignToPositions) and the root that best re-projects them (SolveRootPosition); later frames
// warm-start from the previous solution and add the temporal terms. One Ceres Problem is built at
// construction and reused every frame. Thread-compatible.
class SkeletonFitter {
 public:
  static StatusOr<std::unique_ptr<SkeletonFitter>> Create(const Skeleton& skeleton,
                                                          const PinholeCamera& camera,
                                                          const SkeletonFitterOptions& options);

  // Fits frame `timestamp_us` (strictly increasing between Reset()s); `target` has one entry per
  // joint of the skeleton's topology (else kInvalidArgument). Fails, keeping no state,
  // when the target cannot be initialised (fewer than 2 keypoints, root behind the camera); the
  // next frame then initialises again.
  StatusOr<FitResult> Fit(const FitTarget& target, int64_t timestamp_us);

  // Forgets the previous frames: the next Fit() initialises afresh.
  void Reset();
  // Replaces the skeleton by one of the same topology (e.g. after calibration) and resets.
  void SetSkeleton(const Skeleton& skeleton);
  const Skeleton& skeleton() const { return model_.skeleton(); }

 private:
  SkeletonFitter(const Skeleton& skeleton, const PinholeCamera& camera,
                 const SkeletonFitterOptions& options);
  // One solve from the current state (warm or closed-form start).
  StatusOr<FitResult> Solve(int64_t timestamp_us);
  // The warm start: θ_t−1 turned on by warm_start_angular_velocity_fraction of each joint's last
  // frame-to-frame rotation, scaled by Δt_t / Δt_t−1; θ_t−1 itself until two frames are fitted.
  JointRotations PredictedRotations(double dt_ratio) const;
  // Weighted energy of terms at x_.
  double TermCost(const ceres::CostFunction& term);
  template <typename Term>
  double TermCost(const std::vector<std::unique_ptr<Term>>& terms);

  SkeletonFitterOptions options_;
  PinholeCamera camera_;
  PoseModel model_;
  FitTarget target_;
  TemporalTarget temporal_;
  std::vector<std::unique_ptr<IkCost>> ik_costs_;                  // One per joint.
  std::vector<std::unique_ptr<ProjectionCost>> projection_costs_;  // One per joint.
  std::unique_ptr<ceres::LossFunction> ik_loss_, projection_loss_;  // Null: L2.
  SmoothnessCost smoothness_cost_;
  DepthCost depth_cost_;
  RotationPriorCost rotation_prior_cost_;
  PosePriorCost pose_prior_cost_;
  NearPlaneCost near_plane_cost_;
  ceres::Problem problem_;
  ceres::Solver::Options solver_options_;
  Eigen::VectorXd x_;  // Sized once: the Problem holds its data pointer.

  bool has_previous_ = false;
  int64_t previous_timestamp_us_ = 0;
  int64_t previous_dt_us_ = 0;  // 0 until two frames have been fitted.
  JointRotations previous_rotations_;
  // θ_t−2, for the constant-angular-velocity warm start; valid once previous_dt_us_ > 0.
  JointRotations before_previous_rotations_;
};

}  // namespace vnect::fitting
