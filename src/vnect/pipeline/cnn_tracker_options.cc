#include "vnect/pipeline/cnn_tracker_options.h"

#include <cmath>

namespace vnect {

StatusOr<Smoothing> ParseSmoothing(const std::string& name) {
  if (name == "smooth") return Smoothing::kSmooth;
  if (name == "responsive") return Smoothing::kResponsive;
  return InvalidArgumentError("--smoothing must be 'smooth' or 'responsive', not '" + name + "'");
}

SkeletonTrackerOptions CnnTrackerOptions(Smoothing smoothing) {
  SkeletonTrackerOptions options;
  // Planted feet are held on the floor by the legs alone (docs/fitting.md, "Grounding", "Foot
  // locks in `vnect run`"): the root and everything above the hips stay where the filters put
  // them (a loose root took every frame's leg noise, root jitter 13.9 vs 3.46 mm/frame² on the
  // shared video; a free pelvis and spine turned in depth, the upper body's jitter doubled on
  // taiji), nothing is carried over, a held foot is put on the floor along its viewing ray (where
  // the image sees it), and every joint stays on its own ray (the legs bend in depth, not across
  // the image). ω_lock 10, not `vnect fit`'s 100: a held foot still gives a little to its leg, so
  // a straight knee does not swing with each frame's hip noise (knee jitter, shared video: 14 at
  // 100, all joints 8.00 vs 8.85 mm/frame²; taiji 19.4 vs 20.0, unlocked 19.5), at 96 vs 98 % of
  // taiji's BVH frames on the grid.
  options.grounding.solver.root_sigma_mm = Eigen::Vector3d::Constant(0.1);
  options.grounding.solver.legs_only = true;
  options.grounding.solver.lock_weight = 10.0;
  options.grounding.feet_set_depth = false;
  options.grounding.anchors_on_rays = true;
  options.grounding.ray_anchor_follow_s = 0.1;
  options.grounding.solver.ray_weight = 100.0;
  options.grounding.only_seen_feet = true;
  // The floor's tilt held to its first estimate unless the planted toes spread over more than
  // about 0.85 m (ground_plane_estimator.h): the normal moved up to 8° after "estimated" on the
  // shared videos, < 1.4° with this (docs/fitting.md, "Grounding"). Held, it can be estimated
  // sooner (40 samples over 1 s, `vnect fit`: 90 over 1.5 s): feet are locked from frame 29 of the
  // shared video instead of 59, which puts its BVH's feet on the grid in 96 % of frames, not 91 %.
  options.grounding.estimator.estimated_prior_variance_mm2 = 60000.0;
  options.grounding.estimator.min_samples = 40;
  options.grounding.estimator.min_duration_s = 1.0;
  if (smoothing == Smoothing::kResponsive) return options;
  // Every filter is set here, also where the value equals today's tracker default: they were
  // tuned together on network output, and a re-tuning of the defaults on `vnect synth` data
  // must not move them. β is per unit of the signal: px/s for K_t, mm/s for the 3D signals.
  options.keypoints_filter = {.min_cutoff_hz = 1.7, .beta = 0.3};
  options.local_filter = {.min_cutoff_hz = 2.0, .beta = 2e-3, .d_cutoff_hz = 2.0};
  options.global_filter = {.min_cutoff_hz = 3.0, .beta = 2e-3};
  options.root_filter.acceleration_sigma = 3000.0;
  options.root_filter.measurement_sigma_xy_mm = 50.0;
  options.root_filter.measurement_sigma_z_mm = 1500.0;
  options.root_filter.initial_velocity_sigma_mm_per_s = 2000.0;
  return options;
}

StatusOr<Skeleton> BlazePoseSkeleton(double person_height_mm) {
  VNECT_ASSIGN_OR_RETURN(const Skeleton base, Skeleton::Default(person_height_mm));
  std::vector<Eigen::Vector3d> offsets = base.rest_offsets();
  // In the default's units (half the shoulder width is 165 mm before scaling).
  const double scale = std::abs(offsets[kRightShoulder].x()) / 165.0;
  offsets[kHead] = scale * Eigen::Vector3d(0.0, -190.0, -10.0);
  offsets[kHeadTop] = scale * Eigen::Vector3d(0.0, -115.0, 10.0);
  offsets[kRightShoulder].y() = 0.0;
  offsets[kLeftShoulder].y() = 0.0;
  VNECT_ASSIGN_OR_RETURN(const Skeleton shaped, base.WithRestOffsets(offsets));
  return shaped.ScaledToHeight(person_height_mm);
}

}  // namespace vnect
