// The paper's network shape (ResNet50 up to res4f, then the Fig. 5 head; 21 joints, 84 output
// channels) with random weights, through OpenCV's dnn on this machine's CPU. Paper (§6, Titan X):
// the CNN takes about 18 ms per 368×368 crop.
#include <benchmark/benchmark.h>
#include <glog/logging.h>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include "vnect/regressor/location_map/location_map_network.h"
#include "vnect/regressor/location_map/location_map_regressor.h"

namespace vnect::location_map {
namespace {

ModelDescription Description(int input_px) {
  StatusOr<ModelDescription> d =
      LoadModelDescription(std::string(LOCATION_MAP_BENCH_DIR) + "/vnect_shape.json");
  CHECK(d.ok()) << d.status().ToString();
  d->input_width = d->input_height = input_px;
  return *d;
}

// One forward pass of the network alone.
void BM_VnectShapeNetwork(benchmark::State& state) {
  const int input_px = int(state.range(0));
  StatusOr<std::unique_ptr<LocationMapNetwork>> net = LoadLocationMapNetwork(Description(input_px));
  CHECK(net.ok()) << net.status().ToString();
  cv::Mat input(input_px, input_px, CV_32FC3);
  cv::randu(input, -0.4, 0.6);
  LocationMaps maps;
  for (auto _ : state) {
    CHECK((*net)->Run(input, &maps).ok());
  }
  state.counters["map_px"] = maps.width();
  state.counters["cv_threads"] = cv::getNumThreads();
  // OpenCV counts 2 FLOPs per multiply-add.
  const ModelDescription d = Description(input_px);
  cv::dnn::Net net_for_count = cv::dnn::readNetFromCaffe(d.network_path, d.weights_path);
  state.counters["GFLOP"] =
      double(net_for_count.getFLOPS(std::vector<int>{1, 3, input_px, input_px})) * 1e-9;
}
BENCHMARK(BM_VnectShapeNetwork)->Arg(368)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

// One tracked frame: crop + resize of a 960×540 frame, the network at each scale, map averaging
// and the readout (range(1) = 1: scale 1.0 only; 2: the default 1.0 and 0.7).
void BM_VnectShapeTrackedFrame(benchmark::State& state) {
  const int input_px = int(state.range(0));
  const ModelDescription d = Description(input_px);
  StatusOr<std::unique_ptr<LocationMapNetwork>> net = LoadLocationMapNetwork(d);
  CHECK(net.ok());
  LocationMapRegressorOptions options;
  if (state.range(1) == 1) options.scales = {1.0};
  StatusOr<std::unique_ptr<LocationMapRegressor>> regressor =
      LocationMapRegressor::Create(d, std::move(net).value(), options);
  CHECK(regressor.ok());
  cv::Mat frame(540, 960, CV_8UC3);
  cv::randu(frame, 0, 255);
  const BoundingBox box{380, 60, 580, 500};
  for (auto _ : state) {
    CHECK((*regressor)->EstimateRegion(frame, box, options.scales).ok());
  }
}
BENCHMARK(BM_VnectShapeTrackedFrame)
    ->Args({368, 1})
    ->Args({368, 2})
    ->Args({256, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace vnect::location_map
