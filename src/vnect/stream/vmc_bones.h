#pragma once

#include <array>
#include <string_view>

#include "vnect/core/joints.h"

namespace vnect {

// Which joint of the 21-joint skeleton drives which Unity humanoid bone (HumanBodyBones names, as
// the VMC protocol uses them). A joint's rotation turns the segment to its child (skeleton.h), which
// is what a Unity bone's localRotation does, so e.g. r_shoulder drives RightUpperArm. The neck joint
// carries the shoulders and the head as one rigid group, which is Unity's Chest; Unity's Neck,
// Shoulder and Toes bones have no joint of their own here and are sent at rest.
struct VmcBone {
  std::string_view unity_name;
  Joint joint;
};

inline constexpr std::array<VmcBone, 16> kVmcBones = {{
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
