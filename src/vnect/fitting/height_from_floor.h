#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/ground.h"

namespace vnect::fitting {

struct HeightFromFloorOptions {
  // Planted-toe samples, and the time they span, before the scale is known. >= 1, >= 0.
  int min_samples = 60;
  double min_duration_s = 2.0;
  // The scale is this quantile of the samples' ratios, (0, 1): a low one, as a still toe that is
  // not quite down (a heel-raised foot's, one about to leave) lies nearer the camera than where
  // its ray meets the floor and gives too large a ratio. On `vnect synth` data of 5 clips × 2
  // noise settings the median put the size 1–2.7 % high, 0.3 within −2.0 … +1.5 %
  // (docs/fitting.md, "The person's height from a known floor").
  double quantile = 0.3;
  // A scale further than this from 1 is taken for a floor that is not the person's (feet on a
  // box, a wrong camera height) and never given. (0, 1).
  double max_change = 0.3;
  // Only the newest this many samples count (a floor that never gives a scale must not make
  // every frame sort a growing list). >= min_samples.
  int max_samples = 1000;
  // Rays flatter than this (|normal · ray|) meet the floor too far off for their 2D noise. (0, 1).
  double min_ray_slope = 0.05;
};

// The person's size from a floor that is given (issue 13, "the root through the feet"). With the
// camera's height above the floor known, a planted toe's viewing ray meets the toe-joint plane at
// the toe's true distance; the fit, whose skeleton has the assumed height, puts the toe where the
// 2D size says, at that distance times assumed / true height. A low quantile over still toes of
// the first distance over the second is the factor that makes the assumed height the true one. An
// estimated floor gives nothing: it was found from the same fitted feet, at their scale.
// Thread-compatible.
class HeightFromFloor {
 public:
  explicit HeightFromFloor(const HeightFromFloorOptions& options = {});

  // One still, lowest toe of the filtered pose (camera space, mm) over the given toe-joint plane.
  void Add(const GroundPlane& toe_plane, const Eigen::Vector3d& toe_in_cam, int64_t timestamp_us);
  // The factor for the skeleton's size, once min_samples over min_duration_s are in and their
  // quantile is within max_change of 1.
  std::optional<double> Scale() const;

 private:
  HeightFromFloorOptions options_;
  std::vector<double> ratios_;
  std::optional<int64_t> first_us_;
  int64_t last_us_ = 0;
};

}  // namespace vnect::fitting
