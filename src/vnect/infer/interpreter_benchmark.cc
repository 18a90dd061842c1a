// Latency of one Invoke() per model and thread count on XNNPACK. Targets on the project's 2-core
// machine (issue 3): lite <= 10 ms, full <= 16 ms, heavy <= 40 ms, detector <= 8 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "vnect/infer/interpreter.h"

namespace vnect::infer {
namespace {

void BM_Invoke(benchmark::State& state, const std::string& file) {
  InterpreterOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  auto interpreter = Interpreter::Create(std::string(VNECT_MODEL_DIR) + "/" + file, options);
  if (!interpreter.ok()) {
    state.SkipWithError(interpreter.status().ToString().c_str());
    return;
  }
  Interpreter& net = **interpreter;
  for (size_t i = 0; i < net.inputs().size(); ++i) {
    std::fill_n(net.input_data(static_cast<int>(i)), net.inputs()[i].num_elements(), 0.5f);
  }
  for (auto _ : state) {
    const Status status = net.Invoke();
    if (!status.ok()) state.SkipWithError(status.ToString().c_str());
  }
}

#define VNECT_MODEL_BENCHMARK(name, file)  \
  BENCHMARK_CAPTURE(BM_Invoke, name, file) \
      ->Arg(1)                             \
      ->Arg(2)                             \
      ->Unit(benchmark::kMillisecond)      \
      ->UseRealTime()                      \
      ->Repetitions(5)                     \
      ->ReportAggregatesOnly(true)

VNECT_MODEL_BENCHMARK(lite, "pose_landmark_lite.tflite");
VNECT_MODEL_BENCHMARK(full, "pose_landmark_full.tflite");
VNECT_MODEL_BENCHMARK(heavy, "pose_landmark_heavy.tflite");
VNECT_MODEL_BENCHMARK(detector, "pose_detection.tflite");

}  // namespace
}  // namespace vnect::infer
