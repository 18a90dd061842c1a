#pragma once

#include <memory>

#include "vnect/regressor/location_map/location_map_network.h"

namespace vnect::location_map {

// A .tflite location-map network through the project's engine (infer::Interpreter); NHWC outputs.
// In a build without src/vnect/infer this returns kUnimplemented (tflite_network_unavailable.cc).
StatusOr<std::unique_ptr<LocationMapNetwork>> LoadTfliteNetwork(const ModelDescription& d);

}  // namespace vnect::location_map
