#include "vnect/io/vrm_humanoid.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <utility>

#include "vnect/core/joints.h"
#include "vnect/skeleton/hand_topology.h"
#include "vnect/skeleton/humanoid_bones.h"

namespace vnect {

StatusOr<std::vector<VrmHumanBone>> VrmHumanoidOf(const SkeletonTopology& topology) {
  std::vector<VrmHumanBone> bones;
  std::string missing;
  for (const HumanoidBone& bone : kHumanoidBones) {
    std::string vrm_name(bone.unity_name);
    vrm_name[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(vrm_name[0])));
    const std::string_view joint_name = kJointName[bone.joint];
    const std::optional<int> joint = topology.Find(joint_name);
    if (joint.has_value()) {
      bones.push_back({vrm_name, *joint});
    } else if (std::find(kVrmRequiredBones.begin(), kVrmRequiredBones.end(), vrm_name) !=
               kVrmRequiredBones.end()) {
      missing += (missing.empty() ? "" : ", ") + vrm_name + " (joint " + std::string(joint_name) + ")";
    }
  }
  if (!missing.empty()) {
    return InvalidArgumentError("the skeleton lacks humanoid bones that VRM requires: " + missing);
  }
  // The fingers (optional in VRM) of a topology with hands (skeleton/hand_topology.h).
  for (const auto& [side, prefix] : {std::pair{"right", "r_"}, std::pair{"left", "l_"}}) {
    for (const HumanoidFingerBone& bone : kHumanoidFingerBones) {
      const std::optional<int> joint =
          topology.Find(std::string(prefix) + std::string(kHandJointName[bone.hand_joint]));
      if (joint.has_value()) bones.push_back({std::string(side) + std::string(bone.vrm_name), *joint});
    }
  }
  return bones;
}

tinygltf::Value VrmHumanoidJson(const std::vector<VrmHumanBone>& bones, const GltfJointNodes& joints) {
  tinygltf::Value::Object human_bones;
  for (const VrmHumanBone& bone : bones) {
    tinygltf::Value::Object node;
    node["node"] = tinygltf::Value(joints.nodes[bone.joint]);
    human_bones[bone.vrm_name] = tinygltf::Value(node);
  }
  tinygltf::Value::Object humanoid;
  humanoid["humanBones"] = tinygltf::Value(human_bones);
  return tinygltf::Value(humanoid);
}

}  // namespace vnect
