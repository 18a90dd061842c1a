#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/geometry/frame_transform.h"
#include "vnect/io/atomic_output_file.h"
#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/skeleton/skeleton_topology.h"

namespace vnect {

struct BvhWriterOptions {
  // Seconds per frame written as `Frame Time:`; > 0. Use the stream's frame interval.
  double frame_time_s = 1.0 / 30.0;
  // File units per millimetre: 0.1 writes centimetres (the default, as most BVH files and
  // importers expect), 1.0 millimetres. > 0.
  double units_per_mm = 0.1;
  // Write every frame in the floor frame (geometry/floor_frame.h: Y up, the person standing on
  // the grid) once the poses carry one; false: in BvhFromCamera(), tilted with the camera's pitch.
  bool floor_frame = true;

  Status Validate() const;
};

// The transform a pose is written in: its own floor frame (as a BVH transform) when `floor_frame`
// and it has one, else `fallback` (BvhFromCamera(), or the first floor frame of the file for the
// frames before the floor was known).
FrameTransform BvhFromCameraFor(const SkeletonPose& pose, bool floor_frame,
                                const FrameTransform& fallback);
// The first floor frame among `poses` as a BVH transform, or BvhFromCamera() if none has one.
FrameTransform FirstBvhFromCamera(std::span<const SkeletonPose> poses, bool floor_frame);

// The BVH this project writes (the rules Blender's and three.js's importers need, docs/
// data_formats.md): one ROOT (the pelvis) with `Xposition Yposition Zposition Zrotation Xrotation
// Yrotation`; every other joint of the skeleton's topology (the body's 21, and e.g. the fingers
// after them) a JOINT with `Zrotation Xrotation Yrotation` (channels compose in listed order,
// R = Rz·Rx·Ry), children in id order; leaf joints end in a short End Site along their bone; `{`
// and `}` on their own lines; names are the topology's snake_case joint names (core/joints.h,
// skeleton/hand_topology.h); `Frame Time:` with 8 decimals;
// exactly one frame line per pose. The rest pose (OFFSETs) is the skeleton's T-pose in BVH axes (Y
// up, facing +Z: BvhFromCamera() of the skeleton's camera-aligned rest pose). Each frame's root
// position and orientation are written in the frame `bvh_from_camera` given with it
// (geometry/output_frames.h: BvhFromCamera() for camera space turned Y-up; a floor frame's
// transform later). Frames whose pose is untracked repeat the last tracked pose (the rest pose at
// the camera origin before the first).
//
// Streams frames to disk with bounded memory: frame lines go to `path.frames.tmp` as they come; the
// hierarchy, which needs the skeleton as it ended (calibration may change it mid-run), and the
// frame count are written at Finish(), which then appends the frame lines and commits `path`
// atomically (AtomicOutputFile). Without Finish() no file is left. Thread-compatible.
class BvhFileWriter {
 public:
  // Creates both temporaries; fails if they cannot be created. The frames' channels are those of
  // `topology`: the poses carry its joints beyond the body's (SkeletonPose::extra_joint_rotations).
  static StatusOr<std::unique_ptr<BvhFileWriter>> Open(
      const std::string& path, const BvhWriterOptions& options,
      std::shared_ptr<const SkeletonTopology> topology = SkeletonTopology::Body());
  ~BvhFileWriter();

  // Appends one frame. Fails on a tracked pose with a non-finite root or with other joints than the
  // topology's, or when writing fails.
  Status WriteFrame(const SkeletonPose& pose, const FrameTransform& bvh_from_camera);
  // Writes `skeleton` (the skeleton the poses were fitted with, of the writer's topology) as the
  // hierarchy, then every frame, and commits the file. Call once.
  Status Finish(const Skeleton& skeleton);

  int64_t frames() const { return frames_; }
  const std::string& path() const { return out_.path(); }

 private:
  BvhFileWriter(AtomicOutputFile out, const BvhWriterOptions& options,
                std::shared_ptr<const SkeletonTopology> topology);

  AtomicOutputFile out_;
  BvhWriterOptions options_;
  std::string frames_path_;
  std::ofstream frames_out_;
  int64_t frames_ = 0;
  std::shared_ptr<const SkeletonTopology> topology_;
  std::vector<int> channel_order_;  // Joints in the hierarchy's order.
  // The pose an untracked frame repeats (camera space).
  Eigen::Vector3d root_mm_ = Eigen::Vector3d::Zero();
  JointRotations rotations_;
};

// The same BVH for poses held in memory (of the skeleton's topology), written to `out`: each frame in its floor frame
// (options.floor_frame), the frames before the first floor frame in that one, or every frame in
// BvhFromCamera() when no pose has a floor frame.
Status WriteBvh(const Skeleton& skeleton, std::span<const SkeletonPose> poses,
                const BvhWriterOptions& options, std::ostream& out);

}  // namespace vnect
