#include "vnect/stream/vmc_sender.h"

#include <netdb.h>

#include <algorithm>
#include <string>

#include <lo/lo.h>

#include "vnect/geometry/output_frames.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect {
namespace {

// Height of the hips above the floor at rest, mm: the floor lies an ankle height below the lower
// ankle (Skeleton::HeightMm()'s definition).
double RestHipHeightMm(const Skeleton& skeleton) {
  const auto rest = skeleton.RestPositions();  // Pelvis at 0, y down.
  const double ankle_below_pelvis_mm = std::max(rest[kRightAnkle].y(), rest[kLeftAnkle].y());
  return ankle_below_pelvis_mm + Skeleton::kAnkleHeightFraction * skeleton.HeightMm();
}

void AddVector(lo_message message, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) lo_message_add_float(message, static_cast<float>(v[i]));
}

void AddQuaternion(lo_message message, const Eigen::Quaterniond& q) {
  lo_message_add_float(message, static_cast<float>(q.x()));
  lo_message_add_float(message, static_cast<float>(q.y()));
  lo_message_add_float(message, static_cast<float>(q.z()));
  lo_message_add_float(message, static_cast<float>(q.w()));
}

void AddTransform(lo_bundle bundle, const char* path, const char* name,
                  const Eigen::Vector3d& position_m, const Eigen::Quaterniond& rotation) {
  lo_message message = lo_message_new();
  lo_message_add_string(message, name);
  AddVector(message, position_m);
  AddQuaternion(message, rotation);
  lo_bundle_add_message(bundle, path, message);
}

}  // namespace

Status VmcSenderOptions::Validate() const {
  if (host.empty()) return InvalidArgumentError("VMC host is empty");
  if (port < 1 || port > 65535) {
    return InvalidArgumentError("VMC port must be in 1..65535, got " + std::to_string(port));
  }
  return OkStatus();
}

StatusOr<VmcSenderOptions> ParseVmcAddress(const std::string& address) {
  VmcSenderOptions options;
  const size_t colon = address.rfind(':');
  const std::string port = colon == std::string::npos ? address : address.substr(colon + 1);
  if (colon != std::string::npos) options.host = address.substr(0, colon);
  const bool digits = !port.empty() && port.size() <= 5 &&
                      port.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) {
    return InvalidArgumentError("--vmc '" + address + "': expected [HOST:]PORT, e.g. 39539");
  }
  options.port = std::stoi(port);
  VNECT_RETURN_IF_ERROR(options.Validate());
  return options;
}

VmcFrame ToVmcFrame(const SkeletonPose& pose, const Skeleton& skeleton,
                    const FrameTransform& unity_from_camera) {
  // The rest pose is in camera axes whatever frame the root is written in.
  const FrameTransform unity_rest_from_skeleton_rest = UnityFromCamera();
  const double hip_height_m = RestHipHeightMm(skeleton) / 1000.0;
  VmcFrame frame;
  frame.hips_position_m = Eigen::Vector3d(0.0, hip_height_m, 0.0);
  frame.root_position_m = unity_from_camera.Point(pose.root_mm) / 1000.0 - frame.hips_position_m;
  for (size_t b = 0; b < kHumanoidBones.size(); ++b) {
    const Joint joint = kHumanoidBones[b].joint;
    const Eigen::Matrix3d rotation = pose.joint_rotations[joint].normalized().toRotationMatrix();
    if (joint == kRootJoint) {
      // The root's rotation maps rest axes to camera axes: unity_from_camera · R · rest⁻¹.
      frame.bone_rotations[b] = Eigen::Quaterniond(
          unity_from_camera.linear() * rotation *
          unity_rest_from_skeleton_rest.linear().transpose());
      frame.bone_positions_m[b] = frame.hips_position_m;
    } else {
      frame.bone_rotations[b] =
          Eigen::Quaterniond(unity_rest_from_skeleton_rest.Rotation(rotation));
      frame.bone_positions_m[b] =
          unity_rest_from_skeleton_rest.Direction(skeleton.rest_offset(joint)) / 1000.0;
    }
  }
  if (!pose.hands_tracked.has_value() ||
      pose.extra_joint_rotations.size() + kNumJoints != static_cast<size_t>(skeleton.num_joints())) {
    return frame;
  }
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const std::string prefix = side == HandSide::kRight ? "Right" : "Left";
    const int body_hand = side == HandSide::kRight ? kRightHand : kLeftHand;
    for (const HumanoidFingerBone& bone : kHumanoidFingerBones) {
      const int joint = HandJointId(side, bone.hand_joint);
      Eigen::Vector3d offset_mm = skeleton.rest_offset(joint);
      // A finger's first bone hangs from Unity's Hand bone (the wrist): the body's hand joint
      // between them does not turn, so its offset adds on.
      if (kHandJointParent[bone.hand_joint] < 0) offset_mm += skeleton.rest_offset(body_hand);
      const Eigen::Matrix3d rotation =
          pose.extra_joint_rotations[joint - kNumJoints].normalized().toRotationMatrix();
      frame.fingers.push_back(
          {prefix + std::string(bone.unity_name),
           Eigen::Quaterniond(unity_rest_from_skeleton_rest.Rotation(rotation)),
           unity_rest_from_skeleton_rest.Direction(offset_mm) / 1000.0});
    }
  }
  return frame;
}

StatusOr<std::unique_ptr<VmcSender>> VmcSender::Create(const VmcSenderOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  // liblo resolves the host only when sending; resolve now so a typo fails before the capture.
  addrinfo hints{};
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* resolved = nullptr;
  if (getaddrinfo(options.host.c_str(), nullptr, &hints, &resolved) != 0) {
    return InvalidArgumentError("VMC host '" + options.host + "' cannot be resolved");
  }
  freeaddrinfo(resolved);
  const std::string port = std::to_string(options.port);
  lo_address address = lo_address_new(options.host.c_str(), port.c_str());
  if (address == nullptr) {
    return UnavailableError("cannot create an OSC address for " + options.host + ":" + port);
  }
  return std::unique_ptr<VmcSender>(new VmcSender(address));
}

VmcSender::~VmcSender() { lo_address_free(static_cast<lo_address>(address_)); }

void VmcSender::Send(const SkeletonPose& pose, const Skeleton& skeleton,
                     const FrameTransform& unity_from_camera) {
  lo_bundle bundle = lo_bundle_new(LO_TT_IMMEDIATE);
  const bool tracked = pose.state != TrackingState::kUntracked;

  lo_message ok = lo_message_new();
  lo_message_add_int32(ok, tracked ? 1 : 0);
  lo_bundle_add_message(bundle, "/VMC/Ext/OK", ok);

  lo_message time = lo_message_new();
  lo_message_add_float(time, static_cast<float>(pose.timestamp_us * 1e-6));
  lo_bundle_add_message(bundle, "/VMC/Ext/T", time);

  if (tracked) {
    const VmcFrame frame = ToVmcFrame(pose, skeleton, unity_from_camera);
    AddTransform(bundle, "/VMC/Ext/Root/Pos", "root", frame.root_position_m,
                 Eigen::Quaterniond::Identity());
    for (size_t b = 0; b < kHumanoidBones.size(); ++b) {
      const std::string name(kHumanoidBones[b].unity_name);
      AddTransform(bundle, "/VMC/Ext/Bone/Pos", name.c_str(), frame.bone_positions_m[b],
                   frame.bone_rotations[b]);
    }
    for (const VmcFrame::Bone& bone : frame.fingers) {
      AddTransform(bundle, "/VMC/Ext/Bone/Pos", bone.unity_name.c_str(), bone.position_m,
                   bone.rotation);
    }
  }
  if (lo_send_bundle(static_cast<lo_address>(address_), bundle) < 0) {
    ++send_failures_;
  } else {
    ++frames_sent_;
  }
  lo_bundle_free_recursive(bundle);
}

}  // namespace vnect
