#pragma once

#include "vnect/core/pose.h"
#include "vnect/output/frame_result.h"

namespace vnect {

// The one person a single-person output (today's every output: one pose line, one BVH, one VMC
// stream per frame) writes: the first person in view, or nullptr when nobody is.
const PersonResult* SinglePerson(const FrameResult& result);

// That person's pose, or, when nobody is in view, a pose stamped with the frame's index and time
// in state kUntracked (no skeleton is invented).
SkeletonPose SinglePersonPose(const FrameResult& result);

}  // namespace vnect
