#pragma once

#include <array>

#include "vnect/core/observation.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::fitting {

// Retargeting (paper §4.2): the bone lengths of P^L are replaced by the skeleton's while the bone
// directions of P^L are kept, walking out from the root. A bone is usable when both its ends are
// `present` and its parent end was retargeted; the joints below an unusable bone are marked not
// retargeted in `*retargeted` (if not null) and placed along the skeleton's rest direction, so
// callers drop them from the 3D term. Input and output are root-relative, mm.
Joints3D Retarget(const Skeleton& skeleton, const Joints3D& joints_mm,
                  const std::array<bool, kNumJoints>& present,
                  std::array<bool, kNumJoints>* retargeted = nullptr);

}  // namespace vnect::fitting
