#include "vnect/filter/one_euro_filter.h"

#include <cmath>
#include <numbers>
#include <string>

namespace vnect {
namespace {

// Smoothing factor of an exponential low-pass with the given cutoff at the given sampling rate
// (Casiez 2012, eq. for α: 1 / (1 + τ / T_e), τ = 1 / (2π f_c)).
double Alpha(double cutoff_hz, double rate_hz) {
  const double tau_s = 1.0 / (2.0 * std::numbers::pi * cutoff_hz);
  const double te_s = 1.0 / rate_hz;
  return 1.0 / (1.0 + tau_s / te_s);
}

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Status OneEuroOptions::Validate() const {
  if (!PositiveFinite(min_cutoff_hz)) {
    return InvalidArgumentError("1-Euro min_cutoff_hz must be > 0, got " +
                                std::to_string(min_cutoff_hz));
  }
  if (!std::isfinite(beta) || beta < 0.0) {
    return InvalidArgumentError("1-Euro beta must be >= 0, got " + std::to_string(beta));
  }
  if (!PositiveFinite(d_cutoff_hz)) {
    return InvalidArgumentError("1-Euro d_cutoff_hz must be > 0, got " +
                                std::to_string(d_cutoff_hz));
  }
  if (!PositiveFinite(initial_rate_hz)) {
    return InvalidArgumentError("1-Euro initial_rate_hz must be > 0, got " +
                                std::to_string(initial_rate_hz));
  }
  return OkStatus();
}

OneEuroFilter::OneEuroFilter(const OneEuroOptions& options)
    : options_(options), rate_hz_(options.initial_rate_hz) {
  const Status status = options.Validate();
  CHECK(status.ok()) << status.ToString();
}

double OneEuroFilter::Filter(double value, int64_t timestamp_us) {
  if (!initialized_) {
    initialized_ = true;
    last_timestamp_us_ = timestamp_us;
    x_hat_ = value;
    dx_hat_ = 0.0;
    return value;
  }
  if (timestamp_us > last_timestamp_us_) {
    rate_hz_ = 1e6 / static_cast<double>(timestamp_us - last_timestamp_us_);
  }
  last_timestamp_us_ = timestamp_us;
  const double dx = (value - x_hat_) * rate_hz_;
  dx_hat_ += Alpha(options_.d_cutoff_hz, rate_hz_) * (dx - dx_hat_);
  const double cutoff_hz = options_.min_cutoff_hz + options_.beta * std::abs(dx_hat_);
  x_hat_ += Alpha(cutoff_hz, rate_hz_) * (value - x_hat_);
  return x_hat_;
}

void OneEuroFilter::Reset() {
  initialized_ = false;
  rate_hz_ = options_.initial_rate_hz;
  dx_hat_ = 0.0;
}

OneEuroFilterArray::OneEuroFilterArray(int size, const OneEuroOptions& options) {
  CHECK_GE(size, 0);
  filters_.assign(size, OneEuroFilter(options));
}

void OneEuroFilterArray::Filter(std::span<const double> values, int64_t timestamp_us,
                                std::span<double> filtered, std::span<const bool> present) {
  CHECK_EQ(values.size(), filters_.size());
  CHECK_EQ(filtered.size(), filters_.size());
  CHECK(present.empty() || present.size() == filters_.size());
  for (size_t i = 0; i < filters_.size(); ++i) {
    if (present.empty() || present[i]) {
      filtered[i] = filters_[i].Filter(values[i], timestamp_us);
    } else {
      filtered[i] = filters_[i].initialized() ? filters_[i].last_filtered() : values[i];
    }
  }
}

void OneEuroFilterArray::Reset() {
  for (OneEuroFilter& f : filters_) f.Reset();
}

void OneEuroFilterArray::Reset(int index) {
  CHECK_GE(index, 0);
  CHECK_LT(index, size());
  filters_[index].Reset();
}

}  // namespace vnect
