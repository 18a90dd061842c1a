// End-to-end `vnect run --max-people N` on N copies of the shared video in one frame (made with
// ffmpeg: side by side, mirrored every other one, or 2 × 2), full model, pose lines + BVH: what
// each extra person costs, with people followed side by side on up to two workers (one per core
// here). Per-frame wall time and the stages' p50 as counters; compare ms_per_frame across N.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include "vnect/pipeline/run_job.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

// The shared video with `people` copies of its person in each frame (1–4), made once.
std::string PeopleVideo(const fs::path& dir, int people) {
  if (people == 1) return kVideo;
  const fs::path path = dir / ("people_" + std::to_string(people) + ".mp4");
  if (fs::exists(path)) return path.string();
  static const char* kLayouts[] = {
      "", "", "[0]hflip[m];[0][m]hstack", "[0]hflip[m];[0][m][0]hstack=inputs=3",
      "[0]hflip[m];[0][m]hstack[top];[0]hflip[n];[n][0]hstack[bottom];[top][bottom]vstack"};
  const std::string command = "ffmpeg -loglevel error -y -i '" + kVideo + "' -filter_complex '" +
                              kLayouts[people] + "' '" + path.string() + "'";
  CHECK(std::system(command.c_str()) == 0) << "ffmpeg failed: " << command;
  return path.string();
}

void BM_RunPeople(benchmark::State& state) {
  const int people = static_cast<int>(state.range(0));
  const fs::path dir = fs::temp_directory_path() / "vnect_people_benchmark";
  fs::create_directories(dir);
  const std::string input = PeopleVideo(dir, people);
  PipelineSummary summary;
  for (auto _ : state) {
    RunJobOptions options;
    options.input = input;
    options.model = "full";
    options.regressor.model_dir = VNECT_MODEL_DIR;
    options.max_people = people;
    options.outputs.json_path = (dir / "poses.jsonl").string();
    options.outputs.bvh_path = (dir / "motion.bvh").string();
    auto job = RunJob::Create(options);
    CHECK(job.ok()) << job.status().ToString();
    Status status = (*job)->Run(nullptr, &summary);
    CHECK(status.ok()) << status.ToString();
  }
  auto ms = [](int64_t us) { return us / 1000.0; };
  state.counters["fps"] = summary.frames_per_second();
  state.counters["ms_per_frame"] = 1000.0 / summary.frames_per_second();
  state.counters["tracked_frames"] = summary.tracked_frames;
  state.counters["decode_p50"] = ms(summary.decode.QuantileMicros(0.5));
  state.counters["cnn_p50"] = ms(summary.regressor.QuantileMicros(0.5));
  state.counters["backend_p50"] = ms(summary.back_end.QuantileMicros(0.5));
  state.counters["output_p50"] = ms(summary.sink.QuantileMicros(0.5));
}

// Argument: people in view (and --max-people). Run the N's in one process so that they share
// the machine's load; the last iteration gives the counters.
BENCHMARK(BM_RunPeople)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Iterations(1)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace vnect
