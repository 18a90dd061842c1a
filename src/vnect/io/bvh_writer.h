#pragma once

#include <ostream>
#include <span>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

struct BvhWriterOptions {
  // Seconds per frame written as `Frame Time:`; > 0. Use the stream's frame interval.
  double frame_time_s = 1.0 / 30.0;
  // File units per millimetre: 0.1 writes centimetres (the default, as most BVH files and
  // importers expect), 1.0 millimetres. > 0.
  double units_per_mm = 0.1;

  Status Validate() const;
};

// Writes the fitted skeleton as BVH (DESIGN.md's rules, which Blender's and three.js's importers
// need): one ROOT (the pelvis) with `Xposition Yposition Zposition Zrotation Xrotation Yrotation`;
// every other joint of the 21 a JOINT with `Zrotation Xrotation Yrotation` (channels compose in
// listed order, R = Rz·Rx·Ry); leaf joints end in a short End Site along their bone; `{` and `}`
// on their own lines; names are the snake_case joint names; `Frame Time:` with 8 decimals; exactly
// poses.size() frame lines. Axes: Y-up, the person facing +Z in the rest pose — camera space turned
// 180° about x (x' = x, y' = −y, z' = −z), so positions and rotations are conjugated by that turn.
// Frames whose pose is untracked repeat the last tracked pose (the rest pose at the camera origin
// before the first). The rest pose (OFFSETs) is the skeleton's T-pose.
Status WriteBvh(const Skeleton& skeleton, std::span<const SkeletonPose> poses,
                const BvhWriterOptions& options, std::ostream& out);

}  // namespace vnect
