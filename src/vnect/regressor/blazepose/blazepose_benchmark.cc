// Speed of the BlazePose regressor per frame (tracking mode and with the detector) and of its
// pre/post-processing alone, on a frame of the shared video (960 × 540).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include <glog/logging.h>
#include <opencv2/videoio.hpp>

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
  CHECK(first.ok() && first->detected);
  for (auto _ : state) {
    t_us += 40'000;
    auto estimate = regressor->Process(VideoFrame(), t_us);
    CHECK(estimate.ok() && estimate->detected && !estimate->from_detector);
    benchmark::DoNotOptimize(estimate);
  }
}

void BM_RegressorWithDetector(benchmark::State& state) {
  auto regressor = MakeRegressor(state.range(0), state.range(1), /*tracking=*/false);
  for (auto _ : state) {
    auto estimate = regressor->Process(VideoFrame(), 0);
    CHECK(estimate.ok() && estimate->detected && estimate->from_detector);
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

// Everything but the two networks for one frame with the detector: the 224 letterbox, anchor
// decoding + weighted NMS on the detector's real outputs, the region, the 256 crop, landmark
// decoding + heatmap refinement + projection + world rotation on the landmark model's real
// outputs, and the 33 → 21 mapping.
void BM_PrePostProcessing(benchmark::State& state) {
  const cv::Mat& frame = VideoFrame();
  BlazePoseOptions options;
  options.model_dir = VNECT_MODEL_DIR;
  infer::InterpreterOptions io;
  auto detector = infer::Interpreter::Create(options.model_dir + "/pose_detection.tflite", io);
  auto landmarker = infer::Interpreter::Create(options.model_dir + "/pose_landmark_full.tflite", io);
  CHECK(detector.ok() && landmarker.ok());
  const std::vector<Anchor> anchors = GenerateSsdAnchors(SsdAnchorOptions{});
  std::vector<float> det_input(224 * 224 * 3), lm_input(256 * 256 * 3);

  // One real pass to get real network outputs.
  RotatedRect whole{0.5f * frame.cols, 0.5f * frame.rows, float(frame.cols), float(frame.rows), 0};
  const LetterboxPadding padding = PadRoiToAspect(224, 224, &whole);
  TensorTransformOptions det_transform{224, 224, -1.0f, 1.0f, BorderMode::kZero};
  ImageToTensor(frame, whole, det_transform, (*detector)->input_data(0));
  CHECK((*detector)->Invoke().ok());
  const std::vector<float> boxes((*detector)->output_data(*(*detector)->FindOutput("Identity")),
                                 (*detector)->output_data(*(*detector)->FindOutput("Identity")) +
                                     anchors.size() * 12);
  const float* score_data = (*detector)->output_data(*(*detector)->FindOutput("Identity_1"));
  const std::vector<float> scores(score_data, score_data + anchors.size());
  auto detections = WeightedNonMaxSuppression(DecodeDetections(boxes, scores, anchors, {}), 0.3f);
  CHECK(!detections.empty());
  const PoseDetection detection = RemoveDetectionLetterbox(detections[0], padding);
  const NormalizedRect roi = RoiFromAlignmentPoints(detection.keypoints[0], detection.keypoints[1],
                                                    frame.cols, frame.rows, 1.25f);
  TensorTransformOptions lm_transform{256, 256, 0.0f, 1.0f, BorderMode::kReplicate};
  ImageToTensor(frame, ToPixels(roi, frame.cols, frame.rows), lm_transform,
                (*landmarker)->input_data(0));
  CHECK((*landmarker)->Invoke().ok());
  auto copy = [&](const char* name) {
    const int i = *(*landmarker)->FindOutput(name);
    const float* p = (*landmarker)->output_data(i);
    return std::vector<float>(p, p + (*landmarker)->outputs()[i].num_elements());
  };
  const std::vector<float> raw_landmarks = copy("Identity"), heatmap = copy("Identity_3"),
                           raw_world = copy("Identity_4");

  for (auto _ : state) {
    RotatedRect letterbox{0.5f * frame.cols, 0.5f * frame.rows, float(frame.cols),
                          float(frame.rows), 0};
    const LetterboxPadding pad = PadRoiToAspect(224, 224, &letterbox);
    ImageToTensor(frame, letterbox, det_transform, det_input.data());
    auto found = WeightedNonMaxSuppression(DecodeDetections(boxes, scores, anchors, {}), 0.3f);
    const PoseDetection d = RemoveDetectionLetterbox(found[0], pad);
    const NormalizedRect r =
        RoiFromAlignmentPoints(d.keypoints[0], d.keypoints[1], frame.cols, frame.rows, 1.25f);
    ImageToTensor(frame, ToPixels(r, frame.cols, frame.rows), lm_transform, lm_input.data());
    std::vector<Landmark> landmarks = DecodeLandmarks(raw_landmarks, 256);
    RefineLandmarksFromHeatmap(heatmap, 64, 64, 7, 0.5f, &landmarks);
    ProjectLandmarksToImage(r, &landmarks);
    std::vector<Landmark> world = DecodeWorldLandmarks(raw_world, r, landmarks);
    for (Landmark& l : landmarks) {
      l.x *= frame.cols;
      l.y *= frame.rows;
    }
    Keypoints2D keypoints;
    Joints3D joints;
    LandmarksToJoints(landmarks, world, &keypoints, &joints);
    benchmark::DoNotOptimize(joints);
    benchmark::DoNotOptimize(det_input.data());
    benchmark::DoNotOptimize(lm_input.data());
  }
}
BENCHMARK(BM_PrePostProcessing)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace vnect::blazepose
