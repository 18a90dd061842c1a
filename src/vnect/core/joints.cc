#include "vnect/core/joints.h"

namespace vnect {

std::optional<Joint> JointFromName(std::string_view name) {
  for (int j = 0; j < kNumJoints; ++j) {
    if (kJointName[j] == name) return static_cast<Joint>(j);
  }
  return std::nullopt;
}

}  // namespace vnect
