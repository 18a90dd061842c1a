#pragma once

#include <span>

#include "vnect/core/observation.h"
#include "vnect/regressor/blazepose/landmark_decoding.h"

namespace vnect::blazepose {

// BlazePose's 33 landmarks ("left" and "right" are the person's own), in their own namespace so
// that they do not shadow the 21 joints' names (vnect::kLeftHip etc.).
namespace landmark {
enum Index : int {
  kNose = 0,
  kLeftEar = 7,
  kRightEar = 8,
  kLeftShoulder = 11,
  kRightShoulder = 12,
  kLeftElbow = 13,
  kRightElbow = 14,
  kLeftWrist = 15,
  kRightWrist = 16,
  kLeftPinky = 17,
  kRightPinky = 18,
  kLeftIndex = 19,
  kRightIndex = 20,
  kLeftHip = 23,
  kRightHip = 24,
  kLeftKnee = 25,
  kRightKnee = 26,
  kLeftAnkle = 27,
  kRightAnkle = 28,
  kLeftFootIndex = 31,
  kRightFootIndex = 32,
};
}  // namespace landmark

// How far head_top lies beyond the head centre (the ears' midpoint), as a fraction of the
// neck → head vector: the crown is about 12 cm above ear level and the ears about 20 cm above
// the shoulder line on an adult (docs/blazepose.md).
inline constexpr double kHeadTopExtension = 0.6;

// Maps the 33 landmarks onto the 21 joints (docs/blazepose.md has the table): 2D from
// `landmarks_px` (x, y in image pixels), confidence min(visibility, presence) of the landmarks a
// joint is made from; 3D from `world_landmarks_m` (metres, image-aligned axes: x right, y down,
// z away from the camera), converted to mm and moved so the pelvis (hip midpoint) is exactly 0.
void LandmarksToJoints(std::span<const Landmark> landmarks_px,
                       std::span<const Landmark> world_landmarks_m, Keypoints2D* keypoints_2d,
                       Joints3D* joints_3d_mm);

}  // namespace vnect::blazepose
