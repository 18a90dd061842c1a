#include "vnect/skeleton/kinematics.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <glog/logging.h>

namespace vnect {

const JointChildren& Children() {
  static const JointChildren children = [] {
    JointChildren c;
    for (int j = 0; j < kNumJoints; ++j) {
      const int parent = kJointParent[j];
      if (parent < 0) continue;
      CHECK_LT(c.count[parent], 3) << "more than 3 children of " << kJointName[parent];
      c.child[parent][c.count[parent]++] = j;
    }
    return c;
  }();
  return children;
}

JointRotations IdentityRotations() {
  JointRotations r;
  r.fill(Eigen::Matrix3d::Identity());
  return r;
}

Joints3D ForwardKinematics(const Skeleton& skeleton, const JointRotations& rotations,
                           const Eigen::Vector3d& root_in_cam, JointRotations* global_rotations) {
  Joints3D p;
  JointRotations g;
  for (Joint j : kJointsParentFirst) {
    const int parent = kJointParent[j];
    if (parent < 0) {
      p[j] = root_in_cam;
      g[j] = rotations[j];
    } else {
      p[j] = p[parent] + g[parent] * skeleton.rest_offset(j);
      g[j] = g[parent] * rotations[j];
    }
  }
  if (global_rotations != nullptr) *global_rotations = g;
  return p;
}

namespace {

// The smallest rotation taking direction a to direction b (both non-zero).
Eigen::Matrix3d MinimalRotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

}  // namespace

JointRotations AlignToPositions(const Skeleton& skeleton, const Joints3D& joints_mm,
                                const std::array<bool, kNumJoints>& present,
                                const JointRotations* reference) {
  const JointChildren& children = Children();
  JointRotations local = IdentityRotations();
  JointRotations global = IdentityRotations();
  for (Joint j : kJointsParentFirst) {
    const int parent = kJointParent[j];
    const Eigen::Matrix3d parent_global =
        parent < 0 ? Eigen::Matrix3d::Identity() : global[parent];
    // Bones from j to its present children: rest offsets (in j's frame) and observed vectors.
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    int usable = 0;
    int last_child = -1;
    for (int k = 0; k < children.count[j]; ++k) {
      const int c = children.child[j][k];
      if (!present[j] || !present[c]) continue;
      const Eigen::Vector3d observed = joints_mm[c] - joints_mm[j];
      if (observed.norm() < 1e-6) continue;
      h += skeleton.rest_offset(c).normalized() * observed.normalized().transpose();
      ++usable;
      last_child = c;
    }
    const Eigen::Matrix3d reference_global =
        reference == nullptr ? parent_global : Eigen::Matrix3d(parent_global * (*reference)[j]);
    Eigen::Matrix3d g = reference_global;
    if (usable == 1) {
      // Turns the reference orientation by the least rotation that aligns the one bone.
      g = MinimalRotation(reference_global * skeleton.rest_offset(last_child),
                          joints_mm[last_child] - joints_mm[j]) *
          reference_global;
    } else if (usable > 1) {
      // Kabsch: the rotation R maximising sum (R o_c) . q_c, with H = sum o_c q_c^T = U S V^T.
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
      d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
      g = svd.matrixV() * d * svd.matrixU().transpose();
    }
    global[j] = g;
    local[j] = parent_global.transpose() * g;
  }
  return local;
}

}  // namespace vnect
