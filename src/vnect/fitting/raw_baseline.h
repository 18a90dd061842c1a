#pragma once

#include "vnect/core/observation.h"
#include "vnect/core/pose.h"
#include "vnect/geometry/camera.h"

namespace vnect::fitting {

// The per-frame baseline the back end is compared against (`vnect fit --raw`): the observed P^L
// as it is, placed at the root that best re-projects it onto K (SolveRootPosition over the joints
// with confidence > 0). No filtering, no skeleton, no temporal information. A frame whose root
// cannot be solved (fewer than 2 keypoints) is untracked. Rotations are identity.
SkeletonPose RawPoseFromObservation(const PinholeCamera& camera, const Observation& observation);

}  // namespace vnect::fitting
