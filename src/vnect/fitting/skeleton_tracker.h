#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "vnect/core/observation.h"
#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/filter/joints_filter.h"
#include "vnect/filter/one_euro_filter.h"
#include "vnect/fitting/grounding_stage.h"
#include "vnect/fitting/hand_tracker.h"
#include "vnect/fitting/pose_prior.h"
#include "vnect/fitting/root_filter.h"
#include "vnect/fitting/skeleton_fitter.h"
#include "vnect/geometry/camera.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/skeleton/skeleton_calibrator.h"

namespace vnect {

struct SkeletonTrackerOptions {
  // The camera. Unset: a pinhole camera with `vertical_fov_deg` over the first observation's
  // image_size (paper §4.2: 54° when the calibration is unknown).
  std::optional<PinholeCamera> camera;
  double vertical_fov_deg = PinholeCamera::kDefaultVerticalFovDeg;
  // The person's height, head top to floor, mm: scales the default skeleton (paper §3). (0, 5000).
  double person_height_mm = Skeleton::kDefaultPersonHeightMm;
  // The skeleton to fit. Unset: the default proportions at person_height_mm.
  std::optional<Skeleton> skeleton;
  // Frames of the stream (with a person) whose P^L calibrates the bone lengths (§3,
  // SkeletonCalibrator); 0 = off. The default skeleton is used until then and replaced once, at
  // that frame (the fit re-initialises). For files, calibrate up front with CalibrateFrom().
  int calibration_frames = 0;
  // Calibrated skeletons keep P^L's own metric scale (true: for estimators that predict metric
  // 3D, and for `vnect synth`), or are rescaled to person_height_mm (false: the person's height is
  // known, or the predictions are height-normalised such as VNect's, §3). The height sets the
  // overall scale only: proportions come from P^L, and E_IK uses P^L scaled by the same factor,
  // never retargeted (see skeleton_has_observed_scale_ below).
  bool calibration_keeps_observed_scale = true;
  // 1-Euro filters (§4.2): (f_cmin Hz, β) = (1.7, 0.3) on K_t, (0.8, 0.4) on P^L_t, (20, 0.4) on
  // P^G_t. β depends on the signal's unit, which the paper does not state. K_t is in pixels, β per
  // px/s. The 3D signals are in mm; per mm/s, β = 0.4 lifts the cutoff above 100 Hz at any limb
  // speed (no filtering), per m/s (β/1000 here) the P^L filter lags so much that the fit is worse
  // than its input. P^G keeps 0.4 per m/s; P^L uses 4 per m/s and f_cmin 2 Hz, tuned on
  // `vnect synth` data (docs/fitting.md). The speed that opens the K and P^L filters is
  // low-passed at 10 Hz, not the reference's 1 Hz: at 1 Hz it reaches a sudden whole-body motion's
  // speed with a time constant of 160 ms (5 frames at 30 fps), so a back flip's turn was half over
  // before the filters opened and its real acceleration was smoothed away. The P^G filter acts on
  // the root-relative pose only; the root d goes through root_filter (a constant-velocity Kalman
  // filter) instead, since a low-pass on the weakly observed depth trails a person walking towards
  // the camera.
  OneEuroOptions keypoints_filter{.min_cutoff_hz = 1.7, .beta = 0.3, .d_cutoff_hz = 10.0};
  OneEuroOptions local_filter{.min_cutoff_hz = 2.0, .beta = 4e-3, .d_cutoff_hz = 10.0};
  OneEuroOptions global_filter{.min_cutoff_hz = 20.0, .beta = 0.4e-3};
  fitting::RootFilterOptions root_filter;
  // A frame with fewer joints of confidence > 0 has no person: it outputs an untracked pose and
  // the next frame with a person re-initialises. >= 2.
  int min_joints = 6;
  // A timestamp gap longer than this resets the filters and the fit, µs; > 0.
  int64_t max_gap_us = 500'000;
  fitting::SkeletonFitterOptions fitter;
  // The ground plane, foot contacts and foot locking after the filters (fitting/grounding_stage.h).
  fitting::GroundingOptions grounding;
  // With a given floor (grounding.given_floor): the person's size is measured from it
  // (fitting/height_from_floor.h) and the skeleton rescaled to it once, when known (the fit
  // re-initialises, as at the end of a streaming calibration). person_height_mm is then only the
  // first guess.
  bool height_from_given_floor = false;
  // What holds the joints the network does not see (partial views: `--lower-body`).
  fitting::PosePriorOptions pose_prior;
  // The fingers (issue 9; fitting/hand_tracker.h): off by default, and then nothing of the body's
  // fit changes.
  fitting::HandFitOptions hands;

  Status Validate() const;
};

// The whole kinematic back end of paper §4.2, one frame at a time: 1-Euro filters on K_t and P^L_t
// → retargeting to the skeleton's bone lengths → skeleton fit (LM over θ, d) → 1-Euro filter on
// the root-relative P^G_t − d_t and a constant-velocity Kalman filter (RootFilter) on d_t, whose
// result is put back on the skeleton (AlignToPositions from the fitted rotations), so the output
// is always a rigid skeleton whose rotations and root reproduce joints_3d_global_mm exactly and
// whose bone lengths never change.
//
// Handles missing joints (confidence 0: they drop out of the filters and the energy), missing
// frames (timestamp gaps: the temporal terms account for the longer interval; gaps over
// max_gap_us reset), and frames with no person (untracked output, reset). Thread-compatible.
class SkeletonTracker {
 public:
  static StatusOr<std::unique_ptr<SkeletonTracker>> Create(const SkeletonTrackerOptions& options);

  // Processes one frame. Timestamps must strictly increase between Reset()s. Returns the fitted
  // pose (state kTracked), or state kUntracked for a frame without a person. Errors: an observation
  // with non-finite values or an image size that does not match the camera (INVALID_ARGUMENT).
  StatusOr<SkeletonPose> Process(const Observation& observation);

  // Forgets all temporal state (filters, warm start); keeps the skeleton.
  void Reset();

  // Calibrates the skeleton from the P^L of these frames (typically a file's first N), then
  // resets. Frames without a person are skipped; fails if none is left.
  Status CalibrateFrom(std::span<const Observation> observations);

  // The skeleton the poses are output with: the body's, or with hands on the body with both hands
  // (skeleton/hand_topology.h).
  const Skeleton& skeleton() const;
  // The fit summary of the last tracked frame.
  const fitting::FitSummary& last_fit_summary() const { return last_summary_; }

 private:
  explicit SkeletonTracker(const SkeletonTrackerOptions& options, const Skeleton& skeleton);
  Status EnsureCamera(const Observation& observation);
  Status UseSkeleton(const Skeleton& skeleton);
  // A new skeleton while tracking (the end of a streaming calibration, a height measured from the
  // floor): the fit, the grounding and the hands take it; the P^G and root filters start again.
  void ReplaceSkeletonMidStream(const Skeleton& skeleton);
  // The skeleton rescaled by the person's size measured on the given floor, once known.
  Status RescaleToMeasuredHeight();
  // The calibrated skeleton (rescaled unless calibration_keeps_observed_scale), and in
  // *observed_scale the factor that brings P^L to it.
  StatusOr<Skeleton> FinishCalibration(const SkeletonCalibrator& calibrator,
                                       double* observed_scale) const;

  SkeletonTrackerOptions options_;
  Skeleton skeleton_;
  std::optional<PinholeCamera> camera_;
  std::unique_ptr<fitting::SkeletonFitter> fitter_;
  Keypoints2DFilter keypoints_filter_;
  Joints3DFilter local_filter_;
  Joints3DFilter global_filter_;
  fitting::RootFilter root_filter_;
  fitting::PosePrior pose_prior_;
  std::optional<SkeletonCalibrator> calibrator_;  // While streaming calibration runs.
  // Set when the skeleton was calibrated from P^L: E_IK then uses P^L times this factor (1 at
  // P^L's own scale; person_height_mm over the calibrated height when rescaled), not retargeted.
  // Retargeting P^L to the bone lengths takes each bone's direction from noisy positions, and a
  // chain of noisy directions is shorter end to end than the true chain (E cos(error) < 1): the
  // fitted body came out 2-3 % too compact at P^L's scale and about 5 % with a given height, and
  // was placed that much too close. Retargeting stays only for the default proportions.
  std::optional<double> observed_scale_;
  std::unique_ptr<fitting::GroundingStage> grounding_;  // Null when grounding is off.
  bool rescaled_to_floor_ = false;  // height_from_given_floor: the measured height is applied.
  std::unique_ptr<fitting::HandTracker> hands_;          // Null when the hands are off.
  bool has_previous_ = false;
  int64_t previous_timestamp_us_ = 0;
  fitting::FitSummary last_summary_;
};

}  // namespace vnect
