#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

#include "vnect/core/status.h"
#include "vnect/io/gltf_model.h"
#include "vnect/skeleton/skeleton_topology.h"

namespace vnect {

// The humanoid bones VRM 1.0 requires of a model (VRMC_vrm 1.0, "Humanoid"), which a VRM Animation
// must carry too for any avatar to play it.
inline constexpr std::array<std::string_view, 15> kVrmRequiredBones = {
    "hips",          "spine",         "head",         "leftUpperLeg",  "leftLowerLeg",
    "leftFoot",      "rightUpperLeg", "rightLowerLeg", "rightFoot",    "leftUpperArm",
    "leftLowerArm",  "leftHand",      "rightUpperArm", "rightLowerArm", "rightHand"};

// One VRM humanoid bone and the skeleton joint whose node it is.
struct VrmHumanBone {
  std::string vrm_name;  // "hips", "rightUpperArm", …
  int joint = -1;
};

// The VRM humanoid of a skeleton topology, from the mapping of skeleton/humanoid_bones.h (the one
// table that says which joint drives which humanoid bone, for VMC as for VRM; VRM's names are its
// names with a lower-case first letter): every bone whose joint the topology has, found by the
// joint's name; and, for a topology with hands (skeleton/hand_topology.h), the 15 finger bones of
// each hand that table's kHumanoidFingerBones names (leftThumbMetacarpal … rightLittleDistal).
// Fails, naming them, when a bone VRM requires has no joint in `topology`.
StatusOr<std::vector<VrmHumanBone>> VrmHumanoidOf(const SkeletonTopology& topology);

// The `humanoid` object of VRMC_vrm and VRMC_vrm_animation: {"humanBones": {name: {"node": i}}}.
tinygltf::Value VrmHumanoidJson(const std::vector<VrmHumanBone>& bones, const GltfJointNodes& joints);

}  // namespace vnect
