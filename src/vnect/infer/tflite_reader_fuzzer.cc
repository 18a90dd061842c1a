// libFuzzer target for the TFLite reader: any byte string must parse into a graph that validates
// or give an error Status, never crash or read out of bounds (built with ASan and UBSan,
// docs/fuzzing.md). A small graph that loads is also run through both backends, so whatever
// validation admits must execute safely.
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
//         -DVNECT_BUILD_FUZZERS=ON && cmake --build build-fuzz --target tflite_reader_fuzzer
//   build-fuzz/src/vnect/infer/tflite_fuzz_seed corpus/every_op.tflite
//   build-fuzz/src/vnect/infer/tflite_reader_fuzzer corpus -max_total_time=300
#include <cstddef>
#include <cstdint>

#include "vnect/infer/executor.h"
#include "vnect/infer/tflite_reader.h"

namespace {

// Graphs up to this many floats in all tensors are executed (bigger ones only slow the fuzzer).
constexpr size_t kMaxExecutedElements = size_t{1} << 18;

void Execute(const vnect::infer::Graph& graph) {
  size_t elements = 0;
  for (const vnect::infer::Tensor& tensor : graph.tensors) {
    if (auto n = vnect::infer::CheckedNumElements(tensor.shape); n.ok()) elements += *n;
  }
  if (elements > kMaxExecutedElements) return;
  std::unique_ptr<vnect::infer::Executor> reference = vnect::infer::CreateReferenceExecutor(graph);
  CHECK(reference->Invoke().ok());
  auto xnnpack = vnect::infer::CreateXnnpackExecutor(graph, 1);
  if (xnnpack.ok()) CHECK((*xnnpack)->Invoke().ok());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vnect::StatusOr<vnect::infer::TfliteModel> model =
      vnect::infer::ParseTfliteModel(std::span<const uint8_t>(data, size));
  if (model.ok()) {
    CHECK(vnect::infer::ValidateGraph(model->graph).ok());
    Execute(model->graph);
  } else {
    CHECK(!model.status().message().empty());
  }
  return 0;
}
