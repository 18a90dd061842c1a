#include "vnect/regressor/location_map/location_map_network.h"

#include <cmath>
#include <string>

#include "vnect/regressor/location_map/opencv_network.h"
#include "vnect/regressor/location_map/tflite_network.h"

namespace vnect::location_map {

void LocationMaps::Allocate(int joints, int height, int width) {
  if (num_joints == joints && this->height() == height && this->width() == width) return;
  num_joints = joints;
  planes.assign(4 * joints, cv::Mat());
  for (cv::Mat& p : planes) p.create(height, width, CV_32F);
}

StatusOr<std::unique_ptr<LocationMapNetwork>> LoadLocationMapNetwork(const ModelDescription& d) {
  VNECT_RETURN_IF_ERROR(d.Validate());
  std::unique_ptr<LocationMapNetwork> network;
  switch (d.format) {
    case ModelFormat::kCaffe:
    case ModelFormat::kOnnx: {
      VNECT_ASSIGN_OR_RETURN(network, LoadOpenCvNetwork(d));
      break;
    }
    case ModelFormat::kTflite: {
      VNECT_ASSIGN_OR_RETURN(network, LoadTfliteNetwork(d));
      break;
    }
  }
  // One pass on a blank input: output names, channel counts and the stride are checked here, at
  // load, rather than on the first frame.
  cv::Mat blank(d.input_height, d.input_width, CV_32FC3, cv::Scalar::all(0));
  LocationMaps maps;
  if (const Status run = network->Run(blank, &maps); !run.ok()) {
    // OpenCV's Caffe importer takes a caffemodel that does not fit the prototxt (or is not a
    // caffemodel at all) without complaint; it fails here, on the first pass.
    if (run.code() != StatusCode::kInternal) return run;
    return DataLossError(d.description_path + ": the weights do not fit the network (" +
                         d.weights_path + "): " + run.message());
  }
  const double sx = double(d.input_width) / maps.width(), sy = double(d.input_height) / maps.height();
  if (std::abs(sx - d.stride) > 0.5 * d.stride || std::abs(sy - d.stride) > 0.5 * d.stride) {
    return InvalidArgumentError(d.description_path + ": field 'stride' is " +
                                std::to_string(d.stride) + " but an input of " +
                                std::to_string(d.input_width) + "×" +
                                std::to_string(d.input_height) + " gives maps of " +
                                std::to_string(maps.width()) + "×" +
                                std::to_string(maps.height()));
  }
  return network;
}

}  // namespace vnect::location_map
