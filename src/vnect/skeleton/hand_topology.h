#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "vnect/skeleton/skeleton_topology.h"

namespace vnect {

// The fingers of one hand as a subtree under the body's r_hand / l_hand (issue 9, item 3), in
// MediaPipe's hand-landmark order without the wrist: thumb CMC, MCP, IP, tip; then index, middle,
// ring and pinky MCP, PIP, DIP, tip. 20 joints a hand: the 15 that turn a finger bone (Unity's 15
// finger bones, proximal to distal) and the 5 tips, leaves that carry the last bone's length.
inline constexpr int kNumHandJoints = 20;

inline constexpr std::array<std::string_view, kNumHandJoints> kHandJointName = {
    "thumb_cmc",  "thumb_mcp",  "thumb_ip",   "thumb_tip",  "index_mcp", "index_pip", "index_dip",
    "index_tip",  "middle_mcp", "middle_pip", "middle_dip", "middle_tip", "ring_mcp", "ring_pip",
    "ring_dip",   "ring_tip",   "pinky_mcp",  "pinky_pip",  "pinky_dip", "pinky_tip"};

// Parent of each hand joint within the hand; -1: the body's hand joint (r_hand / l_hand).
inline constexpr std::array<int, kNumHandJoints> kHandJointParent = {
    -1, 0, 1, 2, -1, 4, 5, 6, -1, 8, 9, 10, -1, 12, 13, 14, -1, 16, 17, 18};

enum class HandSide { kRight, kLeft };

// The body of core/joints.h (ids 0..20) with both hands attached: the right hand's joints are ids
// 21..40, the left's 41..60, named "r_" / "l_" + kHandJointName (r_thumb_cmc … l_pinky_tip).
const std::shared_ptr<const SkeletonTopology>& BodyWithHandsTopology();

// The id in BodyWithHandsTopology() of hand joint `index` (kHandJointName order) of `side`.
int HandJointId(HandSide side, int index);

// The rest offset (mm, skeleton.h's rest axes: arms sideways, palms down, thumbs forward, for an
// adult of about 1.7 m) of the joint named `name` ("r_index_pip" …), nullopt for a name that is no
// hand joint.
std::optional<Eigen::Vector3d> DefaultHandJointOffset(std::string_view name);

}  // namespace vnect
