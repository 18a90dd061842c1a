#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "vnect/core/hands.h"
#include "vnect/core/observation.h"
#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/filter/one_euro_filter.h"
#include "vnect/fitting/hand_fit.h"
#include "vnect/geometry/camera.h"
#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/skeleton/skeleton_calibrator.h"

namespace vnect::fitting {

struct HandFitOptions {
  // Fit the fingers: the tracker's skeleton becomes BodyWithHandsTopology() and every tracked pose
  // carries the hand joints (SkeletonPose::extra_*), relaxed where a hand is not seen. Off: the
  // body alone, exactly as without hands.
  bool enabled = false;
  HandFitWeights weights;
  // A hand is fitted when its landmarks are this frame's (HandObservation::tracked) with a
  // presence score at least this; MediaPipe gives landmarks from 0.5. [0, 1].
  double min_score = 0.5;
  // A hand whose wrist landmark lies farther from the body's fitted wrist (projected) than this
  // many hand lengths (wrist to middle finger MCP, in the image or metric at the wrist's depth,
  // whichever is longer) is not this arm's: not fitted this frame (a left/right mix-up, a hand of
  // someone else). > 0.
  double max_wrist_offset = 1.0;
  // A hand that stops being seen turns from its last fitted pose to the relaxed one (and its wrist
  // to the body's own wrist rotation) over this time, s; > 0.
  double relax_s = 0.5;
  // Frames with a seen hand whose world landmarks calibrate the hand bones (SkeletonCalibrator, as
  // the body's), after which they stay constant; 0: the default proportions, scaled with the body.
  // >= 0.
  int calibration_frames = 30;

  Status Validate() const;
};

// The fingers of one person over a stream (docs/fitting.md, "Fingers"): per hand, 1-Euro filters
// on the landmarks (the body's K_t and P^L_t settings: image landmarks as K_t, world landmarks
// relative to the wrist landmark as P^L_t), a warm-started FitHand() on the body's fitted forearm,
// the relaxed pose for a hand not seen, and the calibration of the hand bones. Thread-compatible.
class HandTracker {
 public:
  // `body` is the body skeleton the body's fit uses; `image_filter` and `world_filter` the
  // body's K_t and P^L_t filter settings.
  static StatusOr<std::unique_ptr<HandTracker>> Create(const HandFitOptions& options,
                                                       const Skeleton& body,
                                                       const OneEuroOptions& image_filter,
                                                       const OneEuroOptions& world_filter);

  // The skeleton the poses are output with: the body's bones (the hand joints' bones from the
  // wrist calibrated from the landmarks when calibrated) and the hands'.
  const Skeleton& skeleton() const { return skeleton_; }
  // The body skeleton changed (calibration): the hands keep their bones.
  void SetBodySkeleton(const Skeleton& body);

  // Calibrates the hand bones from these observations' hands (world landmarks times `scale`, the
  // factor that brings the body's P^L to its skeleton), ending any streaming calibration. No
  // change when no hand is seen in them.
  void CalibrateFrom(std::span<const Observation> observations, double scale);

  // Fits the hands of `observation` onto the body's pose (its local rotations and root, camera
  // space, as output) and writes them into `pose`: the wrists' rotations and the hand joints'
  // positions in joint_rotations / joints_3d_*, the hand joints (ids 21..60) in extra_*, and
  // hands_tracked. `scale` as in CalibrateFrom (streaming calibration uses it).
  void Apply(const Observation& observation, const JointRotations& body_rotations,
             const Eigen::Vector3d& root_mm, const PinholeCamera& camera, double scale,
             SkeletonPose* pose);

  // Forgets the stream (filters, warm starts, the last fitted poses); keeps the bones.
  void Reset();

  // The fit summary of the last fitted hand (right before left in a frame with both).
  const HandFitSummary& last_summary() const { return last_summary_; }

 private:
  struct SideState {
    SideState(const OneEuroOptions& image, const OneEuroOptions& world)
        : image_filter(2 * kNumHandLandmarks, image), world_filter(3 * kNumHandLandmarks, world) {}
    OneEuroFilterArray image_filter;
    OneEuroFilterArray world_filter;
    bool has_fit = false;           // `fitted` is the previous frame's solution.
    HandPose fitted;                // The last fitted pose.
    Eigen::Matrix3d wrist_correction = Eigen::Matrix3d::Identity();  // Body wrist⁻¹ · fitted wrist.
    bool ever_fitted = false;
    double unseen_s = 0.0;          // Since the hand was last fitted.
  };

  HandTracker(const HandFitOptions& options, const Skeleton& body, const OneEuroOptions& image_filter,
              const OneEuroOptions& world_filter);
  // The hand's rotations this frame: fitted to `hand` when it is seen, else towards the relaxed pose.
  HandPose ProcessSide(HandSide side, const std::optional<HandObservation>& hand,
                       const HandAnchor& anchor, const Eigen::Matrix3d& body_wrist,
                       const PinholeCamera& camera, double scale, int64_t timestamp_us, double dt_s,
                       bool* tracked);
  bool Seen(const std::optional<HandObservation>& hand) const;
  // Adds the seen hands of one observation to the calibrator.
  void AddCalibrationFrame(const Hands& hands, double scale);
  void FinishCalibration();
  void RebuildSkeleton();

  HandFitOptions options_;
  Skeleton body_;
  Skeleton hand_bones_;  // BodyWithHandsTopology(): where the hands' bones (and 17, 18) come from.
  Skeleton skeleton_;    // body_'s bones 0..20 except the hand joints', hand_bones_' others.
  std::array<bool, 2> calibrated_side_{};  // Whether hand_bones_' side was calibrated.
  std::optional<SkeletonCalibrator> calibrator_;  // While streaming calibration runs.
  std::array<int, 2> calibration_seen_{};
  std::array<SideState, 2> sides_;
  bool has_previous_ = false;
  int64_t previous_timestamp_us_ = 0;
  HandFitSummary last_summary_;
};

}  // namespace vnect::fitting
