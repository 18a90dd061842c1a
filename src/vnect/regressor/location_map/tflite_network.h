#pragma once

#include <memory>

#include "vnect/regressor/location_map/location_map_network.h"

namespace vnect::location_map {

// A .tflite location-map network through the project's engine (infer::Interpreter); NHWC outputs.
StatusOr<std::unique_ptr<LocationMapNetwork>> LoadTfliteNetwork(const ModelDescription& d);

}  // namespace vnect::location_map
