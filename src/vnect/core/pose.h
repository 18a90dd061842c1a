#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vnect/core/ground.h"
#include "vnect/core/observation.h"

namespace vnect {

// How the skeleton fit of one frame went (a "pose line"'s "fit" field).
struct FitStats {
  int iterations = 0;
  double cost = 0.0;     // Final E_total.
  int64_t time_us = 0;   // Wall time of the solve.
};

// Whether each hand's fingers follow this frame's hand landmarks; false: the hand is not seen and
// holds (or turns to) the relaxed pose (fitting/hand_tracker.h).
struct HandsTracked {
  bool left = false;
  bool right = false;
};

// The system's output for one frame: the fitted, filtered skeleton (paper §4.2: P^G_t, θ_t, d_t).
struct SkeletonPose {
  int64_t frame = 0;
  int64_t timestamp_us = 0;
  TrackingState state = TrackingState::kUntracked;  // kUntracked: the fields below are not set.
  Joints3D joints_3d_global_mm{};  // P^G in camera space (OpenCV axes), mm.
  Eigen::Vector3d root_mm = Eigen::Vector3d::Zero();  // d: the pelvis in camera space, mm.
  Joints3D joints_3d_mm{};         // P^G − d: root-relative, camera-aligned axes, mm.
  // θ: each joint's rotation relative to its parent's frame, applied to the rest pose of the
  // skeleton (identity everywhere = rest pose); index = joint id. The root's entry is its rotation
  // in camera space.
  std::array<Eigen::Quaterniond, kNumJoints> joint_rotations{};
  // The joints a skeleton's topology has beyond the body's 21 (ids 21.., e.g. the fingers of
  // skeleton/hand_topology.h), in id order: P^G and θ as above (index i is joint 21 + i). Empty for
  // the body topology. The body keeps its fixed-size fields: they are what the body network
  // emits, what every sink writes and what the filters and the grounding work on.
  std::vector<Eigen::Vector3d> extra_joints_3d_global_mm;
  std::vector<Eigen::Quaterniond> extra_joint_rotations;
  // Set with the hand joints of skeleton/hand_topology.h (a fit with hands on).
  std::optional<HandsTracked> hands_tracked;
  FitStats fit;
  // How much each fitted joint is observed, in [0, 1] (index = joint id): 1 where the network sees
  // it and the fit follows the network, 0 where a prior holds it (fitting/pose_prior.h). Set by
  // the tracker; absent for estimates that are not tracked.
  std::optional<std::array<double, kNumJoints>> joint_confidence;
  // Grounding (set by the tracker; absent for estimates that are not tracked, e.g. `fit --raw`).
  // The frame's floor; truth files carry the true floor with state kGiven.
  std::optional<GroundEstimate> ground;
  // Which foot points are planted this frame (kFootJoints order).
  std::optional<FootContacts> contacts;
  // P^G in the floor frame once the floor is known (geometry/floor_frame.h: Y up, origin on the
  // floor under the first tracked pelvis, X toward the camera's right), mm.
  std::optional<Joints3D> joints_3d_world_mm;
  // The floor frame from camera space, when joints_3d_world_mm is set (what BVH and VMC sinks
  // write in by default). Not in the pose line: joints_3d_world is.
  std::optional<Eigen::Isometry3d> world_from_camera;
  // Filled by `vnect run`, absent for `vnect fit`.
  std::optional<Keypoints2D> keypoints_2d;
  std::optional<BoundingBox> box;
};

}  // namespace vnect
