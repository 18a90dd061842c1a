#pragma once

#include <nlohmann/json.hpp>

#include "vnect/core/pose.h"
#include "vnect/output/frame_result.h"

namespace vnect {

// The one person a single-person output (today's every output: one pose line, one BVH, one VMC
// stream per frame) writes: the first person in view, or nullptr when nobody is.
const PersonResult* SinglePerson(const FrameResult& result);

// That person's pose, or, when nobody is in view, a pose stamped with the frame's index and time
// in state kUntracked (no skeleton is invented).
SkeletonPose SinglePersonPose(const FrameResult& result);

// That pose as a pose line (io/pose_jsonl.h); with the hand path on (--hands), a line that is not
// untracked also has the person's "hands" (io/hands_json.h).
nlohmann::json SinglePersonPoseLine(const FrameResult& result);

}  // namespace vnect
