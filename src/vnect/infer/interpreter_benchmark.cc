// Latency of one Invoke() per model and thread count on XNNPACK. Targets on the project's 2-core
// machine (issue 3): lite <= 10 ms, full <= 16 ms, heavy <= 40 ms, detector <= 8 ms.
// "whole" runs every output of the model; "regressor" only those the BlazePose regressor reads
// (all but the landmark models' segmentation mask, Identity_2; the detector keeps both).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "vnect/infer/interpreter.h"

namespace vnect::infer {
namespace {

const std::vector<std::string> kLandmarkRegressorOutputs = {"Identity", "Identity_1", "Identity_3",
                                                            "Identity_4"};

void BM_Invoke(benchmark::State& state, const std::string& file,
               const std::vector<std::string>& outputs) {
  InterpreterOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  options.outputs = outputs;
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

#define VNECT_MODEL_BENCHMARK(name, file, outputs)  \
  BENCHMARK_CAPTURE(BM_Invoke, name, file, outputs) \
      ->Arg(1)                                      \
      ->Arg(2)                                      \
      ->Unit(benchmark::kMillisecond)               \
      ->UseRealTime()                               \
      ->Repetitions(5)                              \
      ->ReportAggregatesOnly(true)

VNECT_MODEL_BENCHMARK(lite_whole, "pose_landmark_lite.tflite", {});
VNECT_MODEL_BENCHMARK(lite_regressor, "pose_landmark_lite.tflite", kLandmarkRegressorOutputs);
VNECT_MODEL_BENCHMARK(full_whole, "pose_landmark_full.tflite", {});
VNECT_MODEL_BENCHMARK(full_regressor, "pose_landmark_full.tflite", kLandmarkRegressorOutputs);
VNECT_MODEL_BENCHMARK(heavy_whole, "pose_landmark_heavy.tflite", {});
VNECT_MODEL_BENCHMARK(heavy_regressor, "pose_landmark_heavy.tflite", kLandmarkRegressorOutputs);
VNECT_MODEL_BENCHMARK(detector, "pose_detection.tflite", {});

}  // namespace
}  // namespace vnect::infer
