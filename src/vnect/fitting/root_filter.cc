#include "vnect/fitting/root_filter.h"

#include <cmath>

#include <glog/logging.h>

namespace vnect::fitting {

Status RootFilterOptions::Validate() const {
  for (double v : {acceleration_sigma, measurement_sigma_xy_mm, measurement_sigma_z_mm,
                   initial_velocity_sigma_mm_per_s}) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      return InvalidArgumentError("root filter sigmas must be finite and > 0");
    }
  }
  return OkStatus();
}

RootFilter::RootFilter(const RootFilterOptions& options) : options_(options) {
  CHECK(options.Validate().ok()) << options.Validate().ToString();
  axes_[0].measurement_variance = axes_[1].measurement_variance =
      options.measurement_sigma_xy_mm * options.measurement_sigma_xy_mm;
  axes_[2].measurement_variance = options.measurement_sigma_z_mm * options.measurement_sigma_z_mm;
}

Eigen::Vector3d RootFilter::velocity_mm_per_s() const {
  return {axes_[0].velocity, axes_[1].velocity, axes_[2].velocity};
}

Eigen::Vector3d RootFilter::Filter(const Eigen::Vector3d& root_mm, int64_t timestamp_us) {
  if (!initialized_ || timestamp_us <= last_timestamp_us_) {
    initialized_ = true;
    last_timestamp_us_ = timestamp_us;
    const double velocity_variance =
        options_.initial_velocity_sigma_mm_per_s * options_.initial_velocity_sigma_mm_per_s;
    for (int i = 0; i < 3; ++i) {
      Axis& axis = axes_[i];
      axis.position = root_mm[i];
      axis.velocity = 0.0;
      axis.covariance << axis.measurement_variance, 0.0, 0.0, velocity_variance;
    }
    return root_mm;
  }
  const double dt = static_cast<double>(timestamp_us - last_timestamp_us_) * 1e-6;
  last_timestamp_us_ = timestamp_us;
  Eigen::Matrix2d transition;
  transition << 1.0, dt, 0.0, 1.0;
  const double q = options_.acceleration_sigma * options_.acceleration_sigma;
  Eigen::Matrix2d process_noise;
  process_noise << q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt * dt / 2.0, q * dt;
  Eigen::Vector3d filtered;
  for (int i = 0; i < 3; ++i) {
    Axis& axis = axes_[i];
    // Predict with constant velocity, then update with the measured position (H = [1 0]).
    axis.position += dt * axis.velocity;
    Eigen::Matrix2d p = transition * axis.covariance * transition.transpose() + process_noise;
    const Eigen::Vector2d gain = p.col(0) / (p(0, 0) + axis.measurement_variance);
    const double innovation = root_mm[i] - axis.position;
    axis.position += gain[0] * innovation;
    axis.velocity += gain[1] * innovation;
    p -= gain * p.row(0);
    axis.covariance = 0.5 * (p + p.transpose());  // Keep it symmetric against round-off.
    filtered[i] = axis.position;
  }
  return filtered;
}

}  // namespace vnect::fitting
