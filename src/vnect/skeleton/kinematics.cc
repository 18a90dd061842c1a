#include "vnect/skeleton/kinematics.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <glog/logging.h>

namespace vnect {

JointRotations IdentityRotations(int num_joints) {
  return JointRotations(num_joints, Eigen::Matrix3d::Identity());
}

Joints3D BodyJoints(std::span<const Eigen::Vector3d> positions) {
  CHECK_GE(positions.size(), static_cast<size_t>(kNumJoints)) << "fewer joints than the body's";
  Joints3D body;
  for (int j = 0; j < kNumJoints; ++j) body[j] = positions[j];
  return body;
}

JointPositions ForwardKinematics(const Skeleton& skeleton, const JointRotations& rotations,
                                 const Eigen::Vector3d& root_in_cam,
                                 JointRotations* global_rotations) {
  const SkeletonTopology& topology = skeleton.topology();
  CHECK_EQ(rotations.size(), static_cast<size_t>(topology.num_joints()));
  JointPositions p(topology.num_joints());
  JointRotations g(topology.num_joints());
  for (int j : topology.parent_first()) {
    const int parent = topology.parent(j);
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

JointRotations AlignToPositions(const Skeleton& skeleton, std::span<const Eigen::Vector3d> joints_mm,
                                std::span<const bool> present,
                                const JointRotations* reference) {
  const SkeletonTopology& topology = skeleton.topology();
  const size_t n = static_cast<size_t>(topology.num_joints());
  CHECK(joints_mm.size() == n && present.size() == n && (reference == nullptr || reference->size() == n))
      << "AlignToPositions: inputs not sized by the skeleton's topology";
  JointRotations local = IdentityRotations(topology.num_joints());
  JointRotations global = IdentityRotations(topology.num_joints());
  for (int j : topology.parent_first()) {
    const int parent = topology.parent(j);
    const Eigen::Matrix3d parent_global =
        parent < 0 ? Eigen::Matrix3d::Identity() : global[parent];
    // Bones from j to its present children: rest offsets (in j's frame) and observed vectors.
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    int usable = 0;
    int last_child = -1;
    for (const int c : topology.children(j)) {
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
