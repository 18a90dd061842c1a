#pragma once

#include <nlohmann/json.hpp>

#include "vnect/core/pose.h"
#include "vnect/output/frame_result.h"

namespace vnect {

// The one person a single-person output (with --max-people 1 every output: one pose line, one
// BVH, one VMC stream per frame) writes: the first person in view, or nullptr when nobody is.
const PersonResult* SinglePerson(const FrameResult& result);

// The person in view with the lowest id (the VMC stream's choice among several), or with `id`;
// nullptr when there is none.
const PersonResult* LowestIdPerson(const FrameResult& result);
const PersonResult* PersonWithId(const FrameResult& result, int id);

// That person's pose, or, when nobody is in view, a pose stamped with the frame's index and time
// in state kUntracked (no skeleton is invented).
SkeletonPose SinglePersonPose(const FrameResult& result);
SkeletonPose PoseOrUntracked(const FrameResult& result, const PersonResult* person);

// The frame as a single-person output of one person sees it: `person` alone in view, or nobody
// (the frame, skeletons, camera and times are shared, not copied: the image is reference-counted).
FrameResult FrameWithOnly(const FrameResult& result, const PersonResult* person);

// A person's pose line (io/pose_jsonl.h; untracked, stamped with the frame, when `person` is
// null); with the hand path on (--hands), a line that is not untracked also has the person's
// "hands" (io/hands_json.h). The several-people line (people_line.h) is made of these.
nlohmann::json PersonPoseLine(const FrameResult& result, const PersonResult* person);

// The first person's pose line, as above.
nlohmann::json SinglePersonPoseLine(const FrameResult& result);

}  // namespace vnect
