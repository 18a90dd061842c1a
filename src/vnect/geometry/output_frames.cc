#include "vnect/geometry/output_frames.h"

namespace vnect {

FrameTransform BvhFromCamera() {
  static const FrameTransform bvh_from_camera(Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal());
  return bvh_from_camera;
}

FrameTransform UnityFromCamera() {
  static const FrameTransform unity_from_camera(-Eigen::Matrix3d::Identity());
  return unity_from_camera;
}

FrameTransform UnityFromWorld() {
  static const FrameTransform unity_from_world(Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal());
  return unity_from_world;
}

FrameTransform WorldFromCamera(const Eigen::Isometry3d& world_from_camera) {
  return FrameTransform(world_from_camera.linear(), world_from_camera.translation());
}

}  // namespace vnect
