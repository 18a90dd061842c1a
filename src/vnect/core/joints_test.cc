#include "vnect/core/joints.h"

#include <gtest/gtest.h>

namespace vnect {
namespace {

TEST(Joints, ParentsFormATreeRootedAtPelvis) {
  for (int j = 0; j < kNumJoints; ++j) {
    int steps = 0;
    int k = j;
    while (kJointParent[k] >= 0 && steps <= kNumJoints) {
      k = kJointParent[k];
      ++steps;
    }
    EXPECT_EQ(k, kPelvis) << kJointName[j];
    EXPECT_LE(steps, kNumJoints) << "cycle through " << kJointName[j];
  }
}

TEST(Joints, ParentFirstOrderVisitsParentsBeforeChildren) {
  std::array<bool, kNumJoints> seen{};
  for (Joint j : kJointsParentFirst) {
    if (kJointParent[j] >= 0) EXPECT_TRUE(seen[kJointParent[j]]) << kJointName[j];
    EXPECT_FALSE(seen[j]) << "visited twice: " << kJointName[j];
    seen[j] = true;
  }
}

TEST(Joints, NamesRoundTrip) {
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(JointFromName(kJointName[j]), static_cast<Joint>(j));
  }
  EXPECT_FALSE(JointFromName("tail").has_value());
}

}  // namespace
}  // namespace vnect
