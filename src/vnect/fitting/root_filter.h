#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "vnect/core/status.h"

namespace vnect::fitting {

struct RootFilterOptions {
  // Process noise: the root's acceleration is white noise of this spectral density per axis,
  // mm/s² per √Hz (the continuous white-noise-acceleration model). Higher: follows speed changes
  // (steps, stops, a sprint's start) sooner and smooths less. Tuned on `vnect synth` data
  // (docs/fitting.md). > 0.
  double acceleration_sigma = 3000.0;
  // Noise of the fitted root per frame, mm; > 0. x and y are pinned by the image (a pixel is a
  // few mm at 4 m); the depth z only through the person's apparent size, so its per-frame fit
  // scatters by a hundred mm or more on the synthetic data and is weighted that much less (500 mm
  // while the calibrated skeleton was biased small and the per-frame depth worse than raw; 300
  // since, tuned on the table of docs/fitting.md: 200 and 300 hold on 36 of 37 clips, 100 and
  // 500 give a lower worst acceleration ratio or one more failing clip).
  double measurement_sigma_xy_mm = 20.0;
  double measurement_sigma_z_mm = 300.0;
  // Standard deviation of the velocity before the second frame, mm/s (a brisk walk); > 0.
  double initial_velocity_sigma_mm_per_s = 2000.0;

  Status Validate() const;
};

// A constant-velocity Kalman filter on the root position d (camera space, mm): one independent
// (position, velocity) filter per axis. A low-pass (a 1-Euro filter, or a fit prior on velocity)
// trails a person walking towards the camera by an amount that grows with the speed; a
// constant-velocity model predicts that motion and has no lag at constant speed, so the weakly
// observed depth can be smoothed hard without falling behind a walker. Handles any Δt (missing
// frames). The first sample passes through. Thread-compatible.
class RootFilter {
 public:
  explicit RootFilter(const RootFilterOptions& options);  // CHECKs options.Validate().

  // Filters the root measured at `timestamp_us` (increasing between Reset()s; a non-increasing
  // one restarts the filter) and returns the filtered position.
  Eigen::Vector3d Filter(const Eigen::Vector3d& root_mm, int64_t timestamp_us);
  // Forgets all state: the next sample passes through.
  void Reset() { initialized_ = false; }

  bool initialized() const { return initialized_; }
  // The filtered velocity, mm/s; meaningful only when initialized().
  Eigen::Vector3d velocity_mm_per_s() const;

 private:
  struct Axis {
    double position = 0.0;        // mm.
    double velocity = 0.0;        // mm/s.
    Eigen::Matrix2d covariance;   // Of (position, velocity).
    double measurement_variance;  // mm².
  };

  RootFilterOptions options_;
  bool initialized_ = false;
  int64_t last_timestamp_us_ = 0;
  std::array<Axis, 3> axes_;
};

}  // namespace vnect::fitting
