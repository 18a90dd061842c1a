#include "vnect/eval/stature.h"

#include "vnect/skeleton/skeleton.h"
#include "vnect/skeleton/skeleton_calibrator.h"

namespace vnect {

StatusOr<double> StatureMm(std::span<const Joints3D> joints_root_relative_mm) {
  if (joints_root_relative_mm.empty()) return InvalidArgumentError("stature: no frames");
  VNECT_ASSIGN_OR_RETURN(const Skeleton base, Skeleton::Default());
  SkeletonCalibrator calibrator(base);
  std::array<bool, kNumJoints> present;
  present.fill(true);
  for (const Joints3D& joints : joints_root_relative_mm) calibrator.Add(joints, present);
  VNECT_ASSIGN_OR_RETURN(const Skeleton skeleton, calibrator.Build());
  return skeleton.HeightMm();
}

}  // namespace vnect
