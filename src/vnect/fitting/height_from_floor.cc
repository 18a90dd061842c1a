#include "vnect/fitting/height_from_floor.h"

#include <algorithm>
#include <cmath>

#include <glog/logging.h>

namespace vnect::fitting {

HeightFromFloor::HeightFromFloor(const HeightFromFloorOptions& options) : options_(options) {
  CHECK(options.min_samples >= 1 && options.max_samples >= options.min_samples &&
        options.min_duration_s >= 0.0 && options.quantile > 0.0 &&
        options.quantile < 1.0 && options.max_change > 0.0 &&
        options.max_change < 1.0 && options.min_ray_slope > 0.0 && options.min_ray_slope < 1.0)
      << "HeightFromFloorOptions out of range";
}

void HeightFromFloor::Add(const GroundPlane& toe_plane, const Eigen::Vector3d& toe_in_cam,
                          int64_t timestamp_us) {
  const double distance_mm = toe_in_cam.norm();
  if (!(distance_mm > 1.0)) return;
  const Eigen::Vector3d ray = toe_in_cam / distance_mm;
  // Along the ray the height falls by −normal · ray per mm; the camera is offset_mm up.
  const double fall_per_mm = -toe_plane.normal.dot(ray);
  if (!(fall_per_mm > options_.min_ray_slope)) return;
  ratios_.push_back(toe_plane.offset_mm / fall_per_mm / distance_mm);
  if (static_cast<int>(ratios_.size()) >= 2 * options_.max_samples) {
    ratios_.erase(ratios_.begin(), ratios_.end() - options_.max_samples);  // Amortised O(1).
  }
  if (!first_us_.has_value()) first_us_ = timestamp_us;
  last_us_ = timestamp_us;
}

std::optional<double> HeightFromFloor::Scale() const {
  if (static_cast<int>(ratios_.size()) < options_.min_samples) return std::nullopt;
  if ((last_us_ - *first_us_) * 1e-6 < options_.min_duration_s) return std::nullopt;
  std::vector<double> sorted = ratios_;
  const auto at = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() * options_.quantile);
  std::nth_element(sorted.begin(), at, sorted.end());
  if (std::abs(*at - 1.0) > options_.max_change) return std::nullopt;
  return *at;
}

}  // namespace vnect::fitting
