#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vnect/core/observation.h"
#include "vnect/core/status.h"
#include "vnect/io/bvh_reader.h"

namespace vnect {

// How to turn a BVH file into the 21 joints.
struct MocapClipOptions {
  // Millimetres per file unit; 0 = detect from the skeleton's size (see MocapClip::unit_name).
  double unit_mm = 0.0;
  // Seconds per frame; 0 = the file's "Frame Time" (which some files get wrong, e.g.
  // cmu_secondlife/05_01_walk.bvh says 25 fps but holds 120 fps motion).
  double frame_time_s = 0.0;
  // Drop leading frames that end in a jump no body can make (some clips start with a rest or
  // T-pose frame somewhere else: cmu/01_01 moves a hand 0.7 m between frames 0 and 1 at 120 Hz,
  // cmu_iclone_ccrig/007_12 a foot 2.9 m). A jump is a joint faster than max_joint_speed_m_s
  // between consecutive frames; only the first max(10, 5 %) frames are searched.
  bool trim_leading_jumps = true;
  double max_joint_speed_m_s = 15.0;  // > 0; sprinting feet and hands stay below ~10 m/s.

  Status Validate() const;
};

// A motion-capture clip on the project's 21 joints (core/joints.h): millimetres, a right-handed
// Y-up world (the file's origin, rotated so the person stands along +Y), one Joints3D per frame.
struct MocapClip {
  std::string path;
  std::string rig;        // The rig family the joints were mapped from, e.g. "cmu31".
  double unit_mm = 1.0;   // Millimetres per file unit that was used.
  std::string unit_name;  // "cm", "inch", "cmu (inch/0.45)", ... or "unknown (scaled to 1.70 m)".
  std::string up_axis;    // The file's axis that became +Y: "+y", "+z", ...
  // Whether the root's position channels were read as relative to its OFFSET (see
  // MocapClipFromBvh).
  bool root_offset_added = false;
  int trimmed_leading_frames = 0;  // Frames dropped by trim_leading_jumps.
  double frame_time_s = 0.0;
  std::vector<Joints3D> frames_mm;
};

// Maps a parsed BVH clip onto the 21 joints. Supported rig families, recognised by joint names:
// CMU 31-joint (both naming schemes), the 100-joint Character Creator rig, Bandai Namco 22-joint,
// SecondLife / MakeHuman-style "hip/abdomen" rigs, and MotionBuilder "Character1_" rigs. Joints a
// rig lacks (head_top, hands, toes where End Sites are missing or zero-length) are derived by
// extending the joint's incoming bone (see the table in mocap_clip.cc). Units: the skeleton's
// pelvis–spine–neck + leg length is compared with a 1.70 m person's (1340 mm): the rig family's
// usual unit (CMU: inch/0.45, the others: cm) if within 35 %, else the nearest of mm, cm, dm, m,
// inch, foot within 20 %, else the clip is scaled to that size. The up axis is the file axis
// closest to the mean (head_top − ankles) direction. The root's position channels replace its
// OFFSET unless adding it puts the feet nearer the floor.
StatusOr<MocapClip> MocapClipFromBvh(const BvhClip& bvh, const MocapClipOptions& options = {});
StatusOr<MocapClip> LoadMocapClip(const std::string& path, const MocapClipOptions& options = {});

}  // namespace vnect
