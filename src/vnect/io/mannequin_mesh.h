#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vnect/io/skeletal_animation.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// A triangle mesh skinned to a skeleton's joints, in the frame and units of its rest pose.
struct SkinnedMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<uint16_t> joints;  // One joint id per vertex, weight 1: every part is rigid.
  std::vector<uint32_t> indices;  // Triangles, counter-clockwise seen from outside.
};

// The project's mannequin, generated from the skeleton's bone lengths (no third-party asset): a
// capsule around every bone, from its parent joint to its joint, rigidly bound to the parent joint
// (whose rotation turns that bone, skeleton/kinematics.h); the capsules of leaf bones (head top,
// hands, toes) stay inside their bone, so the figure ends at the skeleton's height and its floor.
// Radii are fractions of the skeleton's height (a torso thicker than a forearm), so the figure keeps
// human proportions at any size. At `rest` (GltfRestPoseOf(skeleton)): the bind pose of the glTF and
// VRM writers.
SkinnedMesh MannequinMesh(const Skeleton& skeleton, const GltfRestPose& rest);

}  // namespace vnect
