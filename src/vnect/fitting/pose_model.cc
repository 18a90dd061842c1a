#include "vnect/fitting/pose_model.h"

#include <glog/logging.h>

#include "vnect/geometry/rotation.h"

namespace vnect::fitting {

PoseModel::PoseModel(const Skeleton& skeleton) : skeleton_(skeleton) {
  const SkeletonTopology& topology = skeleton_.topology();
  const int n = topology.num_joints();
  rotated_joints_.clear();
  rotated_index_.assign(n, -1);
  for (int j : topology.parent_first()) {
    if (topology.children(j).empty()) continue;
    rotated_index_[j] = static_cast<int>(rotated_joints_.size());
    rotated_joints_.push_back(j);
  }
  descendants_.assign(rotated_joints_.size(), {});
  for (size_t i = 0; i < rotated_joints_.size(); ++i) {
    for (int k = 0; k < n; ++k) {
      if (topology.IsAncestor(rotated_joints_[i], k)) descendants_[i].push_back(k);
    }
  }
  reference_ = IdentityRotations(n);
  cached_x_ = Eigen::VectorXd::Zero(num_params());
  positions_.assign(n, Eigen::Vector3d::Zero());
  global_.assign(n, Eigen::Matrix3d::Identity());
  // Only the root-translation columns and the ancestor blocks are ever non-zero; the rest stays
  // zero from here.
  jacobian_ = PoseJacobian::Zero(3 * n, num_params());
  positions_valid_ = jacobian_valid_ = false;
}

void PoseModel::SetSkeleton(const Skeleton& skeleton) {
  CHECK(&skeleton.topology() == &skeleton_.topology())
      << "PoseModel::SetSkeleton: another topology needs another model";
  skeleton_ = skeleton;
  positions_valid_ = jacobian_valid_ = false;
}

void PoseModel::SetReference(const JointRotations& reference) {
  CHECK_EQ(reference.size(), static_cast<size_t>(num_joints()));
  reference_ = reference;
  positions_valid_ = jacobian_valid_ = false;
}

JointRotations PoseModel::Rotations(const double* x) const {
  JointRotations r = IdentityRotations(num_joints());
  for (int i = 0; i < num_rotated_joints(); ++i) {
    const int j = RotatedJoint(i);
    r[j] = reference_[j] * ExpSO3(Eigen::Map<const Eigen::Vector3d>(x + 3 + 3 * i));
  }
  return r;
}

const JointPositions& PoseModel::Positions(const double* x) {
  Evaluate(x, /*jacobian=*/false);
  return positions_;
}

const PoseJacobian& PoseModel::Jacobian(const double* x) {
  Evaluate(x, /*jacobian=*/true);
  return jacobian_;
}

void PoseModel::Evaluate(const double* x, bool jacobian) {
  const Eigen::Map<const Eigen::VectorXd> x_map(x, num_params());
  const bool same_x = (positions_valid_ || jacobian_valid_) && x_map == cached_x_;
  if (same_x && positions_valid_ && (!jacobian || jacobian_valid_)) return;
  if (!same_x) {
    cached_x_ = x_map;
    positions_valid_ = jacobian_valid_ = false;
  }

  const SkeletonTopology& topology = skeleton_.topology();
  for (int j : topology.parent_first()) {
    const int parent = topology.parent(j);
    const int i = rotated_index_[j];
    const Eigen::Matrix3d local =
        i < 0 ? Eigen::Matrix3d::Identity()
              : Eigen::Matrix3d(reference_[j] * ExpSO3(x_map.segment<3>(3 + 3 * i)));
    if (parent < 0) {
      positions_[j] = x_map.head<3>();
      global_[j] = local;
    } else {
      positions_[j] = positions_[parent] + global_[parent] * skeleton_.rest_offset(j);
      global_[j] = global_[parent] * local;
    }
  }
  positions_valid_ = true;
  if (!jacobian) return;

  for (int k = 0; k < num_joints(); ++k) jacobian_.block<3, 3>(3 * k, 0).setIdentity();
  for (int i = 0; i < num_rotated_joints(); ++i) {
    const int j = RotatedJoint(i);
    const Eigen::Matrix3d m = global_[j] * RightJacobianSO3(x_map.segment<3>(3 + 3 * i));
    for (const int k : descendants_[i]) {
      jacobian_.block<3, 3>(3 * k, 3 + 3 * i) = -Skew(positions_[k] - positions_[j]) * m;
    }
  }
  jacobian_valid_ = true;
}

}  // namespace vnect::fitting
