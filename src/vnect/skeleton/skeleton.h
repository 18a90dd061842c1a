#pragma once

#include <array>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/status.h"
#include "vnect/skeleton/skeleton_topology.h"

namespace vnect {

// The kinematic skeleton S of the paper (§3, §4.2): a topology (skeleton_topology.h; the 21-joint
// body of core/joints.h, or the body with more joints attached, e.g. the fingers of
// hand_topology.h) and the rest-pose offset of every joint from its parent. Every topology a
// skeleton has begins with the body's 21 joints, which define its height. Rest pose and axes: camera space (x right, y
// down, z forward, mm) with the person standing upright, facing the camera (their front is −z, their
// right is −x), arms stretched sideways (T-pose). A joint's rotation turns the offsets of its
// children (as in BVH), so a joint with several children (pelvis, neck) carries them as one rigid
// group. Immutable value type.
class Skeleton {
 public:
  // The paper's training data are height-normalised so that the knee–neck height is 920 mm (§4.1).
  static constexpr double kNormalizedKneeNeckMm = 920.0;
  // The default person height (head top to the ground), mm.
  static constexpr double kDefaultPersonHeightMm = 1700.0;

  // Default human proportions, scaled so that HeightMm() == person_height_mm (in (0, 5000)). The
  // body's offsets are this file's table; joints beyond it must be hand joints
  // (DefaultHandJointOffset), else kInvalidArgument.
  static StatusOr<Skeleton> Default(
      double person_height_mm = kDefaultPersonHeightMm,
      const std::shared_ptr<const SkeletonTopology>& topology = SkeletonTopology::Body());
  // The default body proportions in the paper's normalisation: knee–neck height exactly 920 mm.
  static Skeleton Normalized();

  // A skeleton with the given rest offsets (joint_in_parent at rest, mm, one per joint of
  // `topology`; the root's entry is ignored and set to zero). Every non-root offset must be
  // finite with length > 1 mm, and the topology must begin with the body's 21 joints.
  static StatusOr<Skeleton> FromRestOffsets(std::shared_ptr<const SkeletonTopology> topology,
                                            std::vector<Eigen::Vector3d> offsets);
  // The same for the body topology.
  static StatusOr<Skeleton> FromRestOffsets(const std::array<Eigen::Vector3d, kNumJoints>& offsets);
  // This skeleton's topology with other rest offsets (as FromRestOffsets).
  StatusOr<Skeleton> WithRestOffsets(std::vector<Eigen::Vector3d> offsets) const;

  // The same proportions scaled uniformly so that HeightMm() == person_height_mm.
  StatusOr<Skeleton> ScaledToHeight(double person_height_mm) const;

  // Offset of `joint` from its parent in the parent's frame at rest, mm; zero for the root.
  const Eigen::Vector3d& rest_offset(int joint) const { return rest_offsets_[joint]; }
  const std::vector<Eigen::Vector3d>& rest_offsets() const { return rest_offsets_; }
  const SkeletonTopology& topology() const { return *topology_; }
  const std::shared_ptr<const SkeletonTopology>& shared_topology() const { return topology_; }
  int num_joints() const { return topology_->num_joints(); }
  // Length of the bone from `joint`'s parent to `joint`, mm; 0 for the root.
  double bone_length_mm(int joint) const { return rest_offsets_[joint].norm(); }

  // Rest-pose joint positions relative to the pelvis, mm (index = joint id).
  std::vector<Eigen::Vector3d> RestPositions() const;
  // Standing height: head top to the ground, where the ground lies below the lower ankle by the
  // ankle height of average anthropometry (kAnkleHeightFraction of the height).
  double HeightMm() const;
  // Vertical distance from the lower knee to the neck at rest, mm (the paper's normalisation).
  double KneeNeckMm() const;

  // Ankle (lateral malleolus) height over standing height, from anthropometric tables.
  static constexpr double kAnkleHeightFraction = 0.039;

 private:
  Skeleton(std::shared_ptr<const SkeletonTopology> topology, std::vector<Eigen::Vector3d> offsets)
      : topology_(std::move(topology)), rest_offsets_(std::move(offsets)) {}

  std::shared_ptr<const SkeletonTopology> topology_;
  std::vector<Eigen::Vector3d> rest_offsets_;
};

}  // namespace vnect
