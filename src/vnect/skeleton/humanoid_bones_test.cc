#include "vnect/skeleton/humanoid_bones.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "vnect/skeleton/hand_topology.h"

namespace vnect {
namespace {

TEST(HumanoidBones, NamesAndJointsAreUnique) {
  std::set<std::string_view> names;
  std::set<int> joints;
  for (const HumanoidBone& bone : kHumanoidBones) {
    EXPECT_TRUE(names.insert(bone.unity_name).second) << bone.unity_name;
    EXPECT_TRUE(joints.insert(bone.joint).second) << bone.unity_name;
  }
}

// VRM 1.0's required humanoid bones (its names, lower-camel-case of Unity's).
TEST(HumanoidBones, HoldsEveryBoneVrmRequires) {
  std::set<std::string> vrm_names;
  for (const HumanoidBone& bone : kHumanoidBones) {
    std::string name(bone.unity_name);
    name[0] = static_cast<char>(std::tolower(name[0]));
    vrm_names.insert(name);
  }
  for (const char* required :
       {"hips", "spine", "head", "leftUpperLeg", "leftLowerLeg", "leftFoot", "rightUpperLeg",
        "rightLowerLeg", "rightFoot", "leftUpperArm", "leftLowerArm", "leftHand", "rightUpperArm",
        "rightLowerArm", "rightHand"}) {
    EXPECT_TRUE(vrm_names.count(required)) << required;
  }
}

// A bone's parent in a humanoid is the bone of its joint's parent: every driven joint hangs below
// driven joints only, so a receiver composing local transforms down its hierarchy gets them all.
TEST(HumanoidBones, EveryDrivenJointsParentIsDriven) {
  std::set<int> driven;
  for (const HumanoidBone& bone : kHumanoidBones) driven.insert(bone.joint);
  for (const HumanoidBone& bone : kHumanoidBones) {
    if (bone.joint == kRootJoint) continue;
    EXPECT_TRUE(driven.count(kJointParent[bone.joint])) << bone.unity_name;
  }
}

// Each finger's three bones are driven proximal to distal by one chain of rotated hand joints (the
// tips, which turn nothing, drive none), five fingers of three.
TEST(HumanoidBones, FingerBonesFollowEachFingersChain) {
  std::set<int> joints;
  for (size_t b = 0; b < kHumanoidFingerBones.size(); ++b) {
    const HumanoidFingerBone& bone = kHumanoidFingerBones[b];
    EXPECT_TRUE(joints.insert(bone.hand_joint).second) << bone.unity_name;
    EXPECT_NE(kHandJointName[bone.hand_joint].substr(kHandJointName[bone.hand_joint].size() - 3), "tip");
    if (b % 3 == 0) {
      EXPECT_EQ(kHandJointParent[bone.hand_joint], -1) << bone.unity_name;  // From the palm.
    } else {
      EXPECT_EQ(kHandJointParent[bone.hand_joint], kHumanoidFingerBones[b - 1].hand_joint)
          << bone.unity_name;
    }
  }
}

}  // namespace
}  // namespace vnect
