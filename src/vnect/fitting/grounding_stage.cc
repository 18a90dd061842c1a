#include "vnect/fitting/grounding_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vnect/geometry/floor_frame.h"

namespace vnect::fitting {
namespace {

// Bounds of an ankle's standing height above its toe joint, mm: a calibrated foot whose toe is
// level with (or above) the ankle would otherwise give the ankle no height at all.
constexpr double kMinAnkleStandingHeightMm = 20.0;
constexpr double kMaxAnkleStandingHeightMm = 150.0;

// Where the camera's ray through `point` (camera at the origin) meets the plane `height_mm`
// above the floor; the point moved along the floor's normal instead where that ray misses it
// (a ray parallel to the floor or a camera below that height).
Eigen::Vector3d OnFloorAlongRay(const Eigen::Vector3d& point, const GroundPlane& floor,
                                double height_mm) {
  const Eigen::Vector3d vertical = point - (floor.HeightMm(point) - height_mm) * floor.normal;
  const double norm = point.norm();
  if (norm < 1e-9) return vertical;
  const Eigen::Vector3d ray = point / norm;
  const double rise_per_mm = floor.normal.dot(ray);
  if (std::abs(rise_per_mm) < 1e-3) return vertical;
  const double distance_mm = (height_mm - floor.offset_mm) / rise_per_mm;
  return distance_mm > 0.0 ? Eigen::Vector3d(distance_mm * ray) : vertical;
}

}  // namespace

Status GroundingOptions::Validate() const {
  VNECT_RETURN_IF_ERROR(estimator.Validate().WithContext("ground estimator"));
  VNECT_RETURN_IF_ERROR(contacts.Validate().WithContext("foot contacts"));
  VNECT_RETURN_IF_ERROR(solver.Validate());
  if (!(blend_in_s >= 0.0)) return InvalidArgumentError("grounding blend_in_s must be >= 0");
  if (anchor_frames < 1) return InvalidArgumentError("grounding anchor_frames must be >= 1");
  if (!(release_distance_mm > 0.0)) {
    return InvalidArgumentError("grounding release_distance_mm must be > 0");
  }
  if (!(release_decay_s > 0.0) || !(release_lift_decay_s > 0.0)) {
    return InvalidArgumentError("grounding release_decay_s and release_lift_decay_s must be > 0");
  }
  if (!(root_correction_decay_s > 0.0)) {
    return InvalidArgumentError("grounding root_correction_decay_s must be > 0");
  }
  if (!(ray_anchor_follow_s >= 0.0) || !std::isfinite(ray_anchor_follow_s)) {
    return InvalidArgumentError("grounding ray_anchor_follow_s must be >= 0");
  }
  if (!(max_floor_push_mm > 0.0)) return InvalidArgumentError("grounding max_floor_push_mm must be > 0");
  if (!(ankle_floor_fraction >= 0.0 && ankle_floor_fraction <= 1.0)) {
    return InvalidArgumentError("grounding ankle_floor_fraction must be in [0, 1]");
  }
  if (given_floor.has_value() &&
      (!given_floor->normal.allFinite() || std::abs(given_floor->normal.norm() - 1.0) > 1e-6 ||
       !std::isfinite(given_floor->offset_mm))) {
    return InvalidArgumentError("the given floor must have a unit normal and a finite offset");
  }
  return OkStatus();
}

StatusOr<std::unique_ptr<GroundingStage>> GroundingStage::Create(const Skeleton& skeleton,
                                                                 const GroundingOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<FootLockSolver> solver,
                         FootLockSolver::Create(skeleton, options.solver));
  return std::unique_ptr<GroundingStage>(new GroundingStage(skeleton, options, std::move(solver)));
}

GroundingStage::GroundingStage(const Skeleton& skeleton, const GroundingOptions& options,
                               std::unique_ptr<FootLockSolver> solver)
    : options_(options),
      skeleton_(skeleton),
      solver_(std::move(solver)),
      estimator_(options.estimator),
      detector_(options.contacts) {
  UpdateStandingHeights();
}

void GroundingStage::UpdateStandingHeights() {
  for (int i = 0; i < kNumFootPoints; ++i) {
    const Joint joint = kFootJoints[i];
    const bool ankle = joint == kRightAnkle || joint == kLeftAnkle;
    // The toe hangs below its ankle by the toe bone's vertical rest offset (rest pose: y down).
    const Joint toe = joint == kRightAnkle ? kRightToe : kLeftToe;
    standing_height_mm_[i] =
        ankle ? std::clamp(skeleton_.rest_offset(toe).y(), kMinAnkleStandingHeightMm,
                           kMaxAnkleStandingHeightMm)
              : 0.0;
    min_height_mm_[i] = options_.ankle_floor_fraction * standing_height_mm_[i];
  }
}

void GroundingStage::Reset() {
  detector_.Reset();
  locks_.fill(Lock());
  root_correction_mm_.setZero();
  has_previous_ = false;
}

void GroundingStage::SetSkeleton(const Skeleton& skeleton) {
  skeleton_ = skeleton;
  solver_->SetSkeleton(skeleton);
  UpdateStandingHeights();
  Reset();
}

GroundEstimate GroundingStage::Ground() const {
  if (options_.given_floor.has_value()) return {GroundState::kGiven, options_.given_floor};
  return estimator_.estimate();
}

GroundedPose GroundingStage::Process(const JointRotations& rotations, const Eigen::Vector3d& root_mm,
                                     int64_t timestamp_us, const FootContacts& seen) {
  GroundedPose out;
  out.rotations = rotations;
  out.root_mm = root_mm;
  out.joints_3d_global_mm = BodyJoints(ForwardKinematics(skeleton_, rotations, root_mm));
  const Joints3D filtered = out.joints_3d_global_mm;  // A copy: the solve replaces out's.
  if (!world_origin_in_cam_.has_value()) world_origin_in_cam_ = root_mm;
  const double dt_s = has_previous_ ? (timestamp_us - previous_us_) * 1e-6 : 0.0;
  has_previous_ = true;
  previous_us_ = timestamp_us;

  std::array<double, kNumFootPoints> speeds = detector_.UpdateSpeeds(filtered, timestamp_us);
  const auto unseen = [&](int i) { return options_.only_seen_feet && !seen[i]; };
  // An unseen point is never still: no floor sample.
  for (int i = 0; i < kNumFootPoints; ++i) {
    if (unseen(i)) speeds[i] = std::numeric_limits<double>::infinity();
  }
  if (!options_.given_floor.has_value()) {
    estimator_.Add(filtered, speeds, timestamp_us);
  } else if (options_.measure_person_scale && !person_scale_.has_value()) {
    MeasurePersonScale(filtered, speeds, timestamp_us);
  }
  out.ground = Ground();
  if (out.ground.state == GroundState::kEstimating) {
    // No floor to stand on yet: the filtered pose as it is.
    return out;
  }
  const GroundPlane& floor = *out.ground.plane;
  out.contacts = detector_.Classify(filtered, floor);
  for (int i = 0; i < kNumFootPoints; ++i) {
    if (!unseen(i)) continue;
    detector_.Release(i);  // Its lock, if any, lets go as any released one does.
    out.contacts[i] = false;
  }
  if (options_.lock_feet) HoldFeet(filtered, floor, dt_s, &out);
  const Eigen::Isometry3d floor_from_camera = FloorFromCamera(floor, *world_origin_in_cam_);
  Joints3D world;
  for (int j = 0; j < kNumJoints; ++j) world[j] = floor_from_camera * out.joints_3d_global_mm[j];
  out.joints_3d_world_mm = world;
  out.world_from_camera = floor_from_camera;
  return out;
}

void GroundingStage::MeasurePersonScale(const Joints3D& filtered,
                                        const std::array<double, kNumFootPoints>& speeds,
                                        int64_t timestamp_us) {
  const GroundPlane& floor = *options_.given_floor;
  double lowest = std::numeric_limits<double>::infinity();
  for (int i : kToeFootPoints) lowest = std::min(lowest, floor.HeightMm(filtered[kFootJoints[i]]));
  for (int i : kToeFootPoints) {
    const Eigen::Vector3d& toe = filtered[kFootJoints[i]];
    if (!(speeds[i] < options_.estimator.still_speed_mm_per_s)) continue;
    if (floor.HeightMm(toe) > lowest + options_.estimator.lowest_margin_mm) continue;
    height_from_floor_.Add(floor, toe, timestamp_us);
  }
  person_scale_ = height_from_floor_.Scale();
}

void GroundingStage::HoldFeet(const Joints3D& filtered, const GroundPlane& floor, double dt_s,
                              GroundedPose* out) {
  FootLockTarget target;
  target.rotations = out->rotations;
  target.root_mm = out->root_mm;
  const Eigen::Vector3d root_mm = out->root_mm;
  target.floor = floor;
  target.min_height_mm = min_height_mm_;
  // Eigen leaves vectors uninitialised: an unlocked point's anchor (blend 0) still enters E_lock's
  // residual as 0 · (p − a), which is NaN for garbage a.
  target.anchors_mm.fill(Eigen::Vector3d::Zero());
  for (int i = 0; i < kNumFootPoints; ++i) {
    if (floor.HeightMm(filtered[kFootJoints[i]]) < min_height_mm_[i] - options_.max_floor_push_mm) {
      target.min_height_mm[i] = -std::numeric_limits<double>::infinity();
    }
  }
  bool any_held = false;  // The root correction is the feet's, not decaying.
  for (int i = 0; i < kNumFootPoints; ++i) {
    Lock& lock = locks_[i];
    const Eigen::Vector3d& point = filtered[kFootJoints[i]];
    if (lock.active && (point - lock.anchor).norm() > options_.release_distance_mm) {
      detector_.Release(i);
      out->contacts[i] = false;
    }
    if (!out->contacts[i]) {
      if (lock.active) {
        // Let go gradually: the target glides from where the point was held to the filtered foot.
        lock = Lock();
        lock.releasing = true;
        lock.release_offset = last_published_[kFootJoints[i]] - point;
        lock.release_s = dt_s;
      } else if (lock.releasing) {
        lock.release_s += dt_s;
        lock.releasing = lock.release_s < 3.0 * options_.release_decay_s;
      }
      if (lock.releasing) {
        const double lift_mm = lock.release_offset.dot(floor.normal);
        Eigen::Vector3d glide =
            point +
            std::exp(-lock.release_s / options_.release_decay_s) *
                (lock.release_offset - lift_mm * floor.normal) +
            std::exp(-lock.release_s / options_.release_lift_decay_s) * lift_mm * floor.normal;
        // Not into the floor: the filtered foot it glides to may be in it, and E_lock (as heavy
        // as E_floor) would then hold the point halfway down.
        const double below = target.min_height_mm[i] - floor.HeightMm(glide);
        if (below > 0.0) glide += below * floor.normal;
        target.anchors_mm[i] = glide;
        target.lock_blend[i] = 1.0;
      }
      continue;
    }
    const bool resumes = lock.releasing;
    lock.releasing = false;
    // On the floor at the point's standing height, under where the filtered foot is.
    const Eigen::Vector3d on_floor =
        point - (floor.HeightMm(point) - standing_height_mm_[i]) * floor.normal;
    if (!lock.active) {
      lock.active = true;
      if (resumes && options_.anchors_on_rays) {
        // The contact is back before the release ended: hold the point from where it was
        // published, fully, instead of dropping it to the filtered foot and drawing it in again.
        lock.anchor = last_published_[kFootJoints[i]];
        lock.frames = 1;
        lock.held_s = options_.blend_in_s;
      }
    } else {
      lock.held_s += dt_s;
    }
    if (options_.anchors_on_rays) {
      const Eigen::Vector3d on_ray = OnFloorAlongRay(point, floor, standing_height_mm_[i]);
      const double follow = lock.frames == 0 || options_.ray_anchor_follow_s == 0.0
                                ? 1.0
                                : 1.0 - std::exp(-dt_s / options_.ray_anchor_follow_s);
      lock.anchor += follow * (on_ray - lock.anchor);
      lock.frames = 1;
    } else if (lock.frames < options_.anchor_frames) {
      lock.anchor_sum += on_floor;
      ++lock.frames;
      lock.anchor = lock.anchor_sum / lock.frames;
    }
    // Averaged anchors are on the floor as it was when they were drawn; when its estimate moves (a
    // refit), they move with it. A lock drawn on a first floor 150 mm too high held its foot there
    // after the refit had found the floor, and the root with it (005_06 at the `half` noise: global
    // error 100 mm against 17 unlocked). Ray anchors follow the floor already, through on_ray.
    if (!options_.anchors_on_rays) {
      lock.anchor -= (floor.HeightMm(lock.anchor) - standing_height_mm_[i]) * floor.normal;
    }
    target.anchors_mm[i] = lock.anchor;
    target.lock_blend[i] =
        options_.blend_in_s > 0.0 ? std::min(1.0, (lock.held_s + dt_s) / options_.blend_in_s) : 1.0;
    any_held = true;
  }
  // The root correction the feet made carries over, fading while no foot holds it.
  const double decay = any_held ? 1.0 : std::exp(-dt_s / options_.root_correction_decay_s);
  target.root_prior_mm = root_mm + decay * root_correction_mm_;
  const FootLockResult result = solver_->Solve(target);
  out->rotations = result.rotations;
  out->root_mm = result.root_mm;
  out->joints_3d_global_mm = BodyJoints(result.joints_3d_global_mm);
  if (options_.feet_set_depth) root_correction_mm_ = result.root_mm - root_mm;
  last_published_ = out->joints_3d_global_mm;
}

}  // namespace vnect::fitting
