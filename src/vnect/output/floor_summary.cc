#include "vnect/output/floor_summary.h"

#include <cmath>
#include <cstdio>

#include "vnect/geometry/floor_frame.h"

namespace vnect {

bool FloorSummary::Note(int64_t frame, const std::optional<GroundEstimate>& ground) {
  if (!ground.has_value()) return false;
  grounded_ = true;
  if (ground->state == GroundState::kEstimating || !ground->plane.has_value()) return false;
  if (!known_from_frame_.has_value()) known_from_frame_ = frame;
  last_known_ = ground;
  return true;
}

std::string FloorSummary::Line() const {
  if (!grounded_) return "";
  if (!last_known_.has_value()) {
    return "floor: never estimated (no foot stood still long enough): no world joints, the BVH in "
           "the camera's frame\n";
  }
  const CameraPoseOverFloor camera = CameraPoseOverToePlane(*last_known_->plane);
  // Rounded as printed, + 0.0: no "-0.0" for a level camera.
  const double pitch_deg = std::round(camera.pitch_deg * 10.0) / 10.0 + 0.0;
  const double roll_deg = std::round(camera.roll_deg * 10.0) / 10.0 + 0.0;
  char line[320];
  if (last_known_->state == GroundState::kGiven) {
    std::snprintf(line, sizeof(line),
                  "floor: given: the camera %.0f mm above it, pitched down %.1f°, rolled %.1f°\n",
                  camera.height_mm, pitch_deg, roll_deg);
  } else {
    std::snprintf(line, sizeof(line),
                  "floor: estimated from frame %lld: the camera %.0f mm above it, pitched down "
                  "%.1f°, rolled %.1f° (--camera-height-mm %.0f --camera-pitch-deg %.1f gives it "
                  "to another run)\n",
                  static_cast<long long>(*known_from_frame_), camera.height_mm, pitch_deg,
                  roll_deg, camera.height_mm, pitch_deg);
  }
  return line;
}

}  // namespace vnect
