#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/observation.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// Per-joint rotations θ of a skeleton, each relative to its parent's frame (index = joint id, one
// per joint of the skeleton's topology); the root's entry is camera_from_pelvis. Identity
// everywhere is the rest pose.
using JointRotations = std::vector<Eigen::Matrix3d>;
// Per-joint positions of a skeleton (index = joint id, one per joint of its topology), mm. The
// body's first 21 are what Joints3D holds (BodyJoints()).
using JointPositions = std::vector<Eigen::Vector3d>;

// The rest pose of `num_joints` joints (the body's 21 by default).
JointRotations IdentityRotations(int num_joints = kNumJoints);
// The body's joints (ids 0..20) of positions of any topology that begins with the body.
Joints3D BodyJoints(std::span<const Eigen::Vector3d> positions);

// Forward kinematics P^G(θ, d): joint positions in camera space (mm) for rotations θ (one per joint
// of the skeleton) and the root position d = root_in_cam (mm). p_root = d, p_child = p_joint +
// G_joint * rest_offset(child) with G_joint = G_parent * θ_joint. If `global_rotations` is not
// null it receives every G_joint.
JointPositions ForwardKinematics(const Skeleton& skeleton, const JointRotations& rotations,
                                 const Eigen::Vector3d& root_in_cam,
                                 JointRotations* global_rotations = nullptr);

// Rotations that point the skeleton's bones along the bones of `joints_mm` (one per joint of the
// skeleton, root-relative or global; only differences are used), parents first. A joint with one
// child gets the smallest rotation (no twist) that aligns that child's bone; a joint with several
// children (pelvis, neck, a hand with its fingers) gets the weighted least-squares rotation of its
// rigid group (Kabsch). Bones whose end joints are not `present` are skipped; a joint with no
// usable child keeps its reference orientation.
// With `reference` (local rotations, e.g. a previous solution), a one-child joint turns its
// reference orientation by the smallest rotation that aligns the bone, so the unobservable twist
// about the bone stays the reference's; without, the reference is the rest pose.
// The closed-form first-frame initialisation of the fitter, and the projection of filtered
// positions back onto the skeleton.
JointRotations AlignToPositions(const Skeleton& skeleton, std::span<const Eigen::Vector3d> joints_mm,
                                std::span<const bool> present,
                                const JointRotations* reference = nullptr);

}  // namespace vnect
