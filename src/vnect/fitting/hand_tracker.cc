#include "vnect/fitting/hand_tracker.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <glog/logging.h>

#include "vnect/core/joints.h"
#include "vnect/fitting/finger_limits.h"
#include "vnect/fitting/hand_observations.h"
#include "vnect/geometry/rotation.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect::fitting {

Status HandFitOptions::Validate() const {
  VNECT_RETURN_IF_ERROR(weights.Validate());
  if (!(min_score >= 0.0 && min_score <= 1.0)) {
    return InvalidArgumentError("hand fit min_score must be in [0, 1]");
  }
  if (!(relax_s > 0.0) || !std::isfinite(relax_s)) {
    return InvalidArgumentError("hand fit relax_s must be > 0");
  }
  if (!(max_wrist_offset > 0.0)) return InvalidArgumentError("hand fit max_wrist_offset must be > 0");
  if (calibration_frames < 0) return InvalidArgumentError("hand calibration_frames must be >= 0");
  return OkStatus();
}

namespace {

constexpr int kNumHandsJoints = kNumJoints + 2 * kNumHandJoints;
constexpr HandSide kSides[] = {HandSide::kRight, HandSide::kLeft};

int Index(HandSide side) { return side == HandSide::kRight ? 0 : 1; }
Joint WristOf(HandSide side) { return side == HandSide::kRight ? kRightWrist : kLeftWrist; }
Joint HandOf(HandSide side) { return side == HandSide::kRight ? kRightHand : kLeftHand; }
const std::optional<HandObservation>& HandIn(const Hands& hands, HandSide side) {
  return side == HandSide::kRight ? hands.right : hands.left;
}

// 0 → 0, 1 → 1 with zero slope at both ends (as the body's pose prior blends).
double SmoothStep(double s) { return s * s * (3.0 - 2.0 * s); }

Skeleton DefaultHands(const Skeleton& body) {
  return Skeleton::Default(body.HeightMm(), BodyWithHandsTopology()).value();  // Height is valid.
}

}  // namespace

StatusOr<std::unique_ptr<HandTracker>> HandTracker::Create(const HandFitOptions& options,
                                                           const Skeleton& body,
                                                           const OneEuroOptions& image_filter,
                                                           const OneEuroOptions& world_filter) {
  VNECT_RETURN_IF_ERROR(options.Validate().WithContext("hands"));
  VNECT_RETURN_IF_ERROR(image_filter.Validate());
  VNECT_RETURN_IF_ERROR(world_filter.Validate());
  if (body.num_joints() != kNumJoints) {
    return InvalidArgumentError("the hand fit needs the body skeleton of 21 joints");
  }
  return std::unique_ptr<HandTracker>(new HandTracker(options, body, image_filter, world_filter));
}

HandTracker::HandTracker(const HandFitOptions& options, const Skeleton& body,
                         const OneEuroOptions& image_filter, const OneEuroOptions& world_filter)
    : options_(options),
      body_(body),
      hand_bones_(DefaultHands(body)),
      skeleton_(hand_bones_),
      sides_{SideState(image_filter, world_filter), SideState(image_filter, world_filter)} {
  if (options.calibration_frames > 0) calibrator_.emplace(hand_bones_);
  RebuildSkeleton();
}

void HandTracker::RebuildSkeleton() {
  std::vector<Eigen::Vector3d> offsets = hand_bones_.rest_offsets();
  for (int j = 0; j < kNumJoints; ++j) {
    const bool calibrated_hand = (j == kRightHand && calibrated_side_[0]) ||
                                 (j == kLeftHand && calibrated_side_[1]);
    if (!calibrated_hand) offsets[j] = body_.rest_offset(j);
  }
  // Every offset comes from a valid skeleton of the same topology.
  skeleton_ = Skeleton::FromRestOffsets(BodyWithHandsTopology(), std::move(offsets)).value();
}

void HandTracker::SetBodySkeleton(const Skeleton& body) {
  body_ = body;
  if (!calibrated_side_[0] && !calibrated_side_[1]) hand_bones_ = DefaultHands(body);
  if (calibrator_.has_value() && calibrator_->frames() == 0) calibrator_.emplace(hand_bones_);
  RebuildSkeleton();
}

bool HandTracker::Seen(const std::optional<HandObservation>& hand) const {
  return hand.has_value() && hand->tracked && hand->score >= options_.min_score;
}

void HandTracker::AddCalibrationFrame(const Hands& hands, double scale) {
  std::vector<Eigen::Vector3d> joints(kNumHandsJoints, Eigen::Vector3d::Zero());
  std::array<bool, kNumHandsJoints> present{};
  for (HandSide side : kSides) {
    const std::optional<HandObservation>& hand = HandIn(hands, side);
    if (!Seen(hand)) continue;
    const HandPositions p = HandJointsFromLandmarks(hand->world_landmarks_mm);
    present[WristOf(side)] = true;  // At 0: the landmarks are relative to the wrist's.
    joints[HandOf(side)] = scale * p.hand;
    present[HandOf(side)] = true;
    for (int i = 0; i < kNumHandJoints; ++i) {
      joints[HandJointId(side, i)] = scale * p.joints[i];
      present[HandJointId(side, i)] = true;
    }
    ++calibration_seen_[Index(side)];
  }
  calibrator_->Add(joints, present);
}

void HandTracker::FinishCalibration() {
  StatusOr<Skeleton> calibrated = calibrator_->Build();
  calibrator_.reset();
  if (!calibrated.ok()) return;  // No frame: the defaults stay.
  hand_bones_ = *std::move(calibrated);
  for (HandSide side : kSides) calibrated_side_[Index(side)] = calibration_seen_[Index(side)] > 0;
  RebuildSkeleton();
}

void HandTracker::CalibrateFrom(std::span<const Observation> observations, double scale) {
  calibrator_.emplace(hand_bones_);
  calibration_seen_ = {};
  for (const Observation& observation : observations) {
    if (Seen(observation.hands.left) || Seen(observation.hands.right)) {
      AddCalibrationFrame(observation.hands, scale);
    }
  }
  if (calibrator_->frames() > 0) {
    FinishCalibration();
  } else {
    calibrator_.reset();
  }
}

void HandTracker::Reset() {
  for (SideState& side : sides_) {
    side.image_filter.Reset();
    side.world_filter.Reset();
    side.has_fit = false;
    side.ever_fitted = false;
    side.unseen_s = 0.0;
  }
  has_previous_ = false;
}

HandPose HandTracker::ProcessSide(HandSide side, const std::optional<HandObservation>& hand,
                                  const HandAnchor& anchor, const Eigen::Matrix3d& body_wrist,
                                  const PinholeCamera& camera, double scale, int64_t timestamp_us,
                                  double dt_s, bool* tracked) {
  SideState& state = sides_[Index(side)];
  *tracked = Seen(hand) && anchor.wrist_in_cam.z() > 1.0;
  if (*tracked) {
    const Eigen::Vector2d wrist_px = camera.UndistortPixel(hand->landmarks_px[0].head<2>());
    // The hand's length in the image, or its metric length at the wrist's depth where the hand
    // points at the camera and looks short (the shared video: 5-8 px).
    const double hand_px = std::max(
        HandImageLengthPx(*hand),
        camera.fx() * scale * (hand->world_landmarks_mm[9] - hand->world_landmarks_mm[0]).norm() /
            anchor.wrist_in_cam.z());
    const double offset_px = (camera.Project<double>(anchor.wrist_in_cam) - wrist_px).norm();
    *tracked = offset_px <= options_.max_wrist_offset * hand_px;
  }
  if (*tracked) {
    if (!state.has_fit) {
      state.image_filter.Reset();
      state.world_filter.Reset();
    }
    std::array<double, 2 * kNumHandLandmarks> image;
    std::array<double, 3 * kNumHandLandmarks> world;
    const auto& seen_mm = hand->world_landmarks_mm;
    const auto world_mm = CurlsBackwards(side, seen_mm) ? MirroredInDepth(seen_mm) : seen_mm;
    for (int k = 0; k < kNumHandLandmarks; ++k) {
      Eigen::Map<Eigen::Vector2d>(image.data() + 2 * k) =
          camera.UndistortPixel(hand->landmarks_px[k].head<2>());
      Eigen::Map<Eigen::Vector3d>(world.data() + 3 * k) = scale * (world_mm[k] - world_mm[0]);
    }
    state.image_filter.Filter(image, timestamp_us, image);
    state.world_filter.Filter(world, timestamp_us, world);
    HandLandmarks landmarks;
    for (int k = 0; k < kNumHandLandmarks; ++k) {
      landmarks.image_px[k] = Eigen::Map<const Eigen::Vector2d>(image.data() + 2 * k);
      landmarks.world_mm[k] = Eigen::Map<const Eigen::Vector3d>(world.data() + 3 * k);
    }
    const HandBones bones = HandBones::FromSkeleton(skeleton_, side);
    const HandFitWeights& weights = options_.weights;
    const auto from_closed_form = [&](HandFitSummary* summary) {
      return FitHand(side, bones, anchor, landmarks, camera, weights,
                     InitialHandPose(bones, anchor, landmarks), false, weights.initial_iterations,
                     summary);
    };
    if (!state.has_fit) {
      state.fitted = from_closed_form(&last_summary_);
    } else {
      state.fitted = FitHand(side, bones, anchor, landmarks, camera, weights, state.fitted, true,
                             weights.max_iterations, &last_summary_);
      // A hand turns fast (or the network's landmarks jump) and the warm solve ends in another
      // minimum: the closed-form start replaces it where it fits the landmarks better.
      const double bone_error_mm = std::sqrt(last_summary_.direction_cost /
                                             (weights.direction_weight * (kNumHandJoints + 1)));
      if (bone_error_mm > weights.restart_bone_error_mm) {
        HandFitSummary restarted_summary;
        const HandPose restarted = from_closed_form(&restarted_summary);
        const auto data_cost = [](const HandFitSummary& s) {
          return s.direction_cost + s.projection_cost + s.limit_cost + s.near_cost;
        };
        if (data_cost(restarted_summary) < data_cost(last_summary_)) {
          state.fitted = restarted;
          last_summary_ = restarted_summary;
        }
      }
    }
    state.has_fit = state.ever_fitted = true;
    state.unseen_s = 0.0;
    state.wrist_correction = body_wrist.transpose() * state.fitted.wrist;
    return state.fitted;
  }
  // Not seen: from the last fitted pose to the relaxed hand on the body's own wrist.
  state.has_fit = false;
  HandPose pose;
  pose.fingers = RelaxedHandPose(side);
  pose.wrist = body_wrist;
  if (!state.ever_fitted) return pose;
  state.unseen_s += dt_s;
  const double s = SmoothStep(std::clamp(state.unseen_s / options_.relax_s, 0.0, 1.0));
  for (int i = 0; i < kNumHandJoints; ++i) {
    const Eigen::Matrix3d& last = state.fitted.fingers[i];
    pose.fingers[i] = last * ExpSO3(s * LogSO3(last.transpose() * pose.fingers[i]));
  }
  pose.wrist = body_wrist * ExpSO3((1.0 - s) * LogSO3(state.wrist_correction));
  return pose;
}

void HandTracker::Apply(const Observation& observation, const JointRotations& body_rotations,
                        const Eigen::Vector3d& root_mm, const PinholeCamera& camera, double scale,
                        SkeletonPose* pose) {
  const int64_t t = observation.timestamp_us;
  const double dt_s = has_previous_ ? 1e-6 * static_cast<double>(t - previous_timestamp_us_) : 0.0;
  has_previous_ = true;
  previous_timestamp_us_ = t;
  if (calibrator_.has_value() && (Seen(observation.hands.left) || Seen(observation.hands.right))) {
    AddCalibrationFrame(observation.hands, scale);
    if (calibrator_->frames() >= options_.calibration_frames) FinishCalibration();
  }

  JointRotations body_global;
  const JointPositions body_positions =
      ForwardKinematics(body_, body_rotations, root_mm, &body_global);
  JointRotations rotations = IdentityRotations(skeleton_.num_joints());
  std::copy(body_rotations.begin(), body_rotations.end(), rotations.begin());
  // With one hand in view, MediaPipe's two hand regions (each from its own arm's landmarks) can
  // both land on it: the copy whose own arm's fitted wrist is farther from it is not this frame's.
  Hands hands = observation.hands;
  if (Seen(hands.right) && Seen(hands.left) && FoundTwice(*hands.right, *hands.left)) {
    const auto wrist_offset_px = [&](HandSide side) {
      const HandObservation& hand = *HandIn(hands, side);
      return (camera.Project<double>(body_positions[WristOf(side)]) -
              camera.UndistortPixel(hand.landmarks_px[0].head<2>()))
          .norm();
    };
    (wrist_offset_px(HandSide::kRight) <= wrist_offset_px(HandSide::kLeft) ? hands.left
                                                                             : hands.right)
        .reset();
  }
  HandsTracked tracked;
  for (HandSide side : kSides) {
    const Joint wrist = WristOf(side);
    const HandAnchor anchor{body_positions[wrist], body_global[kJointParent[wrist]]};
    bool seen = false;
    const HandPose hand = ProcessSide(side, HandIn(hands, side), anchor,
                                      body_rotations[wrist], camera, scale, t, dt_s, &seen);
    (side == HandSide::kRight ? tracked.right : tracked.left) = seen;
    rotations[wrist] = hand.wrist;
    for (int i = 0; i < kNumHandJoints; ++i) rotations[HandJointId(side, i)] = hand.fingers[i];
  }

  const JointPositions positions = ForwardKinematics(skeleton_, rotations, root_mm);
  pose->joints_3d_global_mm = BodyJoints(positions);
  for (int j = 0; j < kNumJoints; ++j) pose->joints_3d_mm[j] = positions[j] - root_mm;
  for (HandSide side : kSides) {
    pose->joint_rotations[WristOf(side)] = Eigen::Quaterniond(rotations[WristOf(side)]).normalized();
    if (pose->joints_3d_world_mm.has_value() && pose->world_from_camera.has_value()) {
      (*pose->joints_3d_world_mm)[HandOf(side)] = *pose->world_from_camera * positions[HandOf(side)];
    }
  }
  pose->extra_joints_3d_global_mm.assign(positions.begin() + kNumJoints, positions.end());
  pose->extra_joint_rotations.clear();
  for (int j = kNumJoints; j < skeleton_.num_joints(); ++j) {
    pose->extra_joint_rotations.push_back(Eigen::Quaterniond(rotations[j]).normalized());
  }
  pose->hands_tracked = tracked;
}

}  // namespace vnect::fitting
