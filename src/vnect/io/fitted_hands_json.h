#pragma once

#include <nlohmann/json.hpp>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/io/jsonl.h"

// The fitted fingers in a pose line (docs/data_formats.md, issue 9), present when the fit had hands
// on (SkeletonPose::hands_tracked set):
//   "hand_joints_3d_global": [[x, y, z] ×40]  (mm, camera space),
//   "hand_joint_rotations": [[w, x, y, z] ×40] (each relative to its parent, as joint_rotations),
//   "hands_tracked": {"left": bool, "right": bool}
// in the id order of skeleton/hand_topology.h: ids 21..40 the right hand, 41..60 the left, each
// thumb CMC, MCP, IP, tip, then index, middle, ring, pinky MCP, PIP, DIP, tip. false: the hand is
// not seen and holds (or turns to) the relaxed pose.
namespace vnect::jsonl {

// Adds the fields to `line` when `pose` has them.
void AddFittedHands(const SkeletonPose& pose, bool rotations, nlohmann::json* line);

// Reads them from `line` when present (all three, with equal lengths) into `pose`.
Status ReadFittedHands(const nlohmann::json& line, const Location& where, SkeletonPose* pose);

}  // namespace vnect::jsonl
