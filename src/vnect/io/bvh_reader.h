#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vnect/core/status.h"

namespace vnect {

// One channel of a BVH joint, in the order the file lists them.
enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;
  int parent = -1;                                   // Index into BvhClip::joints; -1 for the root.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // In the parent's frame, file units.
  std::vector<BvhChannel> channels;                  // 0, 3 or 6 (any order, any subset).
  int first_channel = 0;                             // Column of channels[0] in a frame row.
  std::optional<Eigen::Vector3d> end_site;           // "End Site" OFFSET, in this joint's frame.
};

// A BVH file as written: the hierarchy in file order (parents before children) and the raw
// channel values of every frame. Units are the file's (often cm or inches), axes the file's.
struct BvhClip {
  std::string path;
  std::vector<BvhJoint> joints;
  int num_channels = 0;
  double frame_time_s = 0.0;   // As the file says; it may be wrong (see docs/data_formats.md).
  std::vector<double> motion;  // num_frames() × num_channels, row-major.

  int num_frames() const {
    return num_channels == 0 ? 0 : static_cast<int>(motion.size() / num_channels);
  }
  std::span<const double> frame(int index) const;
  // Index of the joint with this exact name, or -1.
  int FindJoint(std::string_view name) const;
};

// Parses a BVH file. Errors name the file, the line and what was expected (a missing brace, a
// bad number, a frame with the wrong number of values, a Frames: count that does not match).
StatusOr<BvhClip> ReadBvh(const std::string& path);
// The same for text already in memory; `name` is used in error messages.
StatusOr<BvhClip> ParseBvh(std::string_view text, const std::string& name);

// The world transform of every joint at one frame, in file units and axes: x_world = T * x_joint.
// A joint's local transform is translation then rotation; the rotation composes the rotation
// channels in listed order (intrinsic: "Zrotation Xrotation Yrotation" is Rz·Rx·Ry), and position
// channels, where present, give the joint's translation in its parent's frame in place of OFFSET
// (as Blender's and three.js's importers read them; an axis without a channel keeps OFFSET's
// value). Some exporters mean the root's position channels relative to the root's OFFSET
// instead; MocapClipFromBvh detects that case.
std::vector<Eigen::Isometry3d> BvhForwardKinematics(const BvhClip& clip, int frame);

}  // namespace vnect
