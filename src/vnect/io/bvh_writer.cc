#include "vnect/io/bvh_writer.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "vnect/geometry/rotation.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect {

Status BvhWriterOptions::Validate() const {
  if (!(frame_time_s > 0.0) || !std::isfinite(frame_time_s)) {
    return InvalidArgumentError("BVH frame time must be > 0 s");
  }
  if (!(units_per_mm > 0.0) || !std::isfinite(units_per_mm)) {
    return InvalidArgumentError("BVH units_per_mm must be > 0");
  }
  return OkStatus();
}

namespace {

// Camera space (y down, z forward) to BVH's Y-up: a 180° turn about x, its own inverse.
const Eigen::Matrix3d& YUpFromCamera() {
  static const Eigen::Matrix3d turn = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return turn;
}

// End Sites of leaves: this fraction of the leaf's own bone, continuing its direction.
constexpr double kEndSiteFraction = 0.25;

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6f", std::abs(v) < 5e-7 ? 0.0 : v);
  return buffer;
}

std::string Vector(const Eigen::Vector3d& v) {
  return Number(v.x()) + " " + Number(v.y()) + " " + Number(v.z());
}

void WriteJoint(const Skeleton& skeleton, int joint, int depth, double scale, std::ostream& out) {
  const std::string indent(2 * depth, ' ');
  const bool root = kJointParent[joint] < 0;
  out << indent << (root ? "ROOT " : "JOINT ") << kJointName[joint] << "\n" << indent << "{\n";
  out << indent << "  OFFSET " << Vector(scale * (YUpFromCamera() * skeleton.rest_offset(joint)))
      << "\n";
  out << indent << "  CHANNELS "
      << (root ? "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
               : "3 Zrotation Xrotation Yrotation")
      << "\n";
  const JointChildren& children = Children();
  if (children.count[joint] == 0) {
    out << indent << "  End Site\n" << indent << "  {\n";
    out << indent << "    OFFSET "
        << Vector(scale * kEndSiteFraction * (YUpFromCamera() * skeleton.rest_offset(joint))) << "\n";
    out << indent << "  }\n";
  }
  for (int k = 0; k < children.count[joint]; ++k) {
    WriteJoint(skeleton, children.child[joint][k], depth + 1, scale, out);
  }
  out << indent << "}\n";
}

// Joints in the order WriteJoint visits them, which is the order of the channel columns.
void HierarchyOrder(int joint, std::vector<int>* order) {
  order->push_back(joint);
  const JointChildren& children = Children();
  for (int k = 0; k < children.count[joint]; ++k) HierarchyOrder(children.child[joint][k], order);
}

}  // namespace

Status WriteBvh(const Skeleton& skeleton, std::span<const SkeletonPose> poses,
                const BvhWriterOptions& options, std::ostream& out) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  const double scale = options.units_per_mm;
  out << "HIERARCHY\n";
  WriteJoint(skeleton, kRootJoint, 0, scale, out);
  char frame_time[32];
  std::snprintf(frame_time, sizeof(frame_time), "%.8f", options.frame_time_s);
  out << "MOTION\nFrames: " << poses.size() << "\nFrame Time: " << frame_time << "\n";

  std::vector<int> order;
  HierarchyOrder(kRootJoint, &order);
  const Eigen::Matrix3d& turn = YUpFromCamera();
  // The pose a frame without a person repeats.
  Eigen::Vector3d root_mm = Eigen::Vector3d::Zero();
  JointRotations rotations = IdentityRotations();
  for (const SkeletonPose& pose : poses) {
    if (pose.state != TrackingState::kUntracked) {
      root_mm = pose.root_mm;
      for (int j = 0; j < kNumJoints; ++j) {
        rotations[j] = pose.joint_rotations[j].normalized().toRotationMatrix();
      }
      if (!root_mm.allFinite()) {
        return InvalidArgumentError("BVH: frame " + std::to_string(pose.frame) +
                                    " has a non-finite root");
      }
    }
    std::string line = Vector(scale * (turn * root_mm));
    for (int j : order) {
      const Eigen::Vector3d zxy = EulerZxyDegFromRotation(turn * rotations[j] * turn);
      line += " " + Vector(zxy);
    }
    out << line << "\n";
  }
  if (!out) return DataLossError("BVH: writing failed");
  return OkStatus();
}

}  // namespace vnect
