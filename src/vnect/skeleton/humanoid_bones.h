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

// Unity's 15 finger bones of a hand (HumanBodyBones: "Left" / "Right" + this name, e.g.
// LeftThumbProximal … RightLittleDistal), each driven by the hand joint of skeleton/hand_topology.h
// (its index in kHandJointName) whose rotation turns that bone: the thumb's three from its CMC, MCP
// and IP (Unity's thumb "proximal" is the metacarpal), the other fingers' from MCP, PIP and DIP.
// Unity's Hand bone is the wrist joint above (it turns the palm); the body's hand joint between
// them (r_hand / l_hand, at the knuckles) has no rotation of its own when the fingers are fitted.
// VRM 1.0 names the thumb's bones anatomically (thumbMetacarpal, thumbProximal, thumbDistal, for
// Unity's ThumbProximal, ThumbIntermediate, ThumbDistal); its other finger names are Unity's.
struct HumanoidFingerBone {
  std::string_view unity_name;  // Without the side.
  int hand_joint;               // Index in kHandJointName.
  std::string_view vrm_name;    // VRM 1.0's, without the side ("left" / "right" + this).
};

inline constexpr std::array<HumanoidFingerBone, 15> kHumanoidFingerBones = {{
    {"ThumbProximal", 0, "ThumbMetacarpal"},
    {"ThumbIntermediate", 1, "ThumbProximal"},
    {"ThumbDistal", 2, "ThumbDistal"},
    {"IndexProximal", 4, "IndexProximal"},
    {"IndexIntermediate", 5, "IndexIntermediate"},
    {"IndexDistal", 6, "IndexDistal"},
    {"MiddleProximal", 8, "MiddleProximal"},
    {"MiddleIntermediate", 9, "MiddleIntermediate"},
    {"MiddleDistal", 10, "MiddleDistal"},
    {"RingProximal", 12, "RingProximal"},
    {"RingIntermediate", 13, "RingIntermediate"},
    {"RingDistal", 14, "RingDistal"},
    {"LittleProximal", 16, "LittleProximal"},
    {"LittleIntermediate", 17, "LittleIntermediate"},
    {"LittleDistal", 18, "LittleDistal"},
}};

}  // namespace vnect
