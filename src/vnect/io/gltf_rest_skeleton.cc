#include "vnect/io/gltf_rest_skeleton.h"

#include <algorithm>
#include <memory>
#include <vector>

#include <tiny_gltf.h>

#include "vnect/io/skeletal_animation.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect {
namespace {

// The index of the node named `name`, or -1.
int FindNode(const tinygltf::Model& model, const std::string& name) {
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

StatusOr<Skeleton> ReadGltfRestSkeleton(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  if (!loader.LoadBinaryFromFile(&model, &error, &warning, path)) {
    return InvalidArgumentError(path + ": not a binary glTF (.glb, .vrma, .vrm): " + error);
  }
  // A file of a fit with hands has the fingers' nodes (the first of them stands for all).
  const std::shared_ptr<const SkeletonTopology>& topology =
      FindNode(model, "r_" + std::string(kHandJointName[0])) >= 0 ? BodyWithHandsTopology()
                                                                  : SkeletonTopology::Body();
  std::vector<int> nodes;
  for (int j = 0; j < topology->num_joints(); ++j) {
    const std::string& name = topology->name(j);
    const int node = FindNode(model, name);
    if (node < 0) {
      return InvalidArgumentError(path + ": no node '" + name +
                                  "': not a skeleton that vnect wrote (--gltf, --vrma)");
    }
    nodes.push_back(node);
  }
  std::vector<Eigen::Vector3d> offsets_m;
  for (int j = 0; j < topology->num_joints(); ++j) {
    const tinygltf::Node& node = model.nodes[nodes[j]];
    const std::string where = path + ": node '" + node.name + "'";
    const int parent = topology->parent(j);
    if (parent >= 0) {
      const std::vector<int>& siblings = model.nodes[nodes[parent]].children;
      if (std::find(siblings.begin(), siblings.end(), nodes[j]) == siblings.end()) {
        return InvalidArgumentError(where + " is not a child of '" + topology->name(parent) + "'");
      }
    }
    const bool turned = !node.rotation.empty() && node.rotation != std::vector<double>{0, 0, 0, 1};
    if (turned || !node.scale.empty() || !node.matrix.empty() || node.translation.size() != 3) {
      return InvalidArgumentError(where +
                                  " is not at rest (a translation only, as vnect writes joints)");
    }
    offsets_m.emplace_back(node.translation[0], node.translation[1], node.translation[2]);
  }
  StatusOr<Skeleton> skeleton = SkeletonOfGltfRestOffsets(topology, offsets_m);
  if (!skeleton.ok()) return skeleton.status().WithContext(path);
  return skeleton;
}

}  // namespace vnect
