#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace vnect {

// The 21 joints of VNect / MPI-INF-3DHP, in the network's output order (docs/architecture.md).
inline constexpr int kNumJoints = 21;

enum Joint : int {
  kHeadTop = 0,
  kNeck = 1,
  kRightShoulder = 2,
  kRightElbow = 3,
  kRightWrist = 4,
  kLeftShoulder = 5,
  kLeftElbow = 6,
  kLeftWrist = 7,
  kRightHip = 8,
  kRightKnee = 9,
  kRightAnkle = 10,
  kLeftHip = 11,
  kLeftKnee = 12,
  kLeftAnkle = 13,
  kPelvis = 14,  // The root.
  kSpine = 15,
  kHead = 16,
  kRightHand = 17,
  kLeftHand = 18,
  kRightToe = 19,
  kLeftToe = 20,
};

inline constexpr Joint kRootJoint = kPelvis;

// Parent of each joint in the kinematic tree; -1 for the root.
inline constexpr std::array<int, kNumJoints> kJointParent = {
    16, 15, 1, 2, 3, 1, 5, 6, 14, 8, 9, 14, 11, 12, -1, 14, 1, 4, 7, 10, 13};

// snake_case names, used in JSON, BVH and logs.
inline constexpr std::array<std::string_view, kNumJoints> kJointName = {
    "head_top", "neck",    "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow",
    "l_wrist",  "r_hip",   "r_knee",     "r_ankle", "l_hip",   "l_knee",     "l_ankle",
    "pelvis",   "spine",   "head",       "r_hand",  "l_hand",  "r_toe",      "l_toe"};

// The MPI-INF-3DHP evaluation set (14 joints): head_top, neck, shoulders, elbows, wrists, hips,
// knees, ankles (paper §5.2).
inline constexpr std::array<Joint, 14> kEvalJoints = {
    kHeadTop,  kNeck,     kRightShoulder, kRightElbow, kRightWrist, kLeftShoulder, kLeftElbow,
    kLeftWrist, kRightHip, kRightKnee,    kRightAnkle, kLeftHip,    kLeftKnee,     kLeftAnkle};

// Joints ordered so that every parent comes before its children (for forward kinematics).
inline constexpr std::array<Joint, kNumJoints> kJointsParentFirst = {
    kPelvis,    kSpine,     kNeck,      kHead,      kHeadTop,  kRightShoulder, kRightElbow,
    kRightWrist, kRightHand, kLeftShoulder, kLeftElbow, kLeftWrist, kLeftHand, kRightHip,
    kRightKnee, kRightAnkle, kRightToe, kLeftHip,   kLeftKnee, kLeftAnkle,     kLeftToe};

// Looks a joint up by its snake_case name.
std::optional<Joint> JointFromName(std::string_view name);

}  // namespace vnect
