#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vnect::location_map {

// The maximum of one heatmap, refined below the cell size.
struct HeatmapPeak {
  Eigen::Vector2d cell = Eigen::Vector2d::Zero();  // Map coordinates; integers are cell centres.
  double value = 0.0;                              // The heatmap at the best cell (not refined).
};

// Finds the largest cell of a CV_32F heatmap and refines it with a second-order Taylor expansion
// of log H around it (exact for Gaussian peaks, which is what the heatmaps are trained towards,
// paper §4.1), falling back to one on H itself where the 3×3 neighbourhood is not positive, and
// per axis at the map's edges. The offset is clamped to one cell.
HeatmapPeak FindPeak(const cv::Mat& heatmap);

// Bilinear sample of a CV_32F map at map coordinates `cell`, clamped to the map's extent (paper
// §4.1 reads X, Y, Z "at the position of the maximum" of H; bilinear keeps that sub-cell).
double SampleBilinear(const cv::Mat& map, const Eigen::Vector2d& cell);

}  // namespace vnect::location_map
