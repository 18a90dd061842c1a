#include "vnect/eval/mocap_floor.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace vnect {

Status MocapFloorOptions::Validate() const {
  if (!(planted_speed_mm_per_s > 0) || !std::isfinite(planted_speed_mm_per_s)) {
    return InvalidArgumentError("planted toe speed must be finite and > 0 mm/s");
  }
  if (!(quantile > 0 && quantile < 1)) return InvalidArgumentError("floor quantile must be in (0, 1)");
  return OkStatus();
}

StatusOr<double> MocapFloorHeightMm(const MocapClip& clip, const MocapFloorOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (!(clip.frame_time_s > 0)) return InvalidArgumentError(clip.path + ": frame time must be > 0");
  const double max_step_mm = options.planted_speed_mm_per_s * clip.frame_time_s;
  std::vector<double> heights_mm;
  for (size_t t = 0; t + 1 < clip.frames_mm.size(); ++t) {
    for (const Joint toe : {kRightToe, kLeftToe}) {
      if ((clip.frames_mm[t + 1][toe] - clip.frames_mm[t][toe]).norm() < max_step_mm) {
        heights_mm.push_back(clip.frames_mm[t][toe].y());
      }
    }
  }
  if (heights_mm.empty()) {
    return FailedPreconditionError(clip.path + ": no planted toe (slower than " +
                                   std::to_string(options.planted_speed_mm_per_s) +
                                   " mm/s) to find the floor from");
  }
  const auto nth = heights_mm.begin() +
                   static_cast<std::ptrdiff_t>(options.quantile * static_cast<double>(heights_mm.size()));
  std::nth_element(heights_mm.begin(), nth, heights_mm.end());
  return *nth;
}

}  // namespace vnect
