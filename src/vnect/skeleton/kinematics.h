#pragma once

#include <array>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/observation.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// Per-joint rotations θ of the skeleton, each relative to its parent's frame (index = joint id); the
// root's entry is camera_from_pelvis. Identity everywhere is the rest pose.
using JointRotations = std::array<Eigen::Matrix3d, kNumJoints>;

JointRotations IdentityRotations();

// Forward kinematics P^G(θ, d): joint positions in camera space (mm) for rotations θ and the root
// position d = root_in_cam (mm). p_root = d, p_child = p_joint + G_joint * rest_offset(child) with
// G_joint = G_parent * θ_joint. If `global_rotations` is not null it receives every G_joint.
Joints3D ForwardKinematics(const Skeleton& skeleton, const JointRotations& rotations,
                           const Eigen::Vector3d& root_in_cam,
                           JointRotations* global_rotations = nullptr);

// Rotations that point the skeleton's bones along the bones of `joints_mm` (root-relative or
// global; only differences are used), parents first. A joint with one child gets the smallest
// rotation (no twist) that aligns that child's bone; a joint with several children (pelvis, neck)
// gets the weighted least-squares rotation of its rigid group (Kabsch). Bones whose end joints are
// not `present` are skipped; a joint with no usable child keeps its reference orientation.
// With `reference` (local rotations, e.g. a previous solution), a one-child joint turns its
// reference orientation by the smallest rotation that aligns the bone, so the unobservable twist
// about the bone stays the reference's; without, the reference is the rest pose.
// The closed-form first-frame initialisation of the fitter, and the projection of filtered
// positions back onto the skeleton.
JointRotations AlignToPositions(const Skeleton& skeleton, const Joints3D& joints_mm,
                                const std::array<bool, kNumJoints>& present,
                                const JointRotations* reference = nullptr);

// The children of each joint in the tree, in joint-id order.
struct JointChildren {
  std::array<std::array<int, 3>, kNumJoints> child{};  // Valid entries: [0, count).
  std::array<int, kNumJoints> count{};
};
const JointChildren& Children();

}  // namespace vnect
