#include "vnect/pipeline/cnn_tracker_options.h"

namespace vnect {

SkeletonTrackerOptions CnnTrackerOptions() {
  SkeletonTrackerOptions options;
  options.global_filter.min_cutoff_hz = 3.0;
  options.global_filter.beta = 2e-3;  // Per mm/s: 2 Hz more cutoff per m/s of joint speed.
  options.local_filter.d_cutoff_hz = 2.0;
  options.root_filter.measurement_sigma_xy_mm = 50.0;
  options.root_filter.measurement_sigma_z_mm = 1500.0;
  return options;
}

}  // namespace vnect
