#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/io/jsonl.h"

namespace vnect {

// The pose line (docs/data_formats.md), one per frame:
//   {"frame", "timestamp_us", "state": "tracked" | "detected" | "untracked",
//    "joints_3d_global": [[x,y,z] ×21] (mm, camera space), "root_mm": [x,y,z],
//    "joints_3d": [[x,y,z] ×21] (root-relative, mm), "joint_rotations": [[w,x,y,z] ×21]
//    (unit quaternions, each joint relative to its parent, the root's in camera space),
//    "fit": {"iterations", "cost", "time_us"},
//    optional "joint_confidence": [c ×21] (how much each fitted joint is observed, [0, 1]),
//    optional "keypoints_2d": [[u,v,conf] ×21],
//    optional "box": [x_min, y_min, x_max, y_max],
//    optional "ground": {"normal": [x,y,z] | null, "offset_mm": d | null,
//                        "state": "estimating" | "estimated" | "given"} (camera space, n·p + d = 0),
//    optional "contacts": {"r_ankle", "r_toe", "l_ankle", "l_toe": bool},
//    optional "joints_3d_world": [[x,y,z] ×21] (mm, floor frame),
//    optional "hand_joints_3d_global", "hand_joint_rotations", "hands_tracked" (the fitted
//    fingers, io/fitted_hands_json.h)}
// An "untracked" line has only frame, timestamp_us and state.

// Which optional parts a writer emits.
struct PoseLineOptions {
  // Write "joint_rotations" (off for truth files, whose source has no 21-joint rotations).
  bool rotations = true;
  // Write "fit" (off for truth files and for estimates that were not fitted).
  bool fit = true;
};

std::string_view TrackingStateName(TrackingState state);

nlohmann::json PoseToJson(const SkeletonPose& pose, const PoseLineOptions& options = {});
// Parses a pose line. Only frame, timestamp_us and (unless untracked) joints_3d_global are
// required; a missing "state" means tracked, a missing root_mm is the pelvis of
// joints_3d_global, a missing joints_3d is joints_3d_global − root_mm, missing rotations are
// identity, a missing fit is zeros. So truth files and other tools' outputs read as poses.
StatusOr<SkeletonPose> PoseFromJson(const nlohmann::json& line, const jsonl::Location& where);

// Streams pose lines, checking that frame and timestamp_us strictly increase.
class PoseReader {
 public:
  static StatusOr<PoseReader> Open(const std::string& path);
  StatusOr<std::optional<SkeletonPose>> Next();

 private:
  explicit PoseReader(jsonl::LineReader lines) : lines_(std::move(lines)) {}

  jsonl::LineReader lines_;
  jsonl::OrderCheck order_;
};

StatusOr<std::vector<SkeletonPose>> ReadPoses(const std::string& path);

// Writes one line (with a trailing newline).
void WritePoseLine(const SkeletonPose& pose, std::ostream& out,
                   const PoseLineOptions& options = {});

}  // namespace vnect
