#include "vnect/regressor/blazepose/joint_mapping.h"

#include <algorithm>
#include <array>

#include <glog/logging.h>

namespace vnect::blazepose {
namespace {

// A joint is the mean of one or two landmarks, except head_top and spine, derived afterwards.
struct JointSource {
  int a;
  int b;  // == a for a single landmark.
};

constexpr std::array<JointSource, kNumJoints> kSources = {{
    {landmark::kLeftEar, landmark::kRightEar},              // head_top: from head and neck, below.
    {landmark::kLeftShoulder, landmark::kRightShoulder},    // neck
    {landmark::kRightShoulder, landmark::kRightShoulder},   // r_shoulder
    {landmark::kRightElbow, landmark::kRightElbow},         // r_elbow
    {landmark::kRightWrist, landmark::kRightWrist},         // r_wrist
    {landmark::kLeftShoulder, landmark::kLeftShoulder},     // l_shoulder
    {landmark::kLeftElbow, landmark::kLeftElbow},           // l_elbow
    {landmark::kLeftWrist, landmark::kLeftWrist},           // l_wrist
    {landmark::kRightHip, landmark::kRightHip},             // r_hip
    {landmark::kRightKnee, landmark::kRightKnee},           // r_knee
    {landmark::kRightAnkle, landmark::kRightAnkle},         // r_ankle
    {landmark::kLeftHip, landmark::kLeftHip},               // l_hip
    {landmark::kLeftKnee, landmark::kLeftKnee},             // l_knee
    {landmark::kLeftAnkle, landmark::kLeftAnkle},           // l_ankle
    {landmark::kLeftHip, landmark::kRightHip},              // pelvis
    {landmark::kLeftHip, landmark::kRightHip},              // spine: from pelvis and neck, below.
    {landmark::kLeftEar, landmark::kRightEar},              // head
    {landmark::kRightPinky, landmark::kRightIndex},         // r_hand: the knuckles' midpoint.
    {landmark::kLeftPinky, landmark::kLeftIndex},           // l_hand
    {landmark::kRightFootIndex, landmark::kRightFootIndex}, // r_toe
    {landmark::kLeftFootIndex, landmark::kLeftFootIndex},   // l_toe
}};

std::array<Eigen::Vector3d, kNumJoints> MapPositions(
    const std::array<Eigen::Vector3d, kNumBodyLandmarks>& p) {
  std::array<Eigen::Vector3d, kNumJoints> joints;
  for (int j = 0; j < kNumJoints; ++j) joints[j] = 0.5 * (p[kSources[j].a] + p[kSources[j].b]);
  joints[kHeadTop] = joints[kHead] + kHeadTopExtension * (joints[kHead] - joints[kNeck]);
  joints[kSpine] = 0.5 * (joints[kPelvis] + joints[kNeck]);
  return joints;
}

}  // namespace

void LandmarksToJoints(std::span<const Landmark> landmarks_px,
                       std::span<const Landmark> world_landmarks_m, Keypoints2D* keypoints_2d,
                       Joints3D* joints_3d_mm) {
  CHECK_GE(landmarks_px.size(), static_cast<size_t>(kNumBodyLandmarks));
  CHECK_GE(world_landmarks_m.size(), static_cast<size_t>(kNumBodyLandmarks));
  std::array<Eigen::Vector3d, kNumBodyLandmarks> image, world;
  std::array<double, kNumBodyLandmarks> confidence;
  for (int i = 0; i < kNumBodyLandmarks; ++i) {
    image[i] = {landmarks_px[i].x, landmarks_px[i].y, 0.0};
    world[i] = Eigen::Vector3d(world_landmarks_m[i].x, world_landmarks_m[i].y,
                               world_landmarks_m[i].z) * 1000.0;
    confidence[i] = std::min(landmarks_px[i].visibility, landmarks_px[i].presence);
  }
  const auto joints_px = MapPositions(image);
  const auto joints_mm = MapPositions(world);
  for (int j = 0; j < kNumJoints; ++j) {
    double c = std::min(confidence[kSources[j].a], confidence[kSources[j].b]);
    // head_top and spine also depend on the neck's shoulders (spine's source already has hips).
    if (j == kHeadTop || j == kSpine) {
      c = std::min({c, confidence[landmark::kLeftShoulder],
                       confidence[landmark::kRightShoulder]});
    }
    (*keypoints_2d)[j] = {joints_px[j].head<2>(), c};
    (*joints_3d_mm)[j] = joints_mm[j] - joints_mm[kPelvis];
  }
}

}  // namespace vnect::blazepose
