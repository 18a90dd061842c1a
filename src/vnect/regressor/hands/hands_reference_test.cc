#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "vnect/pipeline/worker_pool.h"
#include "vnect/regressor/blazepose/blazepose_regressor.h"
#include "vnect/regressor/blazepose/mediapipe_reference.h"
#include "vnect/regressor/hands/hand_tracker.h"
#include "vnect/regressor/hands/hands_regressor.h"

namespace vnect::hands {
namespace {

using blazepose::testing::FfmpegFrames;
using blazepose::testing::ReadReference;
using blazepose::testing::ReferenceDir;
using blazepose::testing::ReferenceFrame;
using blazepose::testing::ReferenceHand;

// The acceptance bounds on each hand's 21 landmarks, in pixels.
constexpr double kMedianBoundPx = 0.5;
constexpr double kWorstBoundPx = 3.0;

const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

std::unique_ptr<blazepose::BlazePoseRegressor> MakeBody(bool tracking) {
  blazepose::BlazePoseOptions options;
  options.model = blazepose::LandmarkModel::kFull;  // Holistic's complexity 1.
  options.model_dir = VNECT_MODEL_DIR;
  options.tracking = tracking;
  auto body = blazepose::BlazePoseRegressor::Create(options);
  EXPECT_TRUE(body.ok()) << body.status().ToString();
  return body.ok() ? std::move(body).value() : nullptr;
}

std::unique_ptr<HandTracker> MakeTracker(bool tracking,
                                         HandLandmarkModel model = HandLandmarkModel::kFull) {
  HandModelOptions models;
  models.model_dir = VNECT_MODEL_DIR;
  models.landmark_model = model;
  HandTrackerOptions options;
  options.tracking = tracking;
  auto tracker = HandTracker::Create(models, options);
  EXPECT_TRUE(tracker.ok()) << tracker.status().ToString();
  return tracker.ok() ? std::move(tracker).value() : nullptr;
}

struct PixelErrors {
  double median = 0, worst = 0;
};

PixelErrors HandErrors(const HandObservation& ours, const ReferenceHand& ref) {
  std::vector<double> d;
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    d.push_back(std::hypot(ours.landmarks_px[i].x() - ref.landmarks[i].x,
                           ours.landmarks_px[i].y() - ref.landmarks[i].y));
  }
  std::sort(d.begin(), d.end());
  return {d[d.size() / 2], d.back()};
}

void ExpectRectNear(const NormalizedRect& ours, const NormalizedRect& ref, int width, int height,
                    double tolerance_px, const std::string& what) {
  EXPECT_NEAR(ours.x_center * width, ref.x_center * width, tolerance_px) << what;
  EXPECT_NEAR(ours.y_center * height, ref.y_center * height, tolerance_px) << what;
  EXPECT_NEAR(ours.width * width, ref.width * width, tolerance_px) << what;
  EXPECT_NEAR(std::remainder(ours.rotation - ref.rotation, 2 * M_PI), 0.0, 5e-3) << what;
}

// One hand of one frame against MediaPipe's: the same decision (attempted, found), the same
// regions, and the landmarks within the bounds. Returns the errors of a hand both found.
std::optional<PixelErrors> CompareHand(const std::optional<HandObservation>& ours,
                                       const HandStep& step, const ReferenceHand& ref,
                                       const ReferenceFrame& frame, const std::string& what) {
  EXPECT_EQ(step.attempted, ref.roi_from_pose.has_value()) << what;
  EXPECT_EQ(ours.has_value(), ref.roi_from_pose.has_value()) << what;
  if (step.attempted && ref.roi_from_pose) {
    // The body landmarks are ours, a few thousandths of a pixel from MediaPipe's.
    ExpectRectNear(step.roi_from_pose, *ref.roi_from_pose, frame.width, frame.height, 0.05,
                   what + " roi_from_pose");
    ExpectRectNear(step.roi_from_recrop, *ref.roi_from_recrop, frame.width, frame.height, 0.1,
                   what + " roi_from_recrop");
    ExpectRectNear(step.tracking_roi, *ref.tracking_roi, frame.width, frame.height, 0.1,
                   what + " tracking_roi");
    // 5e-3: on coco_415_tennis the right hand's region holds no hand (flag 0.01) and hand_recrop
    // turns a few thousandths of a pixel in the body landmarks into 1.8e-3 rad of region
    // rotation and 1.4e-3 of flag; on the found hands both are far closer.
    EXPECT_NEAR(step.network.presence, ref.presence, 5e-3) << what;
  }
  const bool found = ours.has_value() && ours->tracked;
  EXPECT_EQ(found, !ref.landmarks.empty()) << what;
  if (!found || ref.landmarks.empty()) return std::nullopt;
  const PixelErrors e = HandErrors(*ours, ref);
  EXPECT_LE(e.median, kMedianBoundPx) << what;
  EXPECT_LE(e.worst, kWorstBoundPx) << what;
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    // z: MediaPipe's on the scale of x_norm, ours on the scale of x in pixels.
    EXPECT_NEAR(ours->landmarks_px[i].z(), ref.landmarks[i].z * frame.width, 1.0) << what << i;
    const Eigen::Vector3d ref_world(ref.world_landmarks[i].x, ref.world_landmarks[i].y,
                                    ref.world_landmarks[i].z);
    EXPECT_LE((ours->world_landmarks_mm[i] - 1000.0 * ref_world).norm(), 1.0) << what << i;
  }
  return e;
}

struct Tally {
  int hands = 0;
  std::vector<double> medians;
  double worst = 0;
  void Add(const std::optional<PixelErrors>& e) {
    if (!e) return;
    ++hands;
    medians.push_back(e->median);
    worst = std::max(worst, e->worst);
  }
  void Print(const char* what) {
    std::sort(medians.begin(), medians.end());
    std::printf("%s: %d hands, per-hand median error: median %.4f px, largest %.4f px; worst "
                "landmark %.4f px\n",
                what, hands, medians.empty() ? 0.0 : medians[medians.size() / 2],
                medians.empty() ? 0.0 : medians.back(), worst);
  }
};

TEST(HandsReference, PhotosMatchMediaPipeHolistic) {
  auto body = MakeBody(/*tracking=*/false);
  auto tracker = MakeTracker(/*tracking=*/false);
  ASSERT_NE(body, nullptr);
  ASSERT_NE(tracker, nullptr);
  Tally tally;
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(ReferenceDir() + "/holistic/static/complexity_1")) {
    const ReferenceFrame ref = ReadReference(entry.path().string());
    const cv::Mat image = cv::imread(std::string(VNECT_DATA_DIR) + "/images/" + ref.image);
    ASSERT_FALSE(image.empty()) << ref.image;
    body->Reset();  // The reference reset MediaPipe's graph before each photo.
    tracker->Reset();
    auto people = body->Process(image, ref.timestamp_ms * 1000);
    ASSERT_TRUE(people.ok()) << people.status().ToString();
    ASSERT_EQ(people->size(), ref.detected ? 1u : 0u) << ref.image;
    HandSteps steps;
    Hands hands;
    if (!people->empty()) {
      auto found = tracker->Process(image, 0, people->front().landmarks, &steps);
      ASSERT_TRUE(found.ok()) << found.status().ToString();
      hands = *found;
    }
    tally.Add(CompareHand(hands.left, steps.left, ref.left_hand, ref, ref.image + " left"));
    tally.Add(CompareHand(hands.right, steps.right, ref.right_hand, ref, ref.image + " right"));
    ++files;
  }
  EXPECT_EQ(files, 6);
  // README: both hands on coco_241_standing, sitting_street and standing_white_bg.
  EXPECT_EQ(tally.hands, 6);
  tally.Print("photos");
}

std::string VideoFile(int index) {
  char name[64];
  std::snprintf(name, sizeof(name), "/holistic/video/complexity_1/frame_%05d.json", index);
  return ReferenceDir() + name;
}

// Every 5th frame of the shared video in order at MediaPipe's timestamps, the body and then the
// hands found on it (tracking as `vnect run`), each handed to `check` with the frame's reference;
// returns how many frames were compared (42 when FFmpeg decoded the video).
int ForEachReferenceFrame(
    HandLandmarkModel model,
    const std::function<void(int index, const ReferenceFrame&, const Hands&, const HandSteps&)>&
        check) {
  auto body = MakeBody(/*tracking=*/true);
  auto tracker = MakeTracker(/*tracking=*/true, model);
  if (body == nullptr || tracker == nullptr) return 0;
  FfmpegFrames frames(kVideo, 960, 540);
  cv::Mat frame;
  int compared = 0;
  for (int index = 0; index <= 205 && frames.Read(&frame); ++index) {
    if (index % 5 != 0) continue;
    const ReferenceFrame ref = ReadReference(VideoFile(index));
    auto people = body->Process(frame, ref.timestamp_ms * 1000);
    EXPECT_TRUE(people.ok()) << people.status().ToString();
    if (!people.ok() || people->size() != 1u) {
      ADD_FAILURE() << "frame " << index << ": expected one person";
      return compared;
    }
    HandSteps steps;
    auto hands = tracker->Process(frame, people->front().track_id, people->front().landmarks,
                                  &steps);
    EXPECT_TRUE(hands.ok()) << hands.status().ToString();
    if (!hands.ok()) return compared;
    check(index, ref, *hands, steps);
    ++compared;
  }
  return compared;
}

// Video mode over every 5th frame, fed in order at MediaPipe's timestamps: body regions and hand
// regions tracked from frame to frame, through the decorator `--hands` uses.
TEST(HandsReference, VideoTrackingMatchesMediaPipeHolistic) {
  Tally tally;
  int from_previous = 0, left_found = 0, right_found = 0;
  const int compared = ForEachReferenceFrame(
      HandLandmarkModel::kFull,
      [&](int index, const ReferenceFrame& ref, const Hands& hands, const HandSteps& steps) {
        const std::string what = "frame " + std::to_string(index);
        tally.Add(CompareHand(hands.left, steps.left, ref.left_hand, ref, what + " left"));
        tally.Add(CompareHand(hands.right, steps.right, ref.right_hand, ref, what + " right"));
        from_previous += steps.left.from_previous_frame + steps.right.from_previous_frame;
        left_found += hands.left && hands.left->tracked;
        right_found += hands.right && hands.right->tracked;
      });
  ASSERT_EQ(compared, 42) << "could not decode the video with ffmpeg (scripts/setup.sh installs it)";
  EXPECT_EQ(left_found, 33);  // README: left hand in 33 of 42 frames, right in 36.
  EXPECT_EQ(right_found, 36);
  EXPECT_GT(from_previous, 0);  // Some regions came from the previous frame's hand landmarks.
  std::printf("video: %d regions from the previous frame's landmarks\n", from_previous);
  tally.Print("video");
}

// The lite hand landmark network against MediaPipe Holistic's (full) on the same video: not the
// same network, so not the same numbers, but the same hands found and their landmarks near.
TEST(HandsReference, LiteHandModelStaysNearMediaPipeHolistic) {
  Tally tally;
  int only_lite = 0, only_full = 0;
  const int compared = ForEachReferenceFrame(
      HandLandmarkModel::kLite,
      [&](int, const ReferenceFrame& ref, const Hands& hands, const HandSteps&) {
        for (const auto& [ours, theirs] : {std::pair{&hands.left, &ref.left_hand},
                                           std::pair{&hands.right, &ref.right_hand}}) {
          const bool found = ours->has_value() && (*ours)->tracked;
          only_lite += found && theirs->landmarks.empty();
          only_full += !found && !theirs->landmarks.empty();
          if (found && !theirs->landmarks.empty()) tally.Add(HandErrors(**ours, *theirs));
        }
      });
  ASSERT_EQ(compared, 42) << "could not decode the video with ffmpeg (scripts/setup.sh installs it)";
  tally.Print("video, lite hand network against Holistic's full");
  std::sort(tally.medians.begin(), tally.medians.end());
  std::printf("found by the lite network only: %d, by Holistic's only: %d\n", only_lite,
              only_full);
  // Measured 2026-12-25: 62 hands both found, 5 found only by lite and 7 only by Holistic of the
  // 84 hand slots; per-hand median error 1.11 px (median), 9.8 px (largest); worst landmark 15.9 px.
  EXPECT_LE(only_lite, 8);
  EXPECT_LE(only_full, 10);
  ASSERT_GE(tally.hands, 55);
  EXPECT_LE(tally.medians[tally.medians.size() / 2], 1.5);
  EXPECT_LE(tally.medians.back(), 12.0);
}

// The decorator fills every person's hands and keeps the body's result otherwise.
TEST(HandsRegressor, AddsHandsToTheBodyRegressorsPeople) {
  const cv::Mat image = cv::imread(std::string(VNECT_DATA_DIR) + "/images/standing_white_bg.jpg");
  ASSERT_FALSE(image.empty());
  auto plain = MakeBody(/*tracking=*/false);
  ASSERT_NE(plain, nullptr);
  auto without = plain->Process(image, 0);
  ASSERT_TRUE(without.ok());
  HandsRegressor regressor(MakeBody(/*tracking=*/false), MakeTracker(/*tracking=*/false));
  EXPECT_EQ(regressor.name(), "blazepose-full+hands");
  auto with = regressor.Process(image, 0);
  ASSERT_TRUE(with.ok()) << with.status().ToString();
  ASSERT_EQ(with->size(), 1u);
  ASSERT_EQ(without->size(), 1u);
  EXPECT_EQ(with->front().keypoints_2d[0].px, without->front().keypoints_2d[0].px);
  EXPECT_FALSE(without->front().hands.left.has_value());
  ASSERT_TRUE(with->front().hands.left.has_value());
  ASSERT_TRUE(with->front().hands.right.has_value());
  EXPECT_TRUE(with->front().hands.left->tracked);
  EXPECT_TRUE(with->front().hands.right->tracked);
  // The person faces the camera: their left hand is on the image's right.
  EXPECT_GT(with->front().hands.left->landmarks_px[0].x(),
            with->front().hands.right->landmarks_px[0].x());
  EXPECT_GT(regressor.last_hands_us().value_or(0), 0);
  // Nobody in view: no hands, no error.
  auto blank = regressor.Process(cv::Mat(240, 320, CV_8UC3, cv::Scalar(255, 255, 255)), 0);
  ASSERT_TRUE(blank.ok());
  EXPECT_TRUE(blank->empty());
}

// Every hand a task of its own on two workers (the pipeline's WorkerPool) gives exactly what one
// after the other gives; a runner with more workers than network copies is refused.
TEST(HandTracker, HandsSideBySideGiveTheSameHands) {
  const cv::Mat image = cv::imread(std::string(VNECT_DATA_DIR) + "/images/sitting_street.jpg");
  ASSERT_FALSE(image.empty());
  auto body = MakeBody(/*tracking=*/false);
  ASSERT_NE(body, nullptr);
  auto people = body->Process(image, 0);
  ASSERT_TRUE(people.ok() && people->size() == 1u);
  HandModelOptions models;
  models.model_dir = VNECT_MODEL_DIR;
  HandTrackerOptions two;
  two.workers = 2;
  auto side_by_side = HandTracker::Create(models, two);
  auto one_by_one = MakeTracker(/*tracking=*/true);
  ASSERT_TRUE(side_by_side.ok()) << side_by_side.status().ToString();
  ASSERT_NE(one_by_one, nullptr);
  WorkerPool pool(2);
  const std::vector<HandTracker::Person> person = {{0, &people->front().landmarks, nullptr}};
  for (int frame = 0; frame < 2; ++frame) {  // The second frame tracks from the first.
    auto a = one_by_one->Process(image, 0, people->front().landmarks);
    auto b = (*side_by_side)->Process(image, person, pool);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(b->size(), 1u);
    const Hands& hands = b->front();
    ASSERT_TRUE(a->left && hands.left && a->right && hands.right);
    EXPECT_EQ(a->left->landmarks_px, hands.left->landmarks_px);
    EXPECT_EQ(a->right->landmarks_px, hands.right->landmarks_px);
    EXPECT_EQ(a->right->world_landmarks_mm, hands.right->world_landmarks_mm);
  }
  auto refused = one_by_one->Process(image, person, pool);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kInternal);
}

TEST(HandTracker, RefusesABodyWithoutBlazePosesLandmarks) {
  auto tracker = MakeTracker(/*tracking=*/true);
  ASSERT_NE(tracker, nullptr);
  const cv::Mat image(64, 64, CV_8UC3, cv::Scalar(0, 0, 0));
  auto hands = tracker->Process(image, 0, std::vector<NetworkLandmark>(21));
  ASSERT_FALSE(hands.ok());
  EXPECT_EQ(hands.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(hands.status().message().find("33"), std::string::npos) << hands.status().ToString();
}

// A missing or corrupt hand model is an error at load that names the file, for either hand
// landmark network.
class HandModelFiles : public ::testing::TestWithParam<HandLandmarkModel> {};

TEST_P(HandModelFiles, MissingOrCorruptModelNamesTheFile) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "hand_models";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  HandModelOptions options;
  options.model_dir = dir.string();
  options.landmark_model = GetParam();
  const std::string hand_file = HandLandmarkModelFile(GetParam());
  auto missing = HandLandmarker::Create(options);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find(kRecropModelFile), std::string::npos)
      << missing.status().ToString();
  EXPECT_NE(missing.status().message().find("scripts/fetch_models.sh"), std::string::npos);

  std::filesystem::copy_file(std::filesystem::path(VNECT_MODEL_DIR) / kRecropModelFile,
                             dir / kRecropModelFile);
  auto second_missing = HandLandmarker::Create(options);
  ASSERT_FALSE(second_missing.ok());
  EXPECT_NE(second_missing.status().message().find(hand_file), std::string::npos)
      << second_missing.status().ToString();

  // The real model cut short: a truncated download.
  std::ifstream real(std::filesystem::path(VNECT_MODEL_DIR) / hand_file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(real)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 100000u);
  std::ofstream(dir / hand_file, std::ios::binary) << bytes.substr(0, 100000);
  auto corrupt = HandLandmarker::Create(options);
  ASSERT_FALSE(corrupt.ok());
  EXPECT_EQ(corrupt.status().code(), StatusCode::kDataLoss) << corrupt.status().ToString();
  EXPECT_NE(corrupt.status().message().find(hand_file), std::string::npos)
      << corrupt.status().ToString();

  // Another model in its place (the pose detector takes a 224 × 224 image too, but has other
  // outputs).
  std::filesystem::copy_file(std::filesystem::path(VNECT_MODEL_DIR) / "pose_detection.tflite",
                             dir / hand_file, std::filesystem::copy_options::overwrite_existing);
  auto wrong = HandLandmarker::Create(options);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find(hand_file), std::string::npos)
      << wrong.status().ToString();
}

INSTANTIATE_TEST_SUITE_P(LiteAndFull, HandModelFiles,
                         ::testing::Values(HandLandmarkModel::kLite, HandLandmarkModel::kFull),
                         [](const auto& info) { return HandLandmarkModelName(info.param); });

}  // namespace
}  // namespace vnect::hands
