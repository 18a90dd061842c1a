#include "vnect/skeleton/skeleton_topology.h"

#include <unordered_set>
#include <utility>

#include "vnect/core/joints.h"

namespace vnect {

StatusOr<std::shared_ptr<const SkeletonTopology>> SkeletonTopology::Create(
    std::vector<JointSpec> joints, std::vector<int> parent_first) {
  const int n = static_cast<int>(joints.size());
  if (n == 0) return InvalidArgumentError("skeleton topology: no joints");
  int roots = 0;
  std::unordered_set<std::string> names;
  for (int j = 0; j < n; ++j) {
    const JointSpec& joint = joints[j];
    if (joint.name.empty()) {
      return InvalidArgumentError("skeleton topology: joint " + std::to_string(j) + " has no name");
    }
    if (!names.insert(joint.name).second) {
      return InvalidArgumentError("skeleton topology: two joints are named '" + joint.name + "'");
    }
    if (joint.parent < -1 || joint.parent >= n || joint.parent == j) {
      return InvalidArgumentError("skeleton topology: joint '" + joint.name +
                                  "' has an invalid parent " + std::to_string(joint.parent));
    }
    roots += joint.parent < 0 ? 1 : 0;
  }
  if (roots != 1) {
    return InvalidArgumentError("skeleton topology: needs exactly one root, has " +
                                std::to_string(roots));
  }
  // Every id once, each after its parent: this also rules out cycles (a joint on a cycle can never
  // follow its parent).
  if (static_cast<int>(parent_first.size()) != n) {
    return InvalidArgumentError("skeleton topology: the parent-first order must list every joint");
  }
  std::vector<bool> placed(n, false);
  for (int j : parent_first) {
    if (j < 0 || j >= n || placed[j]) {
      return InvalidArgumentError("skeleton topology: the parent-first order lists joint " +
                                  std::to_string(j) + " twice or does not exist");
    }
    const int parent = joints[j].parent;
    if (parent >= 0 && !placed[parent]) {
      return InvalidArgumentError("skeleton topology: joint '" + joints[j].name +
                                  "' comes before its parent '" + joints[parent].name + "'");
    }
    placed[j] = true;
  }
  return std::shared_ptr<const SkeletonTopology>(
      new SkeletonTopology(std::move(joints), std::move(parent_first)));
}

SkeletonTopology::SkeletonTopology(std::vector<JointSpec> joints, std::vector<int> parent_first)
    : joints_(std::move(joints)), parent_first_(std::move(parent_first)), children_(joints_.size()) {
  for (int j = 0; j < num_joints(); ++j) {
    if (joints_[j].parent < 0) {
      root_ = j;
    } else {
      children_[joints_[j].parent].push_back(j);
    }
  }
}

const std::shared_ptr<const SkeletonTopology>& SkeletonTopology::Body() {
  static const std::shared_ptr<const SkeletonTopology> body = [] {
    std::vector<JointSpec> joints;
    for (int j = 0; j < kNumJoints; ++j) {
      joints.push_back({std::string(kJointName[j]), kJointParent[j]});
    }
    std::vector<int> parent_first(kJointsParentFirst.begin(), kJointsParentFirst.end());
    // core/joints.h is a constant table; skeleton_topology_test checks that it is valid.
    return Create(std::move(joints), std::move(parent_first)).value();
  }();
  return body;
}

StatusOr<std::shared_ptr<const SkeletonTopology>> SkeletonTopology::WithJoints(
    const std::vector<JointSpec>& joints) const {
  std::vector<JointSpec> all = joints_;
  std::vector<int> parent_first = parent_first_;
  for (const JointSpec& joint : joints) {
    const int id = static_cast<int>(all.size());
    if (joint.parent < 0 || joint.parent >= id) {
      return InvalidArgumentError("skeleton topology: attached joint '" + joint.name +
                                  "' must hang from an existing joint");
    }
    all.push_back(joint);
    parent_first.push_back(id);
  }
  return Create(std::move(all), std::move(parent_first));
}

std::optional<int> SkeletonTopology::Find(std::string_view name) const {
  for (int j = 0; j < num_joints(); ++j) {
    if (joints_[j].name == name) return j;
  }
  return std::nullopt;
}

bool SkeletonTopology::IsAncestor(int ancestor, int joint) const {
  for (int k = parent(joint); k >= 0; k = parent(k)) {
    if (k == ancestor) return true;
  }
  return false;
}

}  // namespace vnect
