#include "vnect/regressor/location_map/tflite_network.h"

namespace vnect::location_map {

StatusOr<std::unique_ptr<LocationMapNetwork>> LoadTfliteNetwork(const ModelDescription& d) {
  return UnimplementedError(d.description_path +
                            ": this build has no TFLite engine (the vnect_infer target)");
}

}  // namespace vnect::location_map
