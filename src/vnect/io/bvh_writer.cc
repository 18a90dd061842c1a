#include "vnect/io/bvh_writer.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "vnect/geometry/output_frames.h"
#include "vnect/geometry/rotation.h"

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

// End Sites of leaves: this fraction of the leaf's own bone, continuing its direction.
constexpr double kEndSiteFraction = 0.25;

// The BVH rest pose from the skeleton's (camera-aligned) rest pose. Fixed, whatever frame the
// root is written in.
const FrameTransform& BvhRestFromSkeletonRest() {
  static const FrameTransform bvh_rest_from_skeleton_rest = BvhFromCamera();
  return bvh_rest_from_skeleton_rest;
}

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6f", std::abs(v) < 5e-7 ? 0.0 : v);
  return buffer;
}

std::string Vector(const Eigen::Vector3d& v) {
  return Number(v.x()) + " " + Number(v.y()) + " " + Number(v.z());
}

void WriteJoint(const Skeleton& skeleton, int joint, int depth, double scale, std::ostream& out) {
  const FrameTransform& rest = BvhRestFromSkeletonRest();
  const SkeletonTopology& topology = skeleton.topology();
  const std::string indent(2 * depth, ' ');
  const bool root = topology.parent(joint) < 0;
  out << indent << (root ? "ROOT " : "JOINT ") << topology.name(joint) << "\n" << indent << "{\n";
  out << indent << "  OFFSET " << Vector(scale * rest.Direction(skeleton.rest_offset(joint)))
      << "\n";
  out << indent << "  CHANNELS "
      << (root ? "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
               : "3 Zrotation Xrotation Yrotation")
      << "\n";
  const std::vector<int>& children = topology.children(joint);
  if (children.empty()) {
    out << indent << "  End Site\n" << indent << "  {\n";
    out << indent << "    OFFSET "
        << Vector(scale * kEndSiteFraction * rest.Direction(skeleton.rest_offset(joint))) << "\n";
    out << indent << "  }\n";
  }
  for (const int child : children) WriteJoint(skeleton, child, depth + 1, scale, out);
  out << indent << "}\n";
}

// Joints in the order WriteJoint visits them, which is the order of the channel columns.
void HierarchyOrder(const SkeletonTopology& topology, int joint, std::vector<int>* order) {
  order->push_back(joint);
  for (const int child : topology.children(joint)) HierarchyOrder(topology, child, order);
}

std::vector<int> ChannelOrder(const SkeletonTopology& topology) {
  std::vector<int> order;
  HierarchyOrder(topology, topology.root(), &order);
  return order;
}

// Whether two topologies have the same joints (names and parents), so one's frames fit the other's
// hierarchy.
bool SameJoints(const SkeletonTopology& a, const SkeletonTopology& b) {
  if (a.num_joints() != b.num_joints()) return false;
  for (int j = 0; j < a.num_joints(); ++j) {
    if (a.name(j) != b.name(j) || a.parent(j) != b.parent(j)) return false;
  }
  return true;
}

// Everything before the frame lines.
void WriteHeader(const Skeleton& skeleton, int64_t frames, const BvhWriterOptions& options,
                 std::ostream& out) {
  out << "HIERARCHY\n";
  WriteJoint(skeleton, skeleton.topology().root(), 0, options.units_per_mm, out);
  char frame_time[32];
  std::snprintf(frame_time, sizeof(frame_time), "%.8f", options.frame_time_s);
  out << "MOTION\nFrames: " << frames << "\nFrame Time: " << frame_time << "\n";
}

// Takes a tracked pose's root and rotations into the state an untracked frame repeats.
Status HoldPose(const SkeletonPose& pose, Eigen::Vector3d* root_mm, JointRotations* rotations) {
  if (pose.state == TrackingState::kUntracked) return OkStatus();
  if (!pose.root_mm.allFinite()) {
    return InvalidArgumentError("BVH: frame " + std::to_string(pose.frame) +
                                " has a non-finite root");
  }
  if (rotations->size() != kNumJoints + pose.extra_joint_rotations.size()) {
    return InvalidArgumentError("BVH: frame " + std::to_string(pose.frame) + " has " +
                                std::to_string(kNumJoints + pose.extra_joint_rotations.size()) +
                                " joints, the hierarchy " + std::to_string(rotations->size()));
  }
  *root_mm = pose.root_mm;
  for (int j = 0; j < kNumJoints; ++j) {
    (*rotations)[j] = pose.joint_rotations[j].normalized().toRotationMatrix();
  }
  for (size_t i = 0; i < pose.extra_joint_rotations.size(); ++i) {
    (*rotations)[kNumJoints + i] = pose.extra_joint_rotations[i].normalized().toRotationMatrix();
  }
  return OkStatus();
}

// One frame line: the root in `bvh_from_camera`, then every joint's ZXY angles, degrees. The root's
// rotation maps the rest pose's axes to camera axes, so it becomes bvh_from_camera · R · rest⁻¹;
// the other joints' rotations are local to the rest pose and are only rewritten in its axes.
std::string FrameLine(const Eigen::Vector3d& root_mm, const JointRotations& rotations,
                      const std::vector<int>& channel_order, const FrameTransform& bvh_from_camera,
                      double scale) {
  const FrameTransform& rest = BvhRestFromSkeletonRest();
  std::string line = Vector(scale * bvh_from_camera.Point(root_mm));
  for (int j : channel_order) {
    const Eigen::Matrix3d rotation =
        j == channel_order.front() ? Eigen::Matrix3d(bvh_from_camera.linear() * rotations[j] *
                                          rest.linear().transpose())
                        : rest.Rotation(rotations[j]);
    line += ' ';
    line += Vector(EulerZxyDegFromRotation(rotation));
  }
  return line;
}

}  // namespace

StatusOr<std::unique_ptr<BvhFileWriter>> BvhFileWriter::Open(
    const std::string& path, const BvhWriterOptions& options,
    std::shared_ptr<const SkeletonTopology> topology) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (topology == nullptr) return InvalidArgumentError("BVH: no skeleton topology");
  VNECT_ASSIGN_OR_RETURN(AtomicOutputFile out, AtomicOutputFile::Open(path));
  std::unique_ptr<BvhFileWriter> writer(
      new BvhFileWriter(std::move(out), options, std::move(topology)));
  writer->frames_out_.open(writer->frames_path_, std::ios::binary | std::ios::trunc);
  if (!writer->frames_out_.is_open()) {
    return NotFoundError("cannot create '" + writer->frames_path_ + "': " + std::strerror(errno));
  }
  return writer;
}

BvhFileWriter::BvhFileWriter(AtomicOutputFile out, const BvhWriterOptions& options,
                             std::shared_ptr<const SkeletonTopology> topology)
    : out_(std::move(out)),
      options_(options),
      frames_path_(out_.path() + ".frames.tmp"),
      topology_(std::move(topology)),
      channel_order_(ChannelOrder(*topology_)),
      rotations_(IdentityRotations(topology_->num_joints())) {}

BvhFileWriter::~BvhFileWriter() {
  if (frames_out_.is_open()) frames_out_.close();
  std::remove(frames_path_.c_str());
}

Status BvhFileWriter::WriteFrame(const SkeletonPose& pose, const FrameTransform& bvh_from_camera) {
  VNECT_RETURN_IF_ERROR(HoldPose(pose, &root_mm_, &rotations_));
  frames_out_ << FrameLine(root_mm_, rotations_, channel_order_, bvh_from_camera,
                           options_.units_per_mm)
              << "\n";
  if (!frames_out_) return DataLossError("BVH: writing '" + frames_path_ + "' failed (disk full?)");
  ++frames_;
  return OkStatus();
}

Status BvhFileWriter::Finish(const Skeleton& skeleton) {
  frames_out_.close();
  if (frames_out_.fail()) return DataLossError("BVH: writing '" + frames_path_ + "' failed");
  if (!SameJoints(skeleton.topology(), *topology_)) {
    return InvalidArgumentError("BVH: the skeleton's joints are not those of the frames");
  }
  std::ostream& out = out_.stream();
  WriteHeader(skeleton, frames_, options_, out);
  if (frames_ > 0) {
    std::ifstream frames_in(frames_path_, std::ios::binary);
    out << frames_in.rdbuf();
    if (!frames_in || !out) return DataLossError("BVH: copying '" + frames_path_ + "' failed");
  }
  std::remove(frames_path_.c_str());
  return out_.Commit();
}

FrameTransform BvhFromCameraFor(const SkeletonPose& pose, bool floor_frame,
                                const FrameTransform& fallback) {
  if (!floor_frame || !pose.world_from_camera.has_value()) return fallback;
  // The floor frame is already BVH's axes (Y up, right-handed, the camera on +Z).
  return WorldFromCamera(*pose.world_from_camera);
}

FrameTransform FirstBvhFromCamera(std::span<const SkeletonPose> poses, bool floor_frame) {
  for (const SkeletonPose& pose : poses) {
    if (floor_frame && pose.world_from_camera.has_value()) {
      return BvhFromCameraFor(pose, floor_frame, BvhFromCamera());
    }
  }
  return BvhFromCamera();
}

Status WriteBvh(const Skeleton& skeleton, std::span<const SkeletonPose> poses,
                const BvhWriterOptions& options, std::ostream& out) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  WriteHeader(skeleton, static_cast<int64_t>(poses.size()), options, out);
  Eigen::Vector3d root_mm = Eigen::Vector3d::Zero();
  JointRotations rotations = IdentityRotations(skeleton.num_joints());
  const std::vector<int> channel_order = ChannelOrder(skeleton.topology());
  // An untracked frame holds the last pose, in the last pose's frame.
  FrameTransform held = FirstBvhFromCamera(poses, options.floor_frame);
  for (const SkeletonPose& pose : poses) {
    VNECT_RETURN_IF_ERROR(HoldPose(pose, &root_mm, &rotations));
    if (pose.state != TrackingState::kUntracked) held = BvhFromCameraFor(pose, options.floor_frame, held);
    out << FrameLine(root_mm, rotations, channel_order, held, options.units_per_mm) << "\n";
  }
  if (!out) return DataLossError("BVH: writing failed");
  return OkStatus();
}

}  // namespace vnect
