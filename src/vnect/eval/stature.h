#pragma once

#include <span>

#include "vnect/core/observation.h"
#include "vnect/core/status.h"

namespace vnect {

// A person's stature as the back end means it, measured from their motion: the skeleton that
// SkeletonCalibrator (skeleton/skeleton_calibrator.h) builds from every given frame of
// root-relative joints (all joints present, the default proportions as the base), standing in its
// rest pose, Skeleton::HeightMm(): head top to the lower ankle, over 1 − 0.039 (the ankle's
// height above the ground in average anthropometry). So it is the height that
// `vnect fit --person-height-mm` scales a calibrated skeleton to: a back end that calibrated the
// proportions exactly and scaled them to this height would reproduce the person's bones.
// It depends only on the bone lengths (and the shapes of the pelvis and neck groups), not on the
// poses, so it measures a fitted skeleton's size as well as the truth's. Exact joints (the mocap,
// a rigid fitted skeleton) have no length spread for the calibrator to remove; the mocap's
// multi-joint "bones" (docs/data_formats.md, "Rigidity") vary by ~1 mm, which moves it by < 0.1 mm.
// Fails if there is no frame.
StatusOr<double> StatureMm(std::span<const Joints3D> joints_root_relative_mm);

}  // namespace vnect
