#include "vnect/fitting/pose_model.h"

#include <glog/logging.h>

#include "vnect/geometry/rotation.h"

namespace vnect::fitting {

namespace {

// kJointsParentFirst without the leaves.
const std::array<int, kNumRotatedJoints>& RotatedJoints() {
  static const std::array<int, kNumRotatedJoints> joints = [] {
    std::array<int, kNumRotatedJoints> out{};
    int n = 0;
    for (Joint j : kJointsParentFirst) {
      if (Children().count[j] > 0) out[n++] = j;
    }
    CHECK_EQ(n, kNumRotatedJoints);
    return out;
  }();
  return joints;
}

// Index of each joint in RotatedJoints(), -1 for leaves.
const std::array<int, kNumJoints>& RotatedIndex() {
  static const std::array<int, kNumJoints> index = [] {
    std::array<int, kNumJoints> out;
    out.fill(-1);
    for (int i = 0; i < kNumRotatedJoints; ++i) out[RotatedJoints()[i]] = i;
    return out;
  }();
  return index;
}

bool IsAncestor(int ancestor, int joint) {
  for (int k = kJointParent[joint]; k >= 0; k = kJointParent[k]) {
    if (k == ancestor) return true;
  }
  return false;
}

}  // namespace

int RotatedJoint(int i) { return RotatedJoints()[i]; }

PoseModel::PoseModel(const Skeleton& skeleton)
    : skeleton_(skeleton), reference_(IdentityRotations()) {
  for (int i = 0; i < kNumRotatedJoints; ++i) {
    for (int k = 0; k < kNumJoints; ++k) {
      if (IsAncestor(RotatedJoint(i), k)) descendants_[i][num_descendants_[i]++] = k;
    }
  }
  jacobian_.setZero();
}

void PoseModel::SetSkeleton(const Skeleton& skeleton) {
  skeleton_ = skeleton;
  positions_valid_ = jacobian_valid_ = false;
}

void PoseModel::SetReference(const JointRotations& reference) {
  reference_ = reference;
  positions_valid_ = jacobian_valid_ = false;
}

JointRotations PoseModel::Rotations(const double* x) const {
  JointRotations r = IdentityRotations();
  for (int i = 0; i < kNumRotatedJoints; ++i) {
    const int j = RotatedJoint(i);
    r[j] = reference_[j] * ExpSO3(Eigen::Map<const Eigen::Vector3d>(x + 3 + 3 * i));
  }
  return r;
}

const Joints3D& PoseModel::Positions(const double* x) {
  Evaluate(x, /*jacobian=*/false);
  return positions_;
}

const PoseJacobian& PoseModel::Jacobian(const double* x) {
  Evaluate(x, /*jacobian=*/true);
  return jacobian_;
}

void PoseModel::Evaluate(const double* x, bool jacobian) {
  const Eigen::Map<const PoseParams> x_map(x);
  const bool same_x = (positions_valid_ || jacobian_valid_) && x_map == cached_x_;
  if (same_x && positions_valid_ && (!jacobian || jacobian_valid_)) return;
  if (!same_x) {
    cached_x_ = x_map;
    positions_valid_ = jacobian_valid_ = false;
  }

  JointRotations global;
  const std::array<int, kNumJoints>& rotated_index = RotatedIndex();
  for (Joint j : kJointsParentFirst) {
    const int parent = kJointParent[j];
    const int i = rotated_index[j];
    const Eigen::Matrix3d local =
        i < 0 ? Eigen::Matrix3d::Identity()
              : Eigen::Matrix3d(reference_[j] * ExpSO3(x_map.segment<3>(3 + 3 * i)));
    if (parent < 0) {
      positions_[j] = x_map.head<3>();
      global[j] = local;
    } else {
      positions_[j] = positions_[parent] + global[parent] * skeleton_.rest_offset(j);
      global[j] = global[parent] * local;
    }
  }
  positions_valid_ = true;
  if (!jacobian) return;

  // Only the root-translation columns and the ancestor blocks are non-zero; the rest stays zero
  // from construction.
  for (int k = 0; k < kNumJoints; ++k) jacobian_.block<3, 3>(3 * k, 0).setIdentity();
  for (int i = 0; i < kNumRotatedJoints; ++i) {
    const int j = RotatedJoint(i);
    const Eigen::Matrix3d m = global[j] * RightJacobianSO3(x_map.segment<3>(3 + 3 * i));
    for (int n = 0; n < num_descendants_[i]; ++n) {
      const int k = descendants_[i][n];
      jacobian_.block<3, 3>(3 * k, 3 + 3 * i) = -Skew(positions_[k] - positions_[j]) * m;
    }
  }
  jacobian_valid_ = true;
}

}  // namespace vnect::fitting
