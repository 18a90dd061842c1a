#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "vnect/core/status.h"

namespace vnect {

// Parameters of the 1-Euro filter [Casiez et al., CHI 2012]. The cutoff adapts to the signal's
// speed: f_c = min_cutoff_hz + beta * |filtered derivative|, so slow motion is smoothed hard
// (little jitter) and fast motion little (little lag). The paper's §4.2 settings
// (f_cmin, β) are (1.7, 0.3) for K_t, (0.8, 0.4) for P^L_t and (20, 0.4) for P^G_t.
struct OneEuroOptions {
  // Cutoff frequency at zero speed, Hz; > 0. Lower: smoother, more lag when slow.
  double min_cutoff_hz = 1.0;
  // Speed coefficient, Hz per (signal unit / s); >= 0. Higher: less lag when fast. Depends on the
  // units of the signal (pixels, mm), so retune when the units change.
  double beta = 0.0;
  // Cutoff frequency of the low-pass on the derivative, Hz; > 0.
  double d_cutoff_hz = 1.0;
  // Sampling rate assumed until two timestamps have been seen, Hz; > 0. Only the very first
  // derivative would use it, and that one is 0 by definition, so it rarely matters.
  double initial_rate_hz = 30.0;

  Status Validate() const;
};

// One scalar 1-Euro filter, the authors' current reference algorithm (casiez/OneEuroFilter, 2023):
// the first sample passes through unchanged; afterwards the rate is 1 / (t − t_prev), the raw
// derivative is (x − previous *filtered* value) · rate, it is low-passed with d_cutoff_hz, and
// x is low-passed with the adaptive cutoff. Timestamps are int64 microseconds and must increase;
// a non-increasing timestamp keeps the previous rate (as the reference does).
// Thread-compatible.
class OneEuroFilter {
 public:
  explicit OneEuroFilter(const OneEuroOptions& options);  // CHECKs options.Validate().

  // Filters one sample taken at `timestamp_us` and returns the filtered value.
  double Filter(double value, int64_t timestamp_us);

  // Forgets all state: the next sample passes through.
  void Reset();

  bool initialized() const { return initialized_; }
  // The last filtered value; meaningful only when initialized().
  double last_filtered() const { return x_hat_; }

 private:
  OneEuroOptions options_;
  bool initialized_ = false;
  double rate_hz_;
  int64_t last_timestamp_us_ = 0;
  double x_hat_ = 0.0;   // Low-passed signal.
  double dx_hat_ = 0.0;  // Low-passed derivative, signal units per second.
};

// Many independent 1-Euro filters with shared options, for filtering a whole pose at once
// (K_t: 21×2, P^L_t and P^G_t: 21×3, flattened). A value marked absent (e.g. a joint with
// confidence 0) leaves its filter's state untouched and comes out as the last filtered value
// (or unchanged, if that filter has never seen a sample), so a joint that drops out for a few
// frames resumes smoothly. Thread-compatible.
class OneEuroFilterArray {
 public:
  OneEuroFilterArray(int size, const OneEuroOptions& options);  // CHECKs options and size >= 0.

  // Filters values[i] for every i with present[i] (all when `present` is empty) into filtered[i].
  // values, filtered (and present, if not empty) must have size(); filtered may alias values.
  void Filter(std::span<const double> values, int64_t timestamp_us, std::span<double> filtered,
              std::span<const bool> present = {});

  void Reset();           // Resets every filter.
  void Reset(int index);  // Resets one filter (e.g. after a tracking loss of that joint).

  int size() const { return static_cast<int>(filters_.size()); }

 private:
  std::vector<OneEuroFilter> filters_;
};

}  // namespace vnect
