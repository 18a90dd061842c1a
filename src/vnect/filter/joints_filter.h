#pragma once

#include <array>
#include <cstdint>

#include "vnect/core/observation.h"
#include "vnect/filter/one_euro_filter.h"

namespace vnect {

// 1-Euro filtering of whole 21-joint signals (paper §4.2): K_t (2D keypoints, pixels), and P^L_t
// or P^G_t (3D joints, mm). Each coordinate of each joint has its own filter; a joint marked
// missing keeps its state and is output as its last filtered position. Thread-compatible.
class Keypoints2DFilter {
 public:
  explicit Keypoints2DFilter(const OneEuroOptions& options) : filters_(2 * kNumJoints, options) {}

  // Filters the pixel positions; a keypoint with confidence 0 is missing. Confidences pass through.
  Keypoints2D Filter(const Keypoints2D& keypoints, int64_t timestamp_us);
  void Reset() { filters_.Reset(); }

 private:
  OneEuroFilterArray filters_;
};

class Joints3DFilter {
 public:
  explicit Joints3DFilter(const OneEuroOptions& options) : filters_(3 * kNumJoints, options) {}

  // Filters every joint with present[j] (all joints when `present` is null).
  Joints3D Filter(const Joints3D& joints_mm, int64_t timestamp_us,
                  const std::array<bool, kNumJoints>* present = nullptr);
  void Reset() { filters_.Reset(); }

 private:
  OneEuroFilterArray filters_;
};

}  // namespace vnect
