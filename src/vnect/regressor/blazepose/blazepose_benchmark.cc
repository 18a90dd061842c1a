// Speed of the BlazePose regressor per frame (tracking mode and with the detector, 1 and 2
// threads) and of its pre/post-processing alone, on a frame of the shared video (960 × 540).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <glog/logging.h>
#include <opencv2/videoio.hpp>

#include "vnect/regressor/blazepose/aux_landmark_smoother.h"
#include "vnect/regressor/blazepose/blazepose_regressor.h"
#include "vnect/regressor/blazepose/image_to_tensor.h"
#include "vnect/regressor/blazepose/joint_mapping.h"
#include "vnect/regressor/blazepose/region_of_interest.h"

namespace vnect::blazepose {
namespace {

const cv::Mat& VideoFrame() {
  static const cv::Mat frame = [] {
    cv::VideoCapture capture(std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4");
    cv::Mat f;
    CHECK(capture.read(f)) << "cannot read the shared video";
    return f;
  }();
  return frame;
}

std::unique_ptr<BlazePoseRegressor> MakeRegressor(int model, int threads, bool tracking) {
  BlazePoseOptions options;
  options.model = static_cast<LandmarkModel>(model);
  options.model_dir = VNECT_MODEL_DIR;
  options.num_threads = threads;
  options.tracking = tracking;
  auto regressor = BlazePoseRegressor::Create(options);
  CHECK(regressor.ok()) << regressor.status().ToString();
  return std::move(regressor).value();
}

// Args: model (0 lite, 1 full, 2 heavy), threads.
void BM_RegressorTracking(benchmark::State& state) {
  auto regressor = MakeRegressor(state.range(0), state.range(1), /*tracking=*/true);
  int64_t t_us = 0;
  auto first = regressor->Process(VideoFrame(), t_us);  // Detector runs once, here.
  CHECK(first.ok() && first->size() == 1);
  for (auto _ : state) {
    t_us += 40'000;
    auto estimate = regressor->Process(VideoFrame(), t_us);
    CHECK(estimate.ok() && estimate->size() == 1 && !estimate->front().from_detector);
    benchmark::DoNotOptimize(estimate);
  }
}

void BM_RegressorWithDetector(benchmark::State& state) {
  auto regressor = MakeRegressor(state.range(0), state.range(1), /*tracking=*/false);
  for (auto _ : state) {
    auto estimate = regressor->Process(VideoFrame(), 0);
    CHECK(estimate.ok() && estimate->size() == 1 && estimate->front().from_detector);
    benchmark::DoNotOptimize(estimate);
  }
}

void ModelArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"model", "threads"});
  for (int model = 0; model < 3; ++model) {
    for (int threads : {1, 2}) b->Args({model, threads});
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_RegressorWithDetector)->Apply(ModelArgs);
BENCHMARK(BM_RegressorTracking)->Apply(ModelArgs);

// Real network outputs for the video frame, computed once, so that pre/post-processing can be
// timed without the networks.
struct RealOutputs {
  std::vector<Anchor> anchors = GenerateSsdAnchors(SsdAnchorOptions{});
  std::vector<float> boxes, scores, landmarks, heatmap, world;
};

const RealOutputs& Outputs() {
  static const RealOutputs outputs = [] {
    RealOutputs o;
    const cv::Mat& frame = VideoFrame();
    const std::string dir = VNECT_MODEL_DIR;
    auto detector = infer::Interpreter::Create(dir + "/pose_detection.tflite", {});
    auto landmarker = infer::Interpreter::Create(dir + "/pose_landmark_full.tflite", {});
    CHECK(detector.ok() && landmarker.ok());
    auto copy = [](infer::Interpreter& model, const char* name) {
      const int i = *model.FindOutput(name);
      const float* p = model.output_data(i);
      return std::vector<float>(p, p + model.outputs()[i].num_elements());
    };
    RotatedRect whole{0.5f * frame.cols, 0.5f * frame.rows, float(frame.cols), float(frame.rows), 0};
    const LetterboxPadding padding = PadRoiToAspect(224, 224, &whole);
    ImageToTensor(frame, whole, {224, 224, -1.0f, 1.0f, BorderMode::kZero},
                  (*detector)->input_data(0));
    CHECK((*detector)->Invoke().ok());
    o.boxes = copy(**detector, "Identity");
    o.scores = copy(**detector, "Identity_1");
    const auto found = WeightedNonMaxSuppression(DecodeDetections(o.boxes, o.scores, o.anchors, {}), 0.3f);
    CHECK(!found.empty());
    const PoseDetection d = RemoveDetectionLetterbox(found[0], padding);
    const NormalizedRect roi =
        RoiFromAlignmentPoints(d.keypoints[0], d.keypoints[1], frame.cols, frame.rows, 1.25f);
    ImageToTensor(frame, ToPixels(roi, frame.cols, frame.rows),
                  {256, 256, 0.0f, 1.0f, BorderMode::kReplicate}, (*landmarker)->input_data(0));
    CHECK((*landmarker)->Invoke().ok());
    o.landmarks = copy(**landmarker, "Identity");
    o.heatmap = copy(**landmarker, "Identity_3");
    o.world = copy(**landmarker, "Identity_4");
    return o;
  }();
  return outputs;
}

// The detector's share of a frame without the network: the 224 letterbox of the 960 × 540 frame,
// anchor decoding + weighted NMS on the detector's real outputs, letterbox removal, the region.
void BM_DetectorPrePost(benchmark::State& state) {
  const cv::Mat& frame = VideoFrame();
  const RealOutputs& o = Outputs();
  std::vector<float> input(224 * 224 * 3);
  for (auto _ : state) {
    RotatedRect letterbox{0.5f * frame.cols, 0.5f * frame.rows, float(frame.cols),
                          float(frame.rows), 0};
    const LetterboxPadding pad = PadRoiToAspect(224, 224, &letterbox);
    ImageToTensor(frame, letterbox, {224, 224, -1.0f, 1.0f, BorderMode::kZero}, input.data());
    const auto found = WeightedNonMaxSuppression(DecodeDetections(o.boxes, o.scores, o.anchors, {}), 0.3f);
    const PoseDetection d = RemoveDetectionLetterbox(found[0], pad);
    benchmark::DoNotOptimize(
        RoiFromAlignmentPoints(d.keypoints[0], d.keypoints[1], frame.cols, frame.rows, 1.25f));
    benchmark::DoNotOptimize(input.data());
  }
}
BENCHMARK(BM_DetectorPrePost)->Unit(benchmark::kMicrosecond);

// The rotated 256 × 256 crop alone (frame 0's region, MediaPipe's), the share of
// BM_LandmarkPrePost that every network input of the body and hand paths pays.
void BM_RotatedCrop(benchmark::State& state) {
  const cv::Mat& frame = VideoFrame();
  const NormalizedRect roi{0.516f, 0.499f, 0.583f, 1.036f, 0.049f};
  std::vector<float> input(256 * 256 * 3);
  for (auto _ : state) {
    ImageToTensor(frame, ToPixels(roi, frame.cols, frame.rows),
                  {256, 256, 0.0f, 1.0f, BorderMode::kReplicate}, input.data());
    benchmark::DoNotOptimize(input.data());
  }
}
BENCHMARK(BM_RotatedCrop)->Unit(benchmark::kMicrosecond);

// A tracking frame's share without the network: the rotated 256 crop, landmark decoding +
// heatmap refinement + projection + world rotation on the landmark model's real outputs, the
// aux smoothing and next region, and the 33 → 21 mapping.
void BM_LandmarkPrePost(benchmark::State& state) {
  const cv::Mat& frame = VideoFrame();
  const RealOutputs& o = Outputs();
  const NormalizedRect roi{0.516f, 0.499f, 0.583f, 1.036f, 0.049f};  // Frame 0's, from MediaPipe.
  std::vector<float> input(256 * 256 * 3);
  AuxLandmarkSmoother smoother;
  int64_t t_us = 0;
  for (auto _ : state) {
    ImageToTensor(frame, ToPixels(roi, frame.cols, frame.rows),
                  {256, 256, 0.0f, 1.0f, BorderMode::kReplicate}, input.data());
    std::vector<Landmark> landmarks = DecodeLandmarks(o.landmarks, 256);
    RefineLandmarksFromHeatmap(o.heatmap, 64, 64, 7, 0.5f, &landmarks);
    ProjectLandmarksToImage(roi, &landmarks);
    const std::vector<Landmark> world = DecodeWorldLandmarks(o.world, roi, landmarks);
    for (Landmark& l : landmarks) {
      l.x *= frame.cols;
      l.y *= frame.rows;
    }
    const auto aux = smoother.Apply({Point2f{landmarks[33].x, landmarks[33].y},
                                     Point2f{landmarks[34].x, landmarks[34].y}},
                                    t_us += 40'000);
    benchmark::DoNotOptimize(RoiFromAlignmentPoints(
        {aux[0].x / frame.cols, aux[0].y / frame.rows}, {aux[1].x / frame.cols, aux[1].y / frame.rows},
        frame.cols, frame.rows, 1.25f));
    Keypoints2D keypoints;
    Joints3D joints;
    LandmarksToJoints(landmarks, world, &keypoints, &joints);
    benchmark::DoNotOptimize(joints);
    benchmark::DoNotOptimize(input.data());
  }
}
BENCHMARK(BM_LandmarkPrePost)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace vnect::blazepose
