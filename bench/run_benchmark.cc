// End-to-end `vnect run` on the shared video: decoding, BlazePose, the back end and output
// writing (pose lines + BVH; overlay video with the _overlay variants), all on, as a user runs it.
// Reports per-frame wall time (the inverse of throughput) and each stage's p50/p99 — to put next
// to the paper's CNN 18 ms, fitting 7–10 ms, pre-processing and filtering 5 ms (§5, Titan X).
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include "vnect/pipeline/run_job.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

void BM_RunSharedVideo(benchmark::State& state, const std::string& model, bool overlay) {
  const fs::path dir = fs::temp_directory_path() / "vnect_run_benchmark";
  fs::create_directories(dir);
  PipelineSummary summary;
  for (auto _ : state) {
    RunJobOptions options;
    options.input = kVideo;
    options.model = model;
    options.regressor.model_dir = VNECT_MODEL_DIR;
    options.regressor.num_threads = static_cast<int>(state.range(0));
    options.outputs.json_path = (dir / "poses.jsonl").string();
    options.outputs.bvh_path = (dir / "motion.bvh").string();
    if (overlay) options.outputs.overlay_path = (dir / "overlay.mp4").string();
    auto job = RunJob::Create(options);
    CHECK(job.ok()) << job.status().ToString();
    Status status = (*job)->Run(nullptr, &summary);
    CHECK(status.ok()) << status.ToString();
  }
  auto ms = [](int64_t us) { return us / 1000.0; };
  state.counters["frames"] = summary.frames;
  state.counters["fps"] = summary.frames_per_second();
  state.counters["ms_per_frame"] = 1000.0 / summary.frames_per_second();
  state.counters["decode_p50"] = ms(summary.decode.QuantileMicros(0.5));
  state.counters["cnn_p50"] = ms(summary.regressor.QuantileMicros(0.5));
  state.counters["cnn_p99"] = ms(summary.regressor.QuantileMicros(0.99));
  state.counters["backend_p50"] = ms(summary.back_end.QuantileMicros(0.5));
  state.counters["backend_p99"] = ms(summary.back_end.QuantileMicros(0.99));
  state.counters["output_p50"] = ms(summary.sink.QuantileMicros(0.5));
  state.counters["latency_p50"] = ms(summary.latency.QuantileMicros(0.5));
  state.counters["latency_p99"] = ms(summary.latency.QuantileMicros(0.99));
  fs::remove_all(dir);
}

// Argument: inference threads (the pipeline's own threads come on top: decode and output). The
// last iteration's run gives the counters.
BENCHMARK_CAPTURE(BM_RunSharedVideo, lite, std::string("lite"), false)
    ->Arg(1)->Arg(2)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RunSharedVideo, full, std::string("full"), false)
    ->Arg(1)->Arg(2)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RunSharedVideo, full_overlay, std::string("full"), true)
    ->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace vnect
