#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/core/status.h"
#include "vnect/regressor/location_map/model_description.h"

namespace vnect::location_map {

// The network's answer for one input: per network joint j a heatmap H_j and location maps X_j,
// Y_j, Z_j (paper §4.1), each a `height`×`width` CV_32F plane; cell (u, v) has its centre at
// integer coordinates. Location maps are in the network's own unit (ModelDescription).
struct LocationMaps {
  int num_joints = 0;
  std::vector<cv::Mat> planes;  // 4·num_joints planes: H_0..H_{J-1}, X_0.., Y_0.., Z_0..

  void Allocate(int joints, int height, int width);
  int width() const { return planes.empty() ? 0 : planes[0].cols; }
  int height() const { return planes.empty() ? 0 : planes[0].rows; }
  cv::Mat& heatmap(int j) { return planes[j]; }
  cv::Mat& x(int j) { return planes[num_joints + j]; }
  cv::Mat& y(int j) { return planes[2 * num_joints + j]; }
  cv::Mat& z(int j) { return planes[3 * num_joints + j]; }
  const cv::Mat& heatmap(int j) const { return planes[j]; }
  const cv::Mat& x(int j) const { return planes[num_joints + j]; }
  const cv::Mat& y(int j) const { return planes[2 * num_joints + j]; }
  const cv::Mat& z(int j) const { return planes[3 * num_joints + j]; }
};

// One forward pass of a location-map network. Thread-compatible.
class LocationMapNetwork {
 public:
  virtual ~LocationMapNetwork() = default;
  // `input`: input_height × input_width CV_32FC3, already in the network's channel order and
  // normalisation. Fills `maps` (reusing its buffers).
  virtual Status Run(const cv::Mat& input, LocationMaps* maps) = 0;
  // False when only the description's input size works (TFLite): the regressor then keeps every
  // input at that size (full-frame search padded into it, scales above 1 cropping the region).
  virtual bool accepts_any_input_size() const { return true; }
};

// Loads the network a description names: Caffe and ONNX through OpenCV's dnn module, TFLite
// through the project's engine (infer::Interpreter) where this build has it. Runs one pass on a
// blank input to check that the output blobs exist, have J or 4·J channels as described, and that
// the map size matches the stride; any mismatch is an error naming the blob and what was found.
StatusOr<std::unique_ptr<LocationMapNetwork>> LoadLocationMapNetwork(
    const ModelDescription& description);

}  // namespace vnect::location_map
