#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/geometry/frame_transform.h"
#include "vnect/skeleton/humanoid_bones.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

struct VmcSenderOptions {
  // Receiver's address; loopback unless the user asks for another host (docs/architecture.md,
  // "Network sinks").
  std::string host = "127.0.0.1";
  // UDP port; 39539 is the VMC protocol's performer-to-marionette default.
  int port = 39539;

  Status Validate() const;
};

// Parses "[HOST:]PORT" (as given on the command line); the host defaults to loopback.
StatusOr<VmcSenderOptions> ParseVmcAddress(const std::string& address);

// A pose in the VMC protocol's frame (Unity's axes: left-handed, x right, y up, z forward; metres)
// for a humanoid in T-pose rest whose root stands on the floor under the hips. The axes come from
// `unity_from_camera` (geometry/output_frames.h: UnityFromCamera() puts the camera at the origin
// looking along −z, the person facing it).
struct VmcFrame {
  Eigen::Vector3d root_position_m = Eigen::Vector3d::Zero();  // Root/Pos; its rotation is identity.
  Eigen::Vector3d hips_position_m = Eigen::Vector3d::Zero();  // Hips' local position.
  // Local rotation of each bone of kHumanoidBones, in that order.
  std::array<Eigen::Quaterniond, kHumanoidBones.size()> bone_rotations{};
  // Local position of each bone (its joint's rest offset from the parent joint), in that order.
  std::array<Eigen::Vector3d, kHumanoidBones.size()> bone_positions_m{};
  // Unity's finger bones (kHumanoidFingerBones, the right hand's 15 then the left's) when the
  // pose has fitted fingers (a skeleton with hands, skeleton/hand_topology.h); else empty.
  struct Bone {
    std::string unity_name;  // "RightThumbProximal" … "LeftLittleDistal".
    Eigen::Quaterniond rotation;
    Eigen::Vector3d position_m;  // From the parent bone (the Hand bone for a finger's first).
  };
  std::vector<Bone> fingers;
};

// Converts a fitted pose of `skeleton` (the skeleton it was fitted with: its rest pose is the
// T-pose the rotations apply to, and its offsets are the bone positions sent). The root's position
// and orientation are mapped by `unity_from_camera` (mm to mm; any rigid or handedness-swapping
// transform, e.g. a floor frame's later); the rest pose's axes by UnityFromCamera() always, since
// the skeleton's rest pose is in camera axes (skeleton/skeleton.h).
VmcFrame ToVmcFrame(const SkeletonPose& pose, const Skeleton& skeleton,
                    const FrameTransform& unity_from_camera);

// Streams poses to a VMC receiver (VSeeFace, VMagicMirror, EVMC4U in Unity, ...) as OSC bundles
// over UDP: /VMC/Ext/OK, /VMC/Ext/T, /VMC/Ext/Root/Pos and one /VMC/Ext/Bone/Pos per bone.
// UDP has no connection: a receiver that is not listening yet just misses frames; failed sends
// are counted, not fatal, so the capture goes on. Thread-compatible.
class VmcSender {
 public:
  static StatusOr<std::unique_ptr<VmcSender>> Create(const VmcSenderOptions& options);
  ~VmcSender();

  // Sends one frame of a pose fitted with `skeleton` (ToVmcFrame); an untracked pose sends
  // /VMC/Ext/OK 0 only, so the avatar holds still.
  void Send(const SkeletonPose& pose, const Skeleton& skeleton,
            const FrameTransform& unity_from_camera);

  int64_t frames_sent() const { return frames_sent_; }
  int64_t send_failures() const { return send_failures_; }

 private:
  explicit VmcSender(void* address) : address_(address) {}

  void* address_;  // lo_address, kept opaque so that users of this header need no liblo.
  int64_t frames_sent_ = 0;
  int64_t send_failures_ = 0;
};

}  // namespace vnect
