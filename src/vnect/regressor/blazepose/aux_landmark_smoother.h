#pragma once

#include <array>
#include <cstdint>

#include "vnect/regressor/blazepose/pose_detection.h"

namespace vnect::blazepose {

// MediaPipe smooths the two auxiliary landmarks that place the next frame's region with a 1-Euro
// filter even when landmark smoothing is off (pose_landmark_filtering.pbtxt of the npm package's
// graph: min_cutoff 0.01, beta 10, derivative cutoff 1.0, speed measured in sizes of the
// alignment square 2·|p1 − p0|), so that the crop stays still while the person does. (Later
// MediaPipe releases use beta 1 and the points' bounding box; the reference video matches only
// the former.) To
// compute what MediaPipe computes we run the same filter, with MediaPipe's own variant of 1-Euro
// (util/filtering/one_euro_filter.cc), which differs from the authors' reference in filter/: the
// derivative is taken against the previous raw value, the speed is scaled by the inverse object
// size, a timestamp of 0 is skipped without updating state, and the low-pass state is float.
struct AuxSmootherOptions {
  double min_cutoff_hz = 0.01;       // Cutoff at rest.
  double beta = 10.0;                // Cutoff increase per (object sizes per second) of speed.
  double derivative_cutoff_hz = 1.0; // Cutoff of the speed estimate.
  double initial_rate_hz = 30.0;     // Sample rate assumed before two timestamps are known.
};

class AuxLandmarkSmoother {
 public:
  explicit AuxLandmarkSmoother(const AuxSmootherOptions& options = {});

  // Filters the two points, given in image pixels, at `timestamp_us`. Timestamps must increase;
  // a timestamp not after the previous one returns the points unfiltered, as MediaPipe does.
  std::array<Point2f, 2> Apply(const std::array<Point2f, 2>& points_px, int64_t timestamp_us);

  // Forget all state (MediaPipe resets when the pose is lost).
  void Reset();

 private:
  struct LowPass {
    bool initialized = false;
    float raw = 0.0f;
    float stored = 0.0f;
    float Apply(float value, float alpha);
  };
  struct OneEuro {
    double rate_hz = 0.0;
    int64_t last_time_ns = 0;
    LowPass x, dx;
    float Apply(const AuxSmootherOptions& options, int64_t time_ns, double value_scale,
                float value);
  };

  AuxSmootherOptions options_;
  std::array<OneEuro, 4> filters_;  // x and y of both points.
};

}  // namespace vnect::blazepose
