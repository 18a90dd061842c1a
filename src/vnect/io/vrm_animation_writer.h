#pragma once

#include <ostream>

#include "vnect/core/status.h"
#include "vnect/io/skeletal_animation.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// The motion as a VRM Animation 1.0 (`--vrma out.vrma`, the glTF extension VRMC_vrm_animation,
// docs/animation_formats.md), which any VRM 1.0 avatar plays: a .glb with the skeleton's joints as
// nodes in its rest pose, which is the T-pose facing +Z, Y up, standing on the floor, with no node
// rotation, as VRM's rest pose is (io/skeletal_animation.h); one animation (the hips' translation,
// every joint's rotation, a key per frame); and the extension mapping VRM's humanoid bones onto
// the nodes (io/vrm_humanoid.h). Fails when the skeleton lacks a bone VRM requires.
Status WriteVrmAnimation(const Skeleton& skeleton, const SkeletalAnimation& animation,
                         std::ostream& out);

}  // namespace vnect
