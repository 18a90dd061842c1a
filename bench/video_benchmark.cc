// Costs of the stages around the CNN that `vnect run` adds: decoding the shared video, drawing
// the overlay, encoding it.
#include <filesystem>

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include "vnect/video/frame_source.h"
#include "vnect/video/overlay.h"
#include "vnect/video/video_writer.h"

namespace vnect {
namespace {

const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

// Per decoded 960×540 frame of the shared video (H.264 through OpenCV's FFmpeg backend).
void BM_DecodeVideo(benchmark::State& state) {
  int64_t frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto source = OpenFrameSource(kVideo, {});
    CHECK(source.ok()) << source.status().ToString();
    state.ResumeTiming();
    while (true) {
      auto next = (*source)->Next();
      CHECK(next.ok());
      if (!next->has_value()) break;
      ++frames;
    }
  }
  state.counters["ms_per_frame"] = benchmark::Counter(
      static_cast<double>(frames), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
}
BENCHMARK(BM_DecodeVideo)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

SkeletonPose DemoPose() {
  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  Keypoints2D keypoints{};
  for (int j = 0; j < kNumJoints; ++j) {
    pose.joints_3d_mm[j] = Eigen::Vector3d(20.0 * (j % 5) - 40, 80.0 * j - 800, 10.0 * j);
    pose.joints_3d_global_mm[j] = pose.joints_3d_mm[j] + Eigen::Vector3d(0, 0, 3500);
    keypoints[j] = {Eigen::Vector2d(480 + 10 * (j % 5), 100 + 18 * j), 0.9};
  }
  pose.keypoints_2d = keypoints;
  pose.box = BoundingBox{400, 80, 560, 500};
  return pose;
}

void BM_DrawOverlay(benchmark::State& state) {
  cv::Mat frame(540, 960, CV_8UC3, cv::Scalar(240, 240, 240));
  const SkeletonPose pose = DemoPose();
  const PinholeCamera camera(530, 530, 480, 270, 960, 540);
  for (auto _ : state) benchmark::DoNotOptimize(DrawOverlay(frame, pose, &camera, {}));
}
BENCHMARK(BM_DrawOverlay)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Encoding one 960×540 overlay frame as MPEG-4 part 2.
void BM_EncodeOverlayFrame(benchmark::State& state) {
  std::string path = (std::filesystem::temp_directory_path() / "vnect_bench_overlay.mp4").string();
  auto writer = VideoFileWriter::Open(path, 25.0, cv::Size(960, 540));
  CHECK(writer.ok()) << writer.status().ToString();
  auto source = OpenFrameSource(kVideo, {});
  CHECK(source.ok());
  const cv::Mat picture = DrawOverlay((**(*source)->Next()).bgr, DemoPose(), nullptr, {});
  for (auto _ : state) CHECK((*writer)->Write(picture).ok());
  CHECK((*writer)->Finish().ok());
  std::filesystem::remove(path);
}
BENCHMARK(BM_EncodeOverlayFrame)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace vnect
