// libFuzzer target for the TFLite reader: any byte string must parse into a graph that validates
// or give an error Status, never crash or read out of bounds (built with ASan).
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
//         -DVNECT_BUILD_FUZZERS=ON && cmake --build build-fuzz --target tflite_reader_fuzzer
//   build-fuzz/src/vnect/infer/tflite_fuzz_seed corpus/every_op.tflite
//   build-fuzz/src/vnect/infer/tflite_reader_fuzzer corpus -max_total_time=300
#include <cstddef>
#include <cstdint>

#include "vnect/infer/tflite_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vnect::StatusOr<vnect::infer::TfliteModel> model =
      vnect::infer::ParseTfliteModel(std::span<const uint8_t>(data, size));
  if (model.ok()) {
    CHECK(vnect::infer::ValidateGraph(model->graph).ok());
  } else {
    CHECK(!model.status().message().empty());
  }
  return 0;
}
