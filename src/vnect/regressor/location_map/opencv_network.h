#pragma once

#include <memory>

#include "vnect/regressor/location_map/location_map_network.h"

namespace vnect::location_map {

// Caffe (prototxt + caffemodel) or ONNX through OpenCV's dnn module (CPU backend).
StatusOr<std::unique_ptr<LocationMapNetwork>> LoadOpenCvNetwork(const ModelDescription& d);

}  // namespace vnect::location_map
