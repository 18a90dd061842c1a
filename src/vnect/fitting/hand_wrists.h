#pragma once

#include "vnect/core/observation.h"

namespace vnect::fitting {

// The body's wrist and hand keypoints from the hand landmark network where it sees the hand
// (issue 9): its wrist landmark and the midpoint of its index and pinky knuckles (MCPs), the
// body's r_hand/l_hand, replace the body network's, with the hand's presence score as their
// confidence. The body network guesses a wrist it barely sees: on the webcam close-up
// (`upper_body_thumbs_up.mp4`) its right wrist keypoint lies a median 42 px from the hand
// network's wrist at confidence 0.1–0.3, so the fitted arm ended beside the hand and the fingers
// hanging from it were drawn next to the thumb. A hand is used when it is this frame's, with a
// score of at least `min_score`, and its wrist lies within `max_offset` hand lengths (wrist to
// middle knuckle, pixels) of the body's wrist keypoint; a hand found as both (hand_observations.h:
// FoundTwice) counts only for the arm whose wrist keypoint is nearer. Everything else of the
// observation is unchanged.
Observation WithWristsFromHands(const Observation& observation, double min_score,
                                double max_offset);

}  // namespace vnect::fitting
