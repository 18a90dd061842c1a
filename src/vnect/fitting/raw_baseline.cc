#include "vnect/fitting/raw_baseline.h"

#include "vnect/fitting/root_solver.h"

namespace vnect::fitting {

SkeletonPose RawPoseFromObservation(const PinholeCamera& camera, const Observation& observation) {
  SkeletonPose pose;
  pose.frame = observation.frame;
  pose.timestamp_us = observation.timestamp_us;
  std::array<Eigen::Vector2d, kNumJoints> keypoints_px;
  std::array<double, kNumJoints> weights;
  for (int j = 0; j < kNumJoints; ++j) {
    keypoints_px[j] = camera.UndistortPixel(observation.keypoints_2d[j].px);
    weights[j] = observation.keypoints_2d[j].confidence;
  }
  auto root = SolveRootPosition(camera, observation.joints_3d_mm, keypoints_px, weights);
  if (!root.ok()) {
    pose.state = TrackingState::kUntracked;
    return pose;
  }
  pose.state = TrackingState::kTracked;
  pose.root_mm = *root;
  for (int j = 0; j < kNumJoints; ++j) {
    pose.joints_3d_mm[j] = observation.joints_3d_mm[j];
    pose.joints_3d_global_mm[j] = observation.joints_3d_mm[j] + *root;
    pose.joint_rotations[j] = Eigen::Quaterniond::Identity();
  }
  return pose;
}

}  // namespace vnect::fitting
