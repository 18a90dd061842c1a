#include "vnect/skeleton/skeleton_calibrator.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "vnect/skeleton/kinematics.h"

namespace vnect {

namespace {

bool InGroup(int joint) {
  const int parent = kJointParent[joint];
  return parent >= 0 && Children().count[parent] > 1;
}

}  // namespace

void SkeletonCalibrator::Add(const Joints3D& joints_mm, const std::array<bool, kNumJoints>& present) {
  const JointChildren& children = Children();
  for (int j = 0; j < kNumJoints; ++j) {
    if (!present[j] || children.count[j] == 0) continue;
    if (children.count[j] == 1) {
      const int c = children.child[j][0];
      if (!present[c]) continue;
      length_sum_mm_[c] += (joints_mm[c] - joints_mm[j]).norm();
      ++count_[c];
      continue;
    }
    // A rigid group: all its children must be present so its shape is complete.
    bool complete = true;
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (int k = 0; k < children.count[j]; ++k) {
      const int c = children.child[j][k];
      complete = complete && present[c];
      if (complete) h += (joints_mm[c] - joints_mm[j]) * base_.rest_offset(c).transpose();
    }
    if (!complete) continue;
    // The rotation R minimising sum |R q_c - o_c|^2 (q observed, o rest), H = sum q_c o_c^T.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
    const Eigen::Matrix3d rest_from_observed = svd.matrixV() * d * svd.matrixU().transpose();
    for (int k = 0; k < children.count[j]; ++k) {
      const int c = children.child[j][k];
      group_vector_sum_mm_[c] += rest_from_observed * (joints_mm[c] - joints_mm[j]);
      ++count_[c];
    }
  }
  ++frames_;
}

StatusOr<Skeleton> SkeletonCalibrator::Build() const {
  if (frames_ == 0) return FailedPreconditionError("skeleton calibration saw no frames");
  std::array<Eigen::Vector3d, kNumJoints> offsets = base_.rest_offsets();
  for (int c = 0; c < kNumJoints; ++c) {
    if (count_[c] == 0) continue;
    if (InGroup(c)) {
      offsets[c] = group_vector_sum_mm_[c] / count_[c];
    } else {
      offsets[c] = base_.rest_offset(c).normalized() * (length_sum_mm_[c] / count_[c]);
    }
  }
  return Skeleton::FromRestOffsets(offsets);
}

}  // namespace vnect
