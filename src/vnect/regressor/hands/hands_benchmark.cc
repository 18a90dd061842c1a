// Cost of each hand network (hand_recrop, hand_landmark_full and _lite) on a real hand region, and
// of the whole hand path for one person (both hands: two of each network plus the regions; the
// sides one after the other or at once), on the photo standing_white_bg.jpg, 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <string>

#include <glog/logging.h>
#include <opencv2/imgcodecs.hpp>

#include "vnect/pipeline/worker_pool.h"
#include "vnect/regressor/blazepose/blazepose_regressor.h"
#include "vnect/regressor/hands/hand_landmarker.h"
#include "vnect/regressor/hands/hand_tracker.h"

namespace vnect::hands {
namespace {

const cv::Mat& Photo() {
  static const cv::Mat image =
      cv::imread(std::string(VNECT_DATA_DIR) + "/images/standing_white_bg.jpg");
  CHECK(!image.empty()) << "cannot read the shared photo";
  return image;
}

// The person's body landmarks, found once.
const std::vector<NetworkLandmark>& Body() {
  static const std::vector<NetworkLandmark> body = [] {
    blazepose::BlazePoseOptions options;
    options.model_dir = VNECT_MODEL_DIR;
    options.tracking = false;
    auto regressor = blazepose::BlazePoseRegressor::Create(options);
    CHECK(regressor.ok()) << regressor.status().ToString();
    auto people = (*regressor)->Process(Photo(), 0);
    CHECK(people.ok() && people->size() == 1);
    return people->front().landmarks;
  }();
  return body;
}

HandModelOptions Models(int threads, HandLandmarkModel model = HandLandmarkModel::kFull) {
  HandModelOptions options;
  options.model_dir = VNECT_MODEL_DIR;
  options.num_threads = threads;
  options.landmark_model = model;
  return options;
}

// The left hand's region from the body, as the hand path makes it.
NormalizedRect LeftRoiFromPose() {
  const auto point = [](const NetworkLandmark& l) {
    return Point2f{static_cast<float>(l.px.x() / Photo().cols),
                   static_cast<float>(l.px.y() / Photo().rows)};
  };
  return RoiFromPose(point(Body()[15]), point(Body()[17]), point(Body()[19]), Photo().cols,
                     Photo().rows);
}

// Args: threads. Crop, network, decoding.
void BM_HandRecrop(benchmark::State& state) {
  auto models = HandLandmarker::Create(Models(state.range(0)));
  CHECK(models.ok()) << models.status().ToString();
  const NormalizedRect roi = LeftRoiFromPose();
  for (auto _ : state) {
    auto keypoints = (*models)->Recrop(Photo(), roi);
    CHECK(keypoints.ok());
    benchmark::DoNotOptimize(keypoints);
  }
}

void BM_HandLandmark(benchmark::State& state, HandLandmarkModel model) {
  auto models = HandLandmarker::Create(Models(state.range(0), model));
  CHECK(models.ok()) << models.status().ToString();
  auto keypoints = (*models)->Recrop(Photo(), LeftRoiFromPose());
  CHECK(keypoints.ok());
  const NormalizedRect roi = RoiFromRecrop(*keypoints, Photo().cols, Photo().rows);
  for (auto _ : state) {
    auto hand = (*models)->Landmarks(Photo(), roi);
    CHECK(hand.ok() && hand->presence > 0.5f);
    benchmark::DoNotOptimize(hand);
  }
}

// Both hands of one person, tracking on (the recrop network runs every frame regardless).
// Args: threads per network, workers of the pipeline's pool (2: both hands at once).
void BM_HandPathOnePerson(benchmark::State& state) {
  HandTrackerOptions options;
  options.workers = static_cast<int>(state.range(1));
  auto tracker = HandTracker::Create(Models(state.range(0)), options);
  CHECK(tracker.ok()) << tracker.status().ToString();
  WorkerPool pool(options.workers);
  const std::vector<HandTracker::Person> person = {{0, &Body(), nullptr}};
  for (auto _ : state) {
    auto hands = (*tracker)->Process(Photo(), person, pool);
    CHECK(hands.ok() && hands->front().left && hands->front().right);
    benchmark::DoNotOptimize(hands);
  }
}

BENCHMARK(BM_HandRecrop)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HandLandmark, full, HandLandmarkModel::kFull)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_HandLandmark, lite, HandLandmarkModel::kLite)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HandPathOnePerson)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 1})
    ->UseRealTime()  // One hand runs on another thread: CPU time of this one says little.
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vnect::hands
