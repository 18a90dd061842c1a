#include "vnect/fitting/root_filter.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace vnect::fitting {
namespace {

constexpr int64_t kFrameUs = 33'333;

// A person walking towards the camera at 1.5 m/s while drifting right at 0.3 m/s (a straight
// line: only the filter's lag and noise are measured, not a plausible scene).
Eigen::Vector3d Walker(double t_s) { return {300.0 * t_s, -100.0, 6000.0 - 1500.0 * t_s}; }

TEST(RootFilter, TracksAConstantVelocityWalkerWithoutLagAndCutsTheNoise) {
  RootFilter filter{RootFilterOptions{}};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise_xy(0.0, 20.0), noise_z(0.0, 300.0);
  double signed_z = 0.0, squared_z = 0.0, squared_input_z = 0.0;
  int n = 0;
  for (int frame = 0; frame < 900; ++frame) {  // 30 s; the depth may go negative, no matter.
    const double t = frame * kFrameUs * 1e-6;
    const Eigen::Vector3d noise(noise_xy(rng), noise_xy(rng), noise_z(rng));
    const Eigen::Vector3d out = filter.Filter(Walker(t) + noise, frame * kFrameUs);
    if (frame < 60) continue;  // Converged after 2 s.
    const double error_z = out.z() - Walker(t).z();
    signed_z += error_z;
    squared_z += error_z * error_z;
    squared_input_z += noise.z() * noise.z();
    ++n;
  }
  // No lag: a low-pass would trail by speed / (2π f_c), e.g. 240 mm at 1 Hz.
  EXPECT_LT(std::abs(signed_z / n), 30.0);
  EXPECT_LT(std::sqrt(squared_z / n), 0.6 * std::sqrt(squared_input_z / n));
  EXPECT_NEAR(filter.velocity_mm_per_s().z(), -1500.0, 400.0);
}

TEST(RootFilter, IsExactOnNoiseFreeConstantVelocityAcrossMissingFrames) {
  RootFilter filter{RootFilterOptions{}};
  Eigen::Vector3d out;
  for (int frame = 0; frame < 150; frame += (frame > 90 ? 3 : 1)) {
    out = filter.Filter(Walker(frame * kFrameUs * 1e-6), frame * kFrameUs);
    if (frame > 90) EXPECT_LT((out - Walker(frame * kFrameUs * 1e-6)).norm(), 5.0) << frame;
  }
  EXPECT_LT((filter.velocity_mm_per_s() - Eigen::Vector3d(300.0, 0.0, -1500.0)).norm(), 20.0);
}

TEST(RootFilter, FirstSamplePassesThroughAndResetForgets) {
  RootFilter filter{RootFilterOptions{}};
  EXPECT_FALSE(filter.initialized());
  EXPECT_EQ(filter.Filter({1.0, 2.0, 3000.0}, 0), Eigen::Vector3d(1.0, 2.0, 3000.0));
  EXPECT_NE(filter.Filter({100.0, 2.0, 3500.0}, kFrameUs), Eigen::Vector3d(100.0, 2.0, 3500.0));
  filter.Reset();
  EXPECT_EQ(filter.Filter({5.0, 6.0, 7000.0}, 2 * kFrameUs), Eigen::Vector3d(5.0, 6.0, 7000.0));
  // A non-increasing timestamp restarts instead of dividing by a zero Δt.
  EXPECT_EQ(filter.Filter({9.0, 9.0, 9000.0}, 2 * kFrameUs), Eigen::Vector3d(9.0, 9.0, 9000.0));
}

TEST(RootFilterOptions, RejectsNonPositiveSigmas) {
  RootFilterOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.measurement_sigma_z_mm = 0.0;
  EXPECT_FALSE(options.Validate().ok());
  options = RootFilterOptions();
  options.acceleration_sigma = std::nan("");
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace vnect::fitting
