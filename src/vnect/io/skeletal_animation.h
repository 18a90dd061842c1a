#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/skeleton/skeleton_topology.h"

namespace vnect {

// A skeleton's rest pose in glTF's frame (right-handed, Y up, metres, the person facing +Z: the
// skeleton's camera-aligned T-pose turned by BvhFromCamera(), as the BVH's), standing on the floor:
// the pelvis at (0, its height above the ground, 0). What the glTF and VRM writers put in the
// joints' nodes, the mannequin's bind pose, and the rest pose VRM and VRM Animation require.
struct GltfRestPose {
  std::vector<Eigen::Vector3d> offsets_m;    // Each joint's rest offset in its parent's frame.
  std::vector<Eigen::Vector3d> positions_m;  // Each joint's rest position; the root's is below.
  Eigen::Vector3d root_m = Eigen::Vector3d::Zero();
};
GltfRestPose GltfRestPoseOf(const Skeleton& skeleton);
// The other way: the skeleton of `topology` whose rest offsets in glTF's frame are `offsets_m`
// (GltfRestPose::offsets_m, one per joint; the root's is ignored). Fails as
// Skeleton::FromRestOffsets.
StatusOr<Skeleton> SkeletonOfGltfRestOffsets(std::shared_ptr<const SkeletonTopology> topology,
                                             const std::vector<Eigen::Vector3d>& offsets_m);

// A skeleton's motion in glTF's frame, one sample per input frame: the root's translation and
// every joint's rotation relative to its parent (the root's in the output frame), so that a glTF
// node per joint with the rest offset as its translation and these rotations reproduces forward
// kinematics (skeleton/kinematics.h) exactly.
struct SkeletalAnimation {
  double frame_time_s = 1.0 / 30.0;
  int num_joints = 0;
  std::vector<Eigen::Vector3f> root_translation_m;  // One per frame.
  std::vector<Eigen::Quaternionf> rotations;        // Frame-major: frame f, joint j at f·num_joints + j.

  int frames() const { return static_cast<int>(root_translation_m.size()); }
};

// Whether `animation` can be written with `skeleton` as its rest pose: at least one frame, one
// rotation per joint of the skeleton a frame. Else kInvalidArgument.
Status CheckAnimationFits(const Skeleton& skeleton, const SkeletalAnimation& animation);

// Collects a stream of poses into a SkeletalAnimation, as the BVH writer treats them
// (io/bvh_writer.h): a tracked frame in its own floor frame (glTF's axes are the floor frame's: Y up
// along the floor's normal, right-handed), the frames before the first floor frame in that one,
// every frame in BvhFromCamera() (Y up, tilted with the camera) when no pose has a floor frame;
// an untracked frame repeats the last tracked pose in its frame (the rest pose at the camera
// origin before the first). Keeps about 500 bytes a frame (the joints' rotations as floats, the
// root and the frame's floor frame) until Build(), since the floor frame of the first frames is
// known only later. Thread-compatible.
class SkeletalAnimationRecorder {
 public:
  // `topology`: the joints the poses carry (SkeletonPose::extra_joint_rotations beyond the body).
  SkeletalAnimationRecorder(std::shared_ptr<const SkeletonTopology> topology, double frame_time_s);

  // Appends one frame. Fails on a tracked pose with a non-finite root or other joints than the
  // topology's.
  Status Add(const SkeletonPose& pose);
  // The frames so far, in glTF's frame.
  SkeletalAnimation Build() const;

 private:
  struct Frame {
    Eigen::Vector3d root_mm;  // Camera space.
    bool tracked = false;
    std::optional<Eigen::Isometry3d> world_from_camera;
  };
  std::shared_ptr<const SkeletonTopology> topology_;
  double frame_time_s_;
  std::vector<Frame> frames_;
  std::vector<Eigen::Quaternionf> rotations_;  // Camera space, frame-major, holds applied.
  Eigen::Vector3d held_root_mm_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Quaternionf> held_rotations_;
};

}  // namespace vnect
