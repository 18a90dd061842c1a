#include "vnect/regressor/blazepose/aux_landmark_smoother.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vnect::blazepose {
namespace {

double Alpha(double rate_hz, double cutoff_hz) {
  const double te = 1.0 / rate_hz;
  const double tau = 1.0 / (2 * std::numbers::pi * cutoff_hz);
  return 1.0 / (1.0 + tau / te);
}

}  // namespace

float AuxLandmarkSmoother::LowPass::Apply(float value, float alpha) {
  stored = initialized ? alpha * value + (1.0f - alpha) * stored : value;
  initialized = true;
  raw = value;
  return stored;
}

float AuxLandmarkSmoother::OneEuro::Apply(const AuxSmootherOptions& options, int64_t time_ns,
                                          double value_scale, float value) {
  if (last_time_ns >= time_ns) return value;
  if (last_time_ns != 0 && time_ns != 0) rate_hz = 1.0 / ((time_ns - last_time_ns) * 1e-9);
  last_time_ns = time_ns;
  const double speed = x.initialized ? (value - x.raw) * value_scale * rate_hz : 0.0;
  const double smoothed_speed = dx.Apply(speed, Alpha(rate_hz, options.derivative_cutoff_hz));
  const double cutoff = options.min_cutoff_hz + options.beta * std::fabs(smoothed_speed);
  return x.Apply(value, Alpha(rate_hz, cutoff));
}

AuxLandmarkSmoother::AuxLandmarkSmoother(const AuxSmootherOptions& options) : options_(options) {
  Reset();
}

void AuxLandmarkSmoother::Reset() {
  for (OneEuro& filter : filters_) filter = OneEuro{options_.initial_rate_hz, 0, {}, {}};
}

std::array<Point2f, 2> AuxLandmarkSmoother::Apply(const std::array<Point2f, 2>& points_px,
                                                  int64_t timestamp_us) {
  // Object scale: the side of the unscaled alignment square, 2·|p1 − p0| px, which MediaPipe
  // passes as OBJECT_SCALE_ROI ((width + height) / 2 of that square).
  const float dx = points_px[1].x - points_px[0].x;
  const float dy = points_px[1].y - points_px[0].y;
  const float object_scale = std::sqrt(dx * dx + dy * dy) * 2.0f;
  constexpr float kMinObjectScale = 1e-6f;
  if (object_scale < kMinObjectScale) return points_px;
  const double value_scale = 1.0f / object_scale;
  const int64_t time_ns = timestamp_us * 1000;
  std::array<Point2f, 2> out;
  for (int p = 0; p < 2; ++p) {
    out[p].x = filters_[2 * p].Apply(options_, time_ns, value_scale, points_px[p].x);
    out[p].y = filters_[2 * p + 1].Apply(options_, time_ns, value_scale, points_px[p].y);
  }
  return out;
}

}  // namespace vnect::blazepose
