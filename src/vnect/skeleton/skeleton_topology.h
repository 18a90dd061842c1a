#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vnect/core/status.h"

namespace vnect {

// One joint of a topology: its name and its parent's id (-1 for the root).
struct JointSpec {
  std::string name;
  int parent = -1;
};

// The shape of a kinematic tree as data (docs/architecture.md, "The data model"): named joints with
// ids 0..n−1, each joint's parent, its children (any number, in id order) and an order in which
// every parent comes before its children. Body() is the 21 joints of core/joints.h with their ids,
// so every body index keeps its meaning; WithJoints() attaches subtrees (the fingers,
// skeleton/hand_topology.h) with the next ids. Immutable and shared (std::shared_ptr<const>): a
// Skeleton, a fit and a BVH file of the same person hold the same one.
class SkeletonTopology {
 public:
  // Checks that there is exactly one root, every parent is a valid id, the tree has no cycle, the
  // names are unique and non-empty and `parent_first` lists every id once with parents first.
  static StatusOr<std::shared_ptr<const SkeletonTopology>> Create(std::vector<JointSpec> joints,
                                                                 std::vector<int> parent_first);
  // The 21-joint body of core/joints.h (ids, names, parents and kJointsParentFirst).
  static const std::shared_ptr<const SkeletonTopology>& Body();

  // This topology with `joints` appended as ids num_joints(), num_joints() + 1, …: each parent is
  // a joint of this topology or one appended before it. The parent-first order is this one's
  // followed by the new joints in id order.
  StatusOr<std::shared_ptr<const SkeletonTopology>> WithJoints(
      const std::vector<JointSpec>& joints) const;

  int num_joints() const { return static_cast<int>(joints_.size()); }
  int root() const { return root_; }
  int parent(int joint) const { return joints_[joint].parent; }
  const std::string& name(int joint) const { return joints_[joint].name; }
  const std::vector<int>& children(int joint) const { return children_[joint]; }
  const std::vector<int>& parent_first() const { return parent_first_; }
  // The joint named `name`, if any.
  std::optional<int> Find(std::string_view name) const;
  // Whether `ancestor` lies on the path from `joint` to the root (a joint is not its own).
  bool IsAncestor(int ancestor, int joint) const;

 private:
  SkeletonTopology(std::vector<JointSpec> joints, std::vector<int> parent_first);

  std::vector<JointSpec> joints_;
  std::vector<int> parent_first_;
  std::vector<std::vector<int>> children_;
  int root_ = 0;
};

}  // namespace vnect
