#include "vnect/skeleton/skeleton_calibrator.h"

#include <optional>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "vnect/skeleton/kinematics.h"

namespace vnect {

void SkeletonCalibrator::Add(const Joints3D& joints_mm, const std::array<bool, kNumJoints>& present) {
  frames_.push_back({joints_mm, present});
}

StatusOr<Skeleton> SkeletonCalibrator::Build() const {
  if (frames_.empty()) return FailedPreconditionError("skeleton calibration saw no frames");
  const JointChildren& children = Children();
  std::array<Eigen::Vector3d, kNumJoints> offsets = base_.rest_offsets();
  const int n = frames();
  for (int j = 0; j < kNumJoints; ++j) {
    if (children.count[j] == 1) {
      // One bone: projections onto the neighbouring frames' direction.
      const int c = children.child[j][0];
      auto bone = [&](int f) -> std::optional<Eigen::Vector3d> {
        if (!frames_[f].present[j] || !frames_[f].present[c]) return std::nullopt;
        return Eigen::Vector3d(frames_[f].joints_mm[c] - frames_[f].joints_mm[j]);
      };
      double sum = 0.0;
      int count = 0;
      for (int f = 0; f < n; ++f) {
        const auto b = bone(f);
        if (!b.has_value()) continue;
        Eigen::Vector3d around = Eigen::Vector3d::Zero();
        for (int k = 2; k <= kDirectionWindow; ++k) {
          for (int g : {f - k, f + k}) {
            if (g < 0 || g >= n) continue;
            if (const auto other = bone(g)) around += *other;
          }
        }
        if (around.norm() < 1e-9) continue;
        sum += b->dot(around.normalized());
        ++count;
      }
      if (count > 0 && sum / count > 1.0) {
        offsets[c] = base_.rest_offset(c).normalized() * (sum / count);
      }
    } else if (children.count[j] > 1) {
      // A rigid group: only frames where all of it is seen.
      std::array<Eigen::Vector3d, 3> sum;
      sum.fill(Eigen::Vector3d::Zero());
      int count = 0;
      for (const Frame& frame : frames_) {
        bool complete = frame.present[j];
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        for (int k = 0; k < children.count[j]; ++k) {
          const int c = children.child[j][k];
          complete = complete && frame.present[c];
          if (complete) h += (frame.joints_mm[c] - frame.joints_mm[j]) * base_.rest_offset(c).transpose();
        }
        if (!complete) continue;
        // The rotation R minimising sum |R q_c - o_c|^2 (q observed, o rest), H = sum q_c o_c^T.
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
        d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
        const Eigen::Matrix3d rest_from_observed = svd.matrixV() * d * svd.matrixU().transpose();
        for (int k = 0; k < children.count[j]; ++k) {
          const int c = children.child[j][k];
          sum[k] += rest_from_observed * (frame.joints_mm[c] - frame.joints_mm[j]);
        }
        ++count;
      }
      if (count == 0) continue;
      for (int k = 0; k < children.count[j]; ++k) offsets[children.child[j][k]] = sum[k] / count;
    }
  }
  return Skeleton::FromRestOffsets(offsets);
}

}  // namespace vnect
