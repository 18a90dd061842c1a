// Cost of the paper's per-frame filtering (§4.2): K_t (21×2), P^L_t and P^G_t (21×3 each).
#include <benchmark/benchmark.h>

#include <cmath>

#include "vnect/filter/joints_filter.h"

namespace vnect {
namespace {

void BM_FilterOneFrameOfAllThreeSignals(benchmark::State& state) {
  Keypoints2DFilter k_filter({.min_cutoff_hz = 1.7, .beta = 0.3});
  Joints3DFilter local_filter({.min_cutoff_hz = 0.8, .beta = 0.4});
  Joints3DFilter global_filter({.min_cutoff_hz = 20.0, .beta = 0.4});
  Keypoints2D k{};
  Joints3D p{};
  int64_t t_us = 0;
  for (auto _ : state) {
    t_us += 33'333;
    const double phase = 1e-6 * static_cast<double>(t_us);
    for (int j = 0; j < kNumJoints; ++j) {
      k[j] = {{300.0 + 10.0 * std::sin(phase + j), 200.0 + j}, j == 3 ? 0.0 : 0.9};
      p[j] = Eigen::Vector3d(j, 5.0 * std::cos(phase + j), 3000.0);
    }
    benchmark::DoNotOptimize(k_filter.Filter(k, t_us));
    benchmark::DoNotOptimize(local_filter.Filter(p, t_us));
    benchmark::DoNotOptimize(global_filter.Filter(p, t_us));
  }
}
BENCHMARK(BM_FilterOneFrameOfAllThreeSignals);

}  // namespace
}  // namespace vnect
