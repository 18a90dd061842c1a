#include "vnect/fitting/retarget.h"

namespace vnect::fitting {

Joints3D Retarget(const Skeleton& skeleton, const Joints3D& joints_mm,
                  const std::array<bool, kNumJoints>& present,
                  std::array<bool, kNumJoints>* retargeted) {
  Joints3D out;
  std::array<bool, kNumJoints> ok{};
  for (Joint j : kJointsParentFirst) {
    const int parent = kJointParent[j];
    if (parent < 0) {
      out[j].setZero();
      ok[j] = true;
      continue;
    }
    const Eigen::Vector3d bone = joints_mm[j] - joints_mm[parent];
    ok[j] = ok[parent] && present[j] && present[parent] && bone.norm() > 1e-9;
    const Eigen::Vector3d direction = ok[j] ? bone.normalized() : skeleton.rest_offset(j).normalized();
    out[j] = out[parent] + skeleton.bone_length_mm(j) * direction;
  }
  if (retargeted != nullptr) *retargeted = ok;
  return out;
}

}  // namespace vnect::fitting
