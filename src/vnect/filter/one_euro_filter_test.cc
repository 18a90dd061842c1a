#include "vnect/filter/one_euro_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vnect {
namespace {

struct Sample {
  double t_s, signal, noisy, filtered;
};

std::vector<Sample> ReadGroundTruth() {
  std::ifstream in(std::string(VNECT_DATA_DIR) + "/oneeuro/groundTruth.csv");
  EXPECT_TRUE(in.good()) << "cannot open groundTruth.csv under " << VNECT_DATA_DIR;
  std::string line;
  std::getline(in, line);  // Header.
  std::vector<Sample> samples;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Sample s;
    fields >> s.t_s >> s.signal >> s.noisy >> s.filtered;
    if (fields) samples.push_back(s);
  }
  return samples;
}

// The authors' reference output (casiez/OneEuroFilter): 1200 samples at 120 Hz, mincutoff 1,
// beta 0.1, dcutoff 1; their own tests accept 1e-3.
TEST(OneEuroFilter, ReproducesAuthorsGroundTruth) {
  const std::vector<Sample> samples = ReadGroundTruth();
  ASSERT_EQ(samples.size(), 1200u);
  OneEuroFilter filter(
      {.min_cutoff_hz = 1.0, .beta = 0.1, .d_cutoff_hz = 1.0, .initial_rate_hz = 120.0});
  double max_error = 0.0;
  for (const Sample& s : samples) {
    const double out = filter.Filter(s.noisy, std::llround(s.t_s * 1e6));
    max_error = std::max(max_error, std::abs(out - s.filtered));
    ASSERT_NEAR(out, s.filtered, 1e-3) << "at t = " << s.t_s;
  }
  RecordProperty("max_error", std::to_string(max_error));
}

TEST(OneEuroFilter, FirstSamplePassesThroughAndResetForgets) {
  OneEuroFilter filter({.min_cutoff_hz = 1.0, .beta = 0.0, .d_cutoff_hz = 1.0});
  EXPECT_EQ(filter.Filter(5.0, 0), 5.0);
  const double second = filter.Filter(7.0, 33'333);
  EXPECT_GT(second, 5.0);
  EXPECT_LT(second, 7.0);
  filter.Reset();
  EXPECT_EQ(filter.Filter(-3.0, 66'666), -3.0);
}

TEST(OneEuroFilter, ConstantSignalIsUnchanged) {
  OneEuroFilter filter({.min_cutoff_hz = 0.5, .beta = 1.0, .d_cutoff_hz = 1.0});
  for (int i = 0; i < 100; ++i) EXPECT_DOUBLE_EQ(filter.Filter(2.5, i * 10'000), 2.5);
}

TEST(OneEuroFilter, HigherBetaLagsLessOnARamp) {
  OneEuroFilter slow({.min_cutoff_hz = 1.0, .beta = 0.0});
  OneEuroFilter fast({.min_cutoff_hz = 1.0, .beta = 1.0});
  double lag_slow = 0, lag_fast = 0;
  for (int i = 0; i < 60; ++i) {
    const double x = 10.0 * i;
    lag_slow = x - slow.Filter(x, i * 33'333);
    lag_fast = x - fast.Filter(x, i * 33'333);
  }
  EXPECT_GT(lag_slow, 5.0 * lag_fast);
}

TEST(OneEuroOptions, ValidateRejectsBadValues) {
  EXPECT_TRUE(OneEuroOptions{}.Validate().ok());
  EXPECT_FALSE(OneEuroOptions{.min_cutoff_hz = 0.0}.Validate().ok());
  EXPECT_FALSE(OneEuroOptions{.beta = -1.0}.Validate().ok());
  EXPECT_FALSE(OneEuroOptions{.d_cutoff_hz = NAN}.Validate().ok());
  EXPECT_FALSE(OneEuroOptions{.initial_rate_hz = 0.0}.Validate().ok());
}

TEST(OneEuroFilterArray, AbsentValuesKeepTheirState) {
  const OneEuroOptions options{.min_cutoff_hz = 1.0, .beta = 0.1};
  OneEuroFilterArray array(2, options);
  OneEuroFilter reference(options);
  std::vector<double> out(2);
  const std::vector<double> inputs = {1.0, 2.0, 4.0, 3.0, 5.0};
  for (size_t i = 0; i < inputs.size(); ++i) {
    const int64_t t_us = static_cast<int64_t>(i) * 10'000;
    // Element 1 is missing on frames 2 and 3: it must hold its last value, then continue as a
    // filter that saw only frames 0, 1, 4.
    const bool present1 = i != 2 && i != 3;
    const std::array<bool, 2> present = {true, present1};
    const double before = out[1];
    array.Filter(std::vector<double>{inputs[i], inputs[i]}, t_us, out, present);
    if (present1) {
      EXPECT_DOUBLE_EQ(out[1], reference.Filter(inputs[i], t_us));
    } else {
      EXPECT_DOUBLE_EQ(out[1], before);
    }
  }
}

TEST(OneEuroFilterArray, NeverSeenAbsentValuePassesThrough) {
  OneEuroFilterArray array(1, OneEuroOptions{});
  std::vector<double> out(1);
  const std::array<bool, 1> absent = {false};
  array.Filter(std::vector<double>{4.0}, 0, out, absent);
  EXPECT_EQ(out[0], 4.0);
}

}  // namespace
}  // namespace vnect
