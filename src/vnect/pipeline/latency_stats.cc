#include "vnect/pipeline/latency_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glog/logging.h>

namespace vnect {

int64_t LatencyStats::QuantileMicros(double q) const {
  CHECK(q >= 0.0 && q <= 1.0) << q;
  if (samples_us_.empty()) return 0;
  std::vector<int64_t> sorted = samples_us_;
  // Nearest rank: the smallest sample with at least q of all samples at or below it.
  size_t rank = static_cast<size_t>(std::ceil(q * sorted.size()));
  size_t index = rank == 0 ? 0 : rank - 1;
  std::nth_element(sorted.begin(), sorted.begin() + index, sorted.end());
  return sorted[index];
}

double LatencyStats::MeanMicros() const {
  if (samples_us_.empty()) return 0.0;
  return std::accumulate(samples_us_.begin(), samples_us_.end(), 0.0) / samples_us_.size();
}

}  // namespace vnect
