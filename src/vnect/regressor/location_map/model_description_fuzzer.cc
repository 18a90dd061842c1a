// libFuzzer target for the JSON description of a VNect location-map network (`--model
// vnect:DESC.json`, docs/location_map.md): any file must give a description that validates or an
// error Status, never crash, hang or leak (built with ASan and UBSan). The weights and network
// files that the seeds name exist beside the input, so inputs get past the file checks.
// Build and run: docs/fuzzing.md; seeds in fuzz_seeds/model_description/.
#include <cstddef>
#include <cstdint>
#include <fstream>

#include "vnect/core/testing/fuzz_input_file.h"
#include "vnect/regressor/location_map/model_description.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  for (const char* name : {"net.prototxt", "net.caffemodel", "net.onnx", "net.tflite"}) {
    std::ofstream(vnect::testing::FuzzDir() / name).put('\n');
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = vnect::testing::WriteFuzzInput(data, size, "description.json");
  const vnect::StatusOr<vnect::location_map::ModelDescription> description =
      vnect::location_map::LoadModelDescription(path);
  if (description.ok()) {
    CHECK(description->Validate().ok());
  } else {
    CHECK(!description.status().message().empty());
  }
  return 0;
}
