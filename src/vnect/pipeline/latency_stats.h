#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vnect {

// Per-frame durations of one pipeline stage, summarised as percentiles.
class LatencyStats {
 public:
  void Add(int64_t micros) { samples_us_.push_back(micros); }
  size_t count() const { return samples_us_.size(); }
  // The q-quantile (q in [0, 1], nearest rank) in microseconds; 0 with no samples.
  int64_t QuantileMicros(double q) const;
  double MeanMicros() const;

 private:
  std::vector<int64_t> samples_us_;
};

}  // namespace vnect
