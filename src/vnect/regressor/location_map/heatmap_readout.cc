#include "vnect/regressor/location_map/heatmap_readout.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <glog/logging.h>

namespace vnect::location_map {
namespace {

// The 3×3 neighbourhood around (x, y), in the log domain where every value is positive.
bool Neighbourhood(const cv::Mat& h, int x, int y, bool log_domain, double f[3][3]) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const double v = h.at<float>(y + dy, x + dx);
      if (log_domain) {
        if (!(v > 0)) return false;
        f[dy + 1][dx + 1] = std::log(v);
      } else {
        f[dy + 1][dx + 1] = v;
      }
    }
  }
  return true;
}

// Newton step −H⁻¹g of the quadratic through the neighbourhood; false if it is not a maximum.
bool TaylorStep(const double f[3][3], Eigen::Vector2d* step) {
  const Eigen::Vector2d g(0.5 * (f[1][2] - f[1][0]), 0.5 * (f[2][1] - f[0][1]));
  Eigen::Matrix2d hess;
  hess(0, 0) = f[1][2] - 2 * f[1][1] + f[1][0];
  hess(1, 1) = f[2][1] - 2 * f[1][1] + f[0][1];
  hess(0, 1) = hess(1, 0) = 0.25 * (f[2][2] - f[2][0] - f[0][2] + f[0][0]);
  if (!(hess(0, 0) < 0) || !(hess.determinant() > 0)) return false;
  *step = -hess.inverse() * g;
  return step->allFinite();
}

// Parabola through three samples around the middle one; 0 if it is not a maximum.
double ParabolaStep(double left, double centre, double right) {
  const double curvature = left - 2 * centre + right;
  return curvature < 0 ? 0.5 * (left - right) / curvature : 0.0;
}

}  // namespace

HeatmapPeak FindPeak(const cv::Mat& heatmap) {
  CHECK_EQ(heatmap.type(), CV_32F);
  CHECK(!heatmap.empty());
  double max_value = 0;
  cv::Point at;
  cv::minMaxLoc(heatmap, nullptr, &max_value, nullptr, &at);
  HeatmapPeak peak;
  peak.value = max_value;
  peak.cell = {at.x, at.y};
  const int w = heatmap.cols, h = heatmap.rows;
  Eigen::Vector2d step = Eigen::Vector2d::Zero();
  double f[3][3];
  const bool interior = at.x >= 1 && at.x <= w - 2 && at.y >= 1 && at.y <= h - 2;
  // The 2D step, in the log domain where the neighbourhood allows.
  const bool refined =
      interior && ((Neighbourhood(heatmap, at.x, at.y, true, f) && TaylorStep(f, &step)) ||
                   (Neighbourhood(heatmap, at.x, at.y, false, f) && TaylorStep(f, &step)));
  if (!refined) {
    step.setZero();
    auto v = [&](int x, int y) { return double(heatmap.at<float>(y, x)); };
    if (at.x >= 1 && at.x <= w - 2) {
      step.x() = ParabolaStep(v(at.x - 1, at.y), v(at.x, at.y), v(at.x + 1, at.y));
    }
    if (at.y >= 1 && at.y <= h - 2) {
      step.y() = ParabolaStep(v(at.x, at.y - 1), v(at.x, at.y), v(at.x, at.y + 1));
    }
  }
  peak.cell += step.cwiseMax(-1.0).cwiseMin(1.0);
  return peak;
}

double SampleBilinear(const cv::Mat& map, const Eigen::Vector2d& cell) {
  CHECK_EQ(map.type(), CV_32F);
  const double x = std::clamp(cell.x(), 0.0, double(map.cols - 1));
  const double y = std::clamp(cell.y(), 0.0, double(map.rows - 1));
  const int x0 = std::min(int(x), map.cols - 2 < 0 ? 0 : map.cols - 2);
  const int y0 = std::min(int(y), map.rows - 2 < 0 ? 0 : map.rows - 2);
  const int x1 = std::min(x0 + 1, map.cols - 1), y1 = std::min(y0 + 1, map.rows - 1);
  const double ax = x - x0, ay = y - y0;
  const double top = (1 - ax) * map.at<float>(y0, x0) + ax * map.at<float>(y0, x1);
  const double bottom = (1 - ax) * map.at<float>(y1, x0) + ax * map.at<float>(y1, x1);
  return (1 - ay) * top + ay * bottom;
}

}  // namespace vnect::location_map
