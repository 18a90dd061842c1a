#include "vnect/regressor/location_map/heatmap_readout.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace vnect::location_map {
namespace {

// exp(−½ dᵀ Σ⁻¹ d) around `centre` on a w×h grid, scaled by `amplitude`.
cv::Mat Gaussian(int w, int h, Eigen::Vector2d centre, Eigen::Matrix2d cov, double amplitude) {
  cv::Mat m(h, w, CV_32F);
  const Eigen::Matrix2d inv = cov.inverse();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector2d d = Eigen::Vector2d(x, y) - centre;
      m.at<float>(y, x) = float(amplitude * std::exp(-0.5 * d.dot(inv * d)));
    }
  }
  return m;
}

TEST(FindPeak, GaussianPeaksAreRecoveredBelowACellWithCorrelatedSpread) {
  for (const Eigen::Vector2d centre : {Eigen::Vector2d(10.3, 20.45), Eigen::Vector2d(30.5, 7.0),
                                       Eigen::Vector2d(22.87, 33.12)}) {
    Eigen::Matrix2d cov;
    cov << 2.5, 0.8, 0.8, 1.6;
    const HeatmapPeak peak = FindPeak(Gaussian(46, 46, centre, cov, 0.8));
    // Exact up to float rounding of the map.
    EXPECT_NEAR(peak.cell.x(), centre.x(), 2e-3);
    EXPECT_NEAR(peak.cell.y(), centre.y(), 2e-3);
    EXPECT_GT(peak.value, 0.7);
    EXPECT_LE(peak.value, 0.8);
  }
}

TEST(FindPeak, NonPositiveNeighboursFallBackToTheRawQuadratic) {
  // A peak whose neighbours are zero or negative: no log domain; a parabola on the values.
  cv::Mat m(9, 9, CV_32F, cv::Scalar(-1.0f));
  m.at<float>(4, 4) = 1.0f;
  m.at<float>(4, 5) = 0.5f;
  m.at<float>(4, 3) = 0.0f;
  m.at<float>(3, 4) = 0.0f;
  m.at<float>(5, 4) = 0.0f;
  const HeatmapPeak peak = FindPeak(m);
  EXPECT_GT(peak.cell.x(), 4.0);
  EXPECT_LT(peak.cell.x(), 5.0);
  EXPECT_NEAR(peak.cell.y(), 4.0, 1e-9);
}

TEST(FindPeak, PeaksOnTheEdgeRefineAlongTheEdgeOnly) {
  const cv::Mat m = Gaussian(20, 20, {0.0, 7.3}, Eigen::Matrix2d::Identity() * 2.0, 1.0);
  const HeatmapPeak peak = FindPeak(m);
  EXPECT_EQ(peak.cell.x(), 0.0);
  EXPECT_NEAR(peak.cell.y(), 7.3, 0.1);  // A parabola on a Gaussian: close, not exact.
}

TEST(SampleBilinear, ReproducesLinearMapsAndClampsOutside) {
  cv::Mat m(10, 12, CV_32F);
  for (int y = 0; y < m.rows; ++y) {
    for (int x = 0; x < m.cols; ++x) m.at<float>(y, x) = float(3.0 + 0.5 * x - 0.25 * y);
  }
  EXPECT_NEAR(SampleBilinear(m, {4.3, 6.8}), 3.0 + 0.5 * 4.3 - 0.25 * 6.8, 1e-6);
  EXPECT_NEAR(SampleBilinear(m, {11.0, 9.0}), 3.0 + 5.5 - 2.25, 1e-6);
  EXPECT_NEAR(SampleBilinear(m, {-5.0, 2.0}), 3.0 - 0.5, 1e-6);
  EXPECT_NEAR(SampleBilinear(m, {40.0, 40.0}), 3.0 + 5.5 - 2.25, 1e-6);
}

}  // namespace
}  // namespace vnect::location_map
