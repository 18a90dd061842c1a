#include "vnect/io/skeletal_animation.h"

#include <string>
#include <utility>

#include "vnect/geometry/frame_transform.h"
#include "vnect/geometry/output_frames.h"

namespace vnect {
namespace {

constexpr double kMetresPerMm = 1e-3;

// glTF's rest axes from the skeleton's camera-aligned rest axes; fixed, whatever frame the root is
// written in (glTF's axes are BVH's: Y up, right-handed, the rest pose facing +Z).
const FrameTransform& GltfRestFromSkeletonRest() {
  static const FrameTransform gltf_rest_from_skeleton_rest = BvhFromCamera();
  return gltf_rest_from_skeleton_rest;
}

}  // namespace

GltfRestPose GltfRestPoseOf(const Skeleton& skeleton) {
  const FrameTransform& rest = GltfRestFromSkeletonRest();
  const std::vector<Eigen::Vector3d> positions = skeleton.RestPositions();
  GltfRestPose pose;
  // The ground lies HeightMm() below the head top (skeleton.h); y points down in camera axes.
  const double pelvis_height_mm = skeleton.HeightMm() + positions[kHeadTop].y();
  pose.root_m = Eigen::Vector3d(0.0, pelvis_height_mm * kMetresPerMm, 0.0);
  for (int j = 0; j < skeleton.num_joints(); ++j) {
    pose.offsets_m.push_back(rest.Direction(skeleton.rest_offset(j)) * kMetresPerMm);
    pose.positions_m.push_back(pose.root_m + rest.Direction(positions[j]) * kMetresPerMm);
  }
  return pose;
}

StatusOr<Skeleton> SkeletonOfGltfRestOffsets(std::shared_ptr<const SkeletonTopology> topology,
                                             const std::vector<Eigen::Vector3d>& offsets_m) {
  const FrameTransform skeleton_rest_from_gltf_rest = GltfRestFromSkeletonRest().Inverse();
  std::vector<Eigen::Vector3d> offsets_mm;
  for (const Eigen::Vector3d& offset : offsets_m) {
    offsets_mm.push_back(skeleton_rest_from_gltf_rest.Direction(offset) / kMetresPerMm);
  }
  return Skeleton::FromRestOffsets(std::move(topology), std::move(offsets_mm));
}

Status CheckAnimationFits(const Skeleton& skeleton, const SkeletalAnimation& animation) {
  if (animation.frames() == 0) return InvalidArgumentError("no frame was written");
  if (animation.num_joints != skeleton.num_joints() ||
      animation.rotations.size() != static_cast<size_t>(animation.frames()) * animation.num_joints) {
    return InvalidArgumentError("the skeleton's joints are not those of the frames");
  }
  return OkStatus();
}

SkeletalAnimationRecorder::SkeletalAnimationRecorder(
    std::shared_ptr<const SkeletonTopology> topology, double frame_time_s)
    : topology_(std::move(topology)),
      frame_time_s_(frame_time_s),
      held_rotations_(topology_->num_joints(), Eigen::Quaternionf::Identity()) {}

Status SkeletalAnimationRecorder::Add(const SkeletonPose& pose) {
  const bool tracked = pose.state != TrackingState::kUntracked;
  if (tracked) {
    if (!pose.root_mm.allFinite()) {
      return InvalidArgumentError("frame " + std::to_string(pose.frame) + " has a non-finite root");
    }
    const size_t joints = kNumJoints + pose.extra_joint_rotations.size();
    if (joints != static_cast<size_t>(topology_->num_joints())) {
      return InvalidArgumentError("frame " + std::to_string(pose.frame) + " has " +
                                  std::to_string(joints) + " joints, the skeleton " +
                                  std::to_string(topology_->num_joints()));
    }
    held_root_mm_ = pose.root_mm;
    for (int j = 0; j < kNumJoints; ++j) {
      held_rotations_[j] = pose.joint_rotations[j].normalized().cast<float>();
    }
    for (size_t i = 0; i < pose.extra_joint_rotations.size(); ++i) {
      held_rotations_[kNumJoints + i] = pose.extra_joint_rotations[i].normalized().cast<float>();
    }
  }
  frames_.push_back({held_root_mm_, tracked, tracked ? pose.world_from_camera : std::nullopt});
  rotations_.insert(rotations_.end(), held_rotations_.begin(), held_rotations_.end());
  return OkStatus();
}

SkeletalAnimation SkeletalAnimationRecorder::Build() const {
  const FrameTransform& rest = GltfRestFromSkeletonRest();
  const int n = topology_->num_joints();
  const int root = topology_->root();
  SkeletalAnimation animation;
  animation.frame_time_s = frame_time_s_;
  animation.num_joints = n;
  animation.root_translation_m.reserve(frames_.size());
  animation.rotations.reserve(rotations_.size());
  // The frames before the first floor frame are written in it; an untracked frame keeps its
  // predecessor's (it has none of its own).
  FrameTransform out_from_camera = BvhFromCamera();
  for (const Frame& frame : frames_) {
    if (frame.world_from_camera.has_value()) {
      out_from_camera = WorldFromCamera(*frame.world_from_camera);
      break;
    }
  }
  for (size_t f = 0; f < frames_.size(); ++f) {
    const Frame& frame = frames_[f];
    if (frame.world_from_camera.has_value()) out_from_camera = WorldFromCamera(*frame.world_from_camera);
    animation.root_translation_m.push_back(
        (out_from_camera.Point(frame.root_mm) * kMetresPerMm).cast<float>());
    for (int j = 0; j < n; ++j) {
      const Eigen::Matrix3d r = rotations_[f * n + j].cast<double>().toRotationMatrix();
      // The root's rotation maps the rest axes to camera axes; the others are local to the rest
      // pose and only change axes (as the BVH's, io/bvh_writer.cc).
      const Eigen::Matrix3d local = j == root ? Eigen::Matrix3d(out_from_camera.linear() * r *
                                                                rest.linear().transpose())
                                              : rest.Rotation(r);
      animation.rotations.push_back(Eigen::Quaternionf(local.cast<float>()).normalized());
    }
  }
  return animation;
}

}  // namespace vnect
