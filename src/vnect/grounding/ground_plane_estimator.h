#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/ground.h"
#include "vnect/core/observation.h"
#include "vnect/core/status.h"

namespace vnect {

struct GroundPlaneEstimatorOptions {
  // A foot point moving slower than this (its windowed speed, FootContactDetector) is a floor
  // candidate, mm/s; > 0. Fitted planted feet jitter at a median 0.55 m/s on noisy input,
  // swinging ones move at 1-4 m/s; the lowest_margin_mm test below drops most swinging feet.
  double still_speed_mm_per_s = 700.0;
  // Candidates must lie within this of the lower toe of the frame along the current up direction, so that a foot held still in the air (a held kick, sitting cross-legged) is not
  // taken for the floor, mm; > 0.
  double lowest_margin_mm = 80.0;
  // A sample this far from the plane is an outlier for the fit, mm; > 0.
  double inlier_distance_mm = 40.0;
  // The floor becomes "estimated" once this many candidate samples were seen over at least
  // min_duration_s; before that a provisional plane is given once min_provisional_samples exist.
  int min_samples = 90;
  double min_duration_s = 1.5;
  int min_provisional_samples = 20;
  // Weight of the up prior (the body's standing direction) against the candidates' scatter, mm²:
  // the normal follows the samples only along directions in which they spread by more than about
  // sqrt(12 · prior_variance) (a 2-D spread of planted feet), and the prior elsewhere, so feet
  // planted on one spot (taiji, squats) do not tilt the floor. > 0.
  double prior_variance_mm2 = 6000.0;
  // Once "estimated", the normal is regularised towards the normal it had then, with this weight
  // (mm², as prior_variance_mm2), instead of towards the body's up; 0: the body's up throughout.
  // Why (`vnect run` sets 60000, cnn_tracker_options.cc): on network output the toes wander in
  // depth along their viewing rays, and a plane refitted to more of them kept tilting (up to 8°
  // after "estimated" on real video) although the floor does not move; with this, the tilt changes
  // only as far as the planted toes spread over more than about sqrt(12 · weight) mm (a walk across
  // the room), while the offset keeps following them. >= 0.
  double estimated_prior_variance_mm2 = 0.0;
  // Samples kept (the oldest half is thinned when full); the fit runs every refit_interval frames.
  int max_samples = 4000;
  int refit_interval = 5;
  // A plane fitted afresh from the prior replaces the current one when it has this many times its
  // inliers and keeps at least half of them (GroundPlaneEstimator::Refit says why); >= 1.
  double refit_support_ratio = 1.5;

  Status Validate() const;
};

// Estimates the floor causally from the fitted feet (DESIGN.md "Ground plane"): foot points that
// are still and lowest in their frame are floor candidates; a robust plane fit (iteratively
// re-weighted, inliers within inlier_distance_mm) through them, regularised towards the body's
// standing up direction (the mean neck-over-ankles direction of frames with straight legs, within
// 50° of the image's up), gives the floor. The plane is the toe-joint plane (core/ground.h), so
// only toe joints are samples: ankles lowered by an estimated standing height biased the plane by
// half that estimate's error (34 mm too high on a dance clip, where it then held airborne feet).
// Refined as evidence accumulates; all past samples count, so the estimate settles instead of wandering.
// Thread-compatible.
class GroundPlaneEstimator {
 public:
  explicit GroundPlaneEstimator(const GroundPlaneEstimatorOptions& options);  // CHECKs Validate().

  // One frame: the fitted pose (camera space, mm) and the windowed speed of each foot point
  // (kFootJoints order, mm/s; only the toes' are used).
  void Add(const Joints3D& pose_in_cam, const std::array<double, kNumFootPoints>& speed_mm_per_s,
           int64_t timestamp_us);

  // The floor so far: kEstimating (with a provisional plane once there are enough samples) or
  // kEstimated.
  const GroundEstimate& estimate() const { return estimate_; }
  // The body's standing up direction so far (unit, camera space); −y before any upright,
  // straight-legged frame.
  Eigen::Vector3d UpPrior() const;

  void Reset();

 private:
  void Refit();
  // Four rounds of the inlier fit from `start`, regularised towards `prior`; none when fewer than
  // min_provisional_samples samples lie within inlier_distance_mm of a round's plane.
  std::optional<GroundPlane> FitFrom(GroundPlane start, const Eigen::Vector3d& prior,
                                     double prior_variance_mm2) const;
  // The same from the prior's normal at the samples' median height along it.
  std::optional<GroundPlane> FitFromPrior(const Eigen::Vector3d& prior,
                                          double prior_variance_mm2) const;
  // Whether `candidate` explains refit_support_ratio times the samples `current` does, and at
  // least half of those.
  bool Refines(const GroundPlane& candidate, const GroundPlane& current) const;

  GroundPlaneEstimatorOptions options_;
  std::vector<Eigen::Vector3d> samples_;  // Candidate sole points, camera space.
  int64_t total_samples_ = 0;
  Eigen::Vector3d up_sum_ = Eigen::Vector3d::Zero();
  bool has_first_sample_ = false;
  int64_t first_sample_us_ = 0;
  int64_t last_timestamp_us_ = 0;
  int frames_since_fit_ = 0;
  GroundEstimate estimate_;
  std::optional<Eigen::Vector3d> estimated_normal_;  // The normal when it became "estimated".
};

}  // namespace vnect
