#include "vnect/fitting/skeleton_tracker.h"

#include <cmath>
#include <optional>

#include "vnect/core/stopwatch.h"
#include "vnect/fitting/hand_wrists.h"
#include "vnect/fitting/retarget.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect {

Status SkeletonTrackerOptions::Validate() const {
  if (!(vertical_fov_deg > 0.0 && vertical_fov_deg < 180.0)) {
    return InvalidArgumentError("vertical_fov_deg must be in (0, 180)");
  }
  if (!(person_height_mm > 0.0 && person_height_mm < 5000.0)) {
    return InvalidArgumentError("person_height_mm must be in (0, 5000)");
  }
  if (calibration_frames < 0) return InvalidArgumentError("calibration_frames must be >= 0");
  if (min_joints < 2 || min_joints > kNumJoints) {
    return InvalidArgumentError("min_joints must be in [2, 21]");
  }
  if (max_gap_us <= 0) return InvalidArgumentError("max_gap_us must be > 0");
  VNECT_RETURN_IF_ERROR(keypoints_filter.Validate().WithContext("keypoints_filter"));
  VNECT_RETURN_IF_ERROR(local_filter.Validate().WithContext("local_filter"));
  VNECT_RETURN_IF_ERROR(global_filter.Validate().WithContext("global_filter"));
  VNECT_RETURN_IF_ERROR(root_filter.Validate().WithContext("root_filter"));
  VNECT_RETURN_IF_ERROR(grounding.Validate());
  if (height_from_given_floor && !(grounding.enabled && grounding.given_floor.has_value())) {
    return InvalidArgumentError(
        "the height from the floor needs a given floor (the camera's height and pitch, or the "
        "camera file's floor) and grounding on");
  }
  VNECT_RETURN_IF_ERROR(pose_prior.Validate().WithContext("pose_prior"));
  VNECT_RETURN_IF_ERROR(hands.Validate());
  return fitter.Validate();
}

StatusOr<std::unique_ptr<SkeletonTracker>> SkeletonTracker::Create(
    const SkeletonTrackerOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  Skeleton skeleton = Skeleton::Normalized();
  if (options.skeleton.has_value()) {
    skeleton = *options.skeleton;
  } else {
    VNECT_ASSIGN_OR_RETURN(skeleton, Skeleton::Default(options.person_height_mm));
  }
  std::unique_ptr<SkeletonTracker> tracker(new SkeletonTracker(options, skeleton));
  if (options.grounding.enabled) {
    fitting::GroundingOptions grounding = options.grounding;
    grounding.measure_person_scale = options.height_from_given_floor;
    VNECT_ASSIGN_OR_RETURN(tracker->grounding_, fitting::GroundingStage::Create(skeleton, grounding));
  }
  if (options.hands.enabled) {
    VNECT_ASSIGN_OR_RETURN(tracker->hands_,
                           fitting::HandTracker::Create(options.hands, skeleton,
                                                        options.keypoints_filter,
                                                        options.local_filter));
  }
  if (options.camera.has_value()) {
    VNECT_ASSIGN_OR_RETURN(tracker->fitter_,
                           fitting::SkeletonFitter::Create(skeleton, *options.camera, options.fitter));
  }
  return tracker;
}

SkeletonTracker::SkeletonTracker(const SkeletonTrackerOptions& options, const Skeleton& skeleton)
    : options_(options),
      skeleton_(skeleton),
      camera_(options.camera),
      keypoints_filter_(options.keypoints_filter),
      local_filter_(options.local_filter),
      global_filter_(options.global_filter),
      root_filter_(options.root_filter),
      pose_prior_(options.pose_prior) {
  options_.fitter.max_gap_us = options.max_gap_us;
  if (options.calibration_frames > 0) calibrator_.emplace(skeleton);
}

void SkeletonTracker::Reset() {
  keypoints_filter_.Reset();
  local_filter_.Reset();
  global_filter_.Reset();
  root_filter_.Reset();
  pose_prior_.Reset();
  if (fitter_ != nullptr) fitter_->Reset();
  if (grounding_ != nullptr) grounding_->Reset();
  if (hands_ != nullptr) hands_->Reset();
  has_previous_ = false;
}

const Skeleton& SkeletonTracker::skeleton() const {
  return hands_ != nullptr ? hands_->skeleton() : skeleton_;
}

Status SkeletonTracker::EnsureCamera(const Observation& observation) {
  if (!camera_.has_value()) {
    VNECT_ASSIGN_OR_RETURN(camera_, PinholeCamera::FromVerticalFov(options_.vertical_fov_deg,
                                                                   observation.image_size.x(),
                                                                   observation.image_size.y()));
  }
  if (observation.image_size.x() != camera_->width() ||
      observation.image_size.y() != camera_->height()) {
    return InvalidArgumentError(
        "frame " + std::to_string(observation.frame) + ": image_size " +
        std::to_string(observation.image_size.x()) + "x" + std::to_string(observation.image_size.y()) +
        " does not match the camera's " + std::to_string(camera_->width()) + "x" +
        std::to_string(camera_->height()));
  }
  if (fitter_ == nullptr) {
    VNECT_ASSIGN_OR_RETURN(fitter_, fitting::SkeletonFitter::Create(skeleton_, *camera_,
                                                                    options_.fitter));
  }
  return OkStatus();
}

Status SkeletonTracker::UseSkeleton(const Skeleton& skeleton) {
  skeleton_ = skeleton;
  if (fitter_ != nullptr) fitter_->SetSkeleton(skeleton);
  if (grounding_ != nullptr) grounding_->SetSkeleton(skeleton);
  if (hands_ != nullptr) hands_->SetBodySkeleton(skeleton);
  Reset();
  return OkStatus();
}

void SkeletonTracker::ReplaceSkeletonMidStream(const Skeleton& skeleton) {
  skeleton_ = skeleton;
  fitter_->SetSkeleton(skeleton);
  if (grounding_ != nullptr) grounding_->SetSkeleton(skeleton);
  if (hands_ != nullptr) hands_->SetBodySkeleton(skeleton);
  global_filter_.Reset();
  root_filter_.Reset();
}

Status SkeletonTracker::RescaleToMeasuredHeight() {
  const std::optional<double> scale = grounding_->PersonScale();
  if (!scale.has_value()) return OkStatus();
  rescaled_to_floor_ = true;
  // P^L keeps its ratio to the skeleton (E_IK): scaled with it where it is used as is.
  if (observed_scale_.has_value()) *observed_scale_ *= *scale;
  VNECT_ASSIGN_OR_RETURN(const Skeleton scaled, skeleton_.ScaledToHeight(skeleton_.HeightMm() * *scale));
  ReplaceSkeletonMidStream(scaled);
  return OkStatus();
}

StatusOr<Skeleton> SkeletonTracker::FinishCalibration(const SkeletonCalibrator& calibrator,
                                                      double* observed_scale) const {
  VNECT_ASSIGN_OR_RETURN(Skeleton calibrated, calibrator.Build());
  *observed_scale = 1.0;
  if (options_.calibration_keeps_observed_scale) return calibrated;
  *observed_scale = options_.person_height_mm / calibrated.HeightMm();
  return calibrated.ScaledToHeight(options_.person_height_mm);
}

namespace {

Status CheckFinite(const Observation& observation) {
  for (int j = 0; j < kNumJoints; ++j) {
    const Keypoint2D& k = observation.keypoints_2d[j];
    if (!k.px.allFinite() || !std::isfinite(k.confidence) || !observation.joints_3d_mm[j].allFinite()) {
      return InvalidArgumentError("frame " + std::to_string(observation.frame) + ": joint '" +
                                  std::string(kJointName[j]) + "' has a non-finite value");
    }
  }
  for (const auto* hand : {&observation.hands.left, &observation.hands.right}) {
    if (!hand->has_value()) continue;
    for (int k = 0; k < kNumHandLandmarks; ++k) {
      if (!(*hand)->landmarks_px[k].allFinite() || !(*hand)->world_landmarks_mm[k].allFinite()) {
        return InvalidArgumentError("frame " + std::to_string(observation.frame) +
                                    ": a hand landmark has a non-finite value");
      }
    }
  }
  return OkStatus();
}

std::array<bool, kNumJoints> PresentJoints(const Observation& observation, int* count) {
  std::array<bool, kNumJoints> present;
  *count = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    present[j] = observation.keypoints_2d[j].confidence > 0.0;
    *count += present[j] ? 1 : 0;
  }
  return present;
}

// The joints that calibrate the skeleton: those the network sees. Its guesses for the others
// (legs outside the image) are not measurements of the person's bones.
std::array<bool, kNumJoints> SeenJoints(const Observation& observation,
                                        const std::array<bool, kNumJoints>& present,
                                        const fitting::PosePriorOptions& options) {
  const std::array<double, kNumJoints> observed = fitting::JointObservedness(observation, options);
  std::array<bool, kNumJoints> seen;
  for (int j = 0; j < kNumJoints; ++j) seen[j] = present[j] && observed[j] >= 0.5;
  return seen;
}

}  // namespace

Status SkeletonTracker::CalibrateFrom(std::span<const Observation> observations) {
  SkeletonCalibrator calibrator(skeleton_);
  for (const Observation& observation : observations) {
    VNECT_RETURN_IF_ERROR(CheckFinite(observation));
    int count = 0;
    const std::array<bool, kNumJoints> present = PresentJoints(observation, &count);
    if (count < options_.min_joints) continue;
    calibrator.Add(observation.joints_3d_mm, SeenJoints(observation, present, options_.pose_prior));
  }
  double observed_scale = 1.0;
  VNECT_ASSIGN_OR_RETURN(const Skeleton calibrated, FinishCalibration(calibrator, &observed_scale));
  calibrator_.reset();  // An explicit calibration replaces the streaming one.
  observed_scale_ = observed_scale;
  VNECT_RETURN_IF_ERROR(UseSkeleton(calibrated));
  if (hands_ != nullptr) hands_->CalibrateFrom(observations, observed_scale);
  return OkStatus();
}

StatusOr<SkeletonPose> SkeletonTracker::Process(const Observation& given) {
  VNECT_RETURN_IF_ERROR(CheckFinite(given));
  // With the fingers fitted, the hand network's wrists and knuckles replace the body network's
  // guesses where it sees the hands (hand_wrists.h); the body is fitted to `observation`.
  std::optional<Observation> with_hand_wrists;
  if (hands_ != nullptr) {
    with_hand_wrists = fitting::WithWristsFromHands(given, options_.hands.min_score,
                                                    options_.hands.max_wrist_offset);
  }
  const Observation& observation = with_hand_wrists.has_value() ? *with_hand_wrists : given;
  VNECT_RETURN_IF_ERROR(EnsureCamera(observation));
  SkeletonPose pose;
  pose.frame = observation.frame;
  pose.timestamp_us = observation.timestamp_us;

  if (has_previous_ && (observation.timestamp_us <= previous_timestamp_us_ ||
                        observation.timestamp_us - previous_timestamp_us_ > options_.max_gap_us)) {
    Reset();
  }
  int count = 0;
  const std::array<bool, kNumJoints> present = PresentJoints(observation, &count);
  if (count < options_.min_joints) {
    Reset();
    pose.state = TrackingState::kUntracked;
    return pose;
  }
  has_previous_ = true;
  previous_timestamp_us_ = observation.timestamp_us;

  // How much each joint is seen: what its data terms are weighted by, and the prior holds the rest.
  const fitting::PartialView& view = pose_prior_.Observe(observation);

  // 1-Euro on K_t and P^L_t (§4.2).
  const Keypoints2D keypoints = keypoints_filter_.Filter(observation.keypoints_2d, observation.timestamp_us);
  const Joints3D local = local_filter_.Filter(observation.joints_3d_mm, observation.timestamp_us, &present);

  if (calibrator_.has_value()) {
    // Unfiltered: low-passing each joint on its own shortens bones that turn.
    calibrator_->Add(observation.joints_3d_mm, SeenJoints(observation, present, options_.pose_prior));
    if (calibrator_->frames() >= options_.calibration_frames) {
      double observed_scale = 1.0;
      VNECT_ASSIGN_OR_RETURN(const Skeleton calibrated,
                             FinishCalibration(*calibrator_, &observed_scale));
      calibrator_.reset();
      observed_scale_ = observed_scale;
      ReplaceSkeletonMidStream(calibrated);
    }
  }

  // P^L at the calibrated skeleton's scale, or retargeted onto the default proportions; the fit.
  fitting::FitTarget target(skeleton_.num_joints());
  std::array<bool, kNumJoints> retargeted = present;
  if (observed_scale_.has_value()) {
    for (int j = 0; j < kNumJoints; ++j) target.joints_3d_mm[j] = *observed_scale_ * local[j];
  } else {
    const Joints3D joints = fitting::Retarget(skeleton_, local, present, &retargeted);
    std::copy(joints.begin(), joints.end(), target.joints_3d_mm.begin());
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const double confidence = present[j] ? observation.keypoints_2d[j].confidence : 0.0;
    target.keypoints_px[j] = camera_->UndistortPixel(keypoints[j].px);
    target.keypoints_weight[j] = confidence * view.data_scale[j];
    target.joints_3d_weight[j] = retargeted[j] ? confidence * view.data_scale[j] : 0.0;
  }
  target.prior = pose_prior_.Target();
  auto fit = fitter_->Fit(target, observation.timestamp_us);
  if (!fit.ok()) {
    // Not enough to initialise from: treat as a frame without a person.
    Reset();
    pose.state = TrackingState::kUntracked;
    return pose;
  }
  last_summary_ = fit->summary;
  pose_prior_.Remember(fit->rotations);

  // 1-Euro on the root-relative P^G_t − d_t and the constant-velocity RootFilter on d_t (the
  // root's depth is smoothed by a motion model, not by a lagging low-pass), then back onto the
  // rigid skeleton.
  Joints3D filtered;
  for (int j = 0; j < kNumJoints; ++j) filtered[j] = fit->joints_3d_global_mm[j] - fit->root_in_cam;
  filtered = global_filter_.Filter(filtered, observation.timestamp_us);
  const Eigen::Vector3d filtered_root = root_filter_.Filter(fit->root_in_cam, observation.timestamp_us);
  for (int j = 0; j < kNumJoints; ++j) filtered[j] += filtered_root;
  std::array<bool, kNumJoints> all;
  all.fill(true);
  JointRotations rotations = AlignToPositions(skeleton_, filtered, all, &fit->rotations);
  Eigen::Vector3d root = filtered[kRootJoint];
  if (grounding_ != nullptr) {
    // The floor, contacts and foot locks on the filtered pose: what is published keeps them.
    FootContacts seen;
    for (int i = 0; i < kNumFootPoints; ++i) seen[i] = view.observed[kFootJoints[i]] >= 0.5;
    fitting::GroundedPose grounded =
        grounding_->Process(rotations, root, observation.timestamp_us, seen);
    rotations = grounded.rotations;
    root = grounded.root_mm;
    pose.ground = grounded.ground;
    pose.contacts = grounded.contacts;
    pose.joints_3d_world_mm = grounded.joints_3d_world_mm;
    pose.world_from_camera = grounded.world_from_camera;
  }
  pose.state = TrackingState::kTracked;
  pose.joints_3d_global_mm = BodyJoints(ForwardKinematics(skeleton_, rotations, root));
  pose.root_mm = root;
  for (int j = 0; j < kNumJoints; ++j) {
    pose.joints_3d_mm[j] = pose.joints_3d_global_mm[j] - root;
    pose.joint_rotations[j] = Eigen::Quaterniond(rotations[j]).normalized();
  }
  if (hands_ != nullptr) {
    // The fingers on the finished body: the wrists' rotations and the hand joints.
    hands_->Apply(observation, rotations, root, *camera_, observed_scale_.value_or(1.0), &pose);
  }
  pose.joint_confidence = view.observed;
  pose.fit.iterations = fit->summary.iterations;
  pose.fit.cost = fit->summary.total_cost;
  pose.fit.time_us = fit->summary.time_us;
  // For the next frame, once this one's pose is made with the skeleton it was fitted with.
  if (options_.height_from_given_floor && !rescaled_to_floor_) {
    VNECT_RETURN_IF_ERROR(RescaleToMeasuredHeight());
  }
  return pose;
}

}  // namespace vnect
