#include "vnect/tracking/box_tracker.h"

#include <algorithm>
#include <limits>
#include <string>

#include <glog/logging.h>

namespace vnect::tracking {

Status BoxTrackerOptions::Validate() const {
  if (!(vertical_margin >= 0) || !(horizontal_margin >= 0)) {
    return InvalidArgumentError("box tracker: margins must be >= 0");
  }
  if (!(momentum >= 0 && momentum < 1)) {
    return InvalidArgumentError("box tracker: momentum must be in [0, 1), got " +
                                std::to_string(momentum));
  }
  if (!(min_confidence >= 0 && min_confidence <= 1)) {
    return InvalidArgumentError("box tracker: min_confidence must be in [0, 1]");
  }
  if (min_keypoints < 2) return InvalidArgumentError("box tracker: min_keypoints must be >= 2");
  if (search_frames < 1) return InvalidArgumentError("box tracker: search_frames must be >= 1");
  if (!(min_box_size_px > 0)) return InvalidArgumentError("box tracker: min_box_size_px must be > 0");
  return OkStatus();
}

std::optional<BoundingBox> BoxAroundKeypoints(const Keypoints2D& keypoints,
                                              const BoxTrackerOptions& options) {
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -x_min, y_max = -x_min;
  double x_sum = 0.0;
  int count = 0;
  for (const Keypoint2D& k : keypoints) {
    if (!(k.confidence >= options.min_confidence) || !k.px.allFinite()) continue;
    x_min = std::min(x_min, k.px.x());
    x_max = std::max(x_max, k.px.x());
    y_min = std::min(y_min, k.px.y());
    y_max = std::max(y_max, k.px.y());
    x_sum += k.px.x();
    ++count;
  }
  if (count < options.min_keypoints) return std::nullopt;
  const double width = std::max(x_max - x_min, options.min_box_size_px);
  const double height = std::max(y_max - y_min, options.min_box_size_px);
  const double half_width = 0.5 * width * (1.0 + options.horizontal_margin);
  const double half_height = 0.5 * height * (1.0 + options.vertical_margin);
  // §4.1: "the BB is shifted horizontally to the centroid of the 2D predictions".
  const double centre_x = x_sum / count;
  const double centre_y = 0.5 * (y_min + y_max);
  return BoundingBox{centre_x - half_width, centre_y - half_height, centre_x + half_width,
                     centre_y + half_height};
}

BoundingBox RegionAround(const BoundingBox& box, double width_over_height) {
  CHECK_GT(width_over_height, 0.0);
  double width = box.width(), height = box.height();
  if (width < height * width_over_height) {
    width = height * width_over_height;
  } else {
    height = width / width_over_height;
  }
  const double cx = 0.5 * (box.x_min + box.x_max), cy = 0.5 * (box.y_min + box.y_max);
  return {cx - 0.5 * width, cy - 0.5 * height, cx + 0.5 * width, cy + 0.5 * height};
}

BoxTracker::BoxTracker(const BoxTrackerOptions& options) : options_(options) {
  CHECK(options_.Validate().ok()) << options_.Validate().ToString();
}

bool BoxTracker::Update(const Keypoints2D& keypoints) {
  const std::optional<BoundingBox> fresh = BoxAroundKeypoints(keypoints, options_);
  if (!fresh) {
    Reset();
    return false;
  }
  if (!box_) {
    box_ = fresh;
  } else {
    // §4.1: corners averaged with the previous frame's box, momentum 0.75.
    const double m = options_.momentum;
    box_->x_min = m * box_->x_min + (1 - m) * fresh->x_min;
    box_->y_min = m * box_->y_min + (1 - m) * fresh->y_min;
    box_->x_max = m * box_->x_max + (1 - m) * fresh->x_max;
    box_->y_max = m * box_->y_max + (1 - m) * fresh->y_max;
  }
  ++frames_seen_;
  return true;
}

void BoxTracker::Reset() {
  box_.reset();
  frames_seen_ = 0;
}

}  // namespace vnect::tracking
