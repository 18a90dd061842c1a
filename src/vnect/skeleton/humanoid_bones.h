#pragma once

#include <array>
#include <string_view>

#include "vnect/core/joints.h"

namespace vnect {

// Which joint of the 21-joint skeleton drives which humanoid bone, for every format that animates a
// humanoid avatar: VMC (Unity's HumanBodyBones names, as below), VRM and glTF humanoids (VRM 1.0's
// names are the same words with a lower-case first letter: "hips", "rightUpperArm"). A joint's
// rotation turns the segment to its child (skeleton.h), which is what a humanoid bone's local
// rotation does, so e.g. r_shoulder drives RightUpperArm. The neck joint carries the shoulders and
// the head as one rigid group, which is Unity's Chest; Unity's Neck, Shoulder and Toes bones have
// no joint of their own here and stay at rest. The 15 bones VRM 1.0 requires are all here.
struct HumanoidBone {
  std::string_view unity_name;
  Joint joint;
};

inline constexpr std::array<HumanoidBone, 16> kHumanoidBones = {{
    {"Hips", kPelvis},
    {"Spine", kSpine},
    {"Chest", kNeck},
    {"Head", kHead},
    {"RightUpperArm", kRightShoulder},
    {"RightLowerArm", kRightElbow},
    {"RightHand", kRightWrist},
    {"LeftUpperArm", kLeftShoulder},
    {"LeftLowerArm", kLeftElbow},
    {"LeftHand", kLeftWrist},
    {"RightUpperLeg", kRightHip},
    {"RightLowerLeg", kRightKnee},
    {"RightFoot", kRightAnkle},
    {"LeftUpperLeg", kLeftHip},
    {"LeftLowerLeg", kLeftKnee},
    {"LeftFoot", kLeftAnkle},
}};

}  // namespace vnect
