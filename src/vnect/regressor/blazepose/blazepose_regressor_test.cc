#include "vnect/regressor/blazepose/blazepose_regressor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "vnect/regressor/blazepose/joint_mapping.h"
#include "vnect/regressor/blazepose/mediapipe_reference.h"

namespace vnect::blazepose {
namespace {

using testing::FfmpegFrames;
using testing::kModelNames;
using testing::ReadReference;
using testing::ReferenceDir;
using testing::ReferenceFrame;

// The acceptance bounds on the 33 image landmarks, in pixels.
constexpr double kMedianBoundPx = 0.5;
constexpr double kWorstBoundPx = 3.0;

std::unique_ptr<BlazePoseRegressor> MakeRegressor(LandmarkModel model, bool tracking) {
  BlazePoseOptions options;
  options.model = model;
  options.model_dir = VNECT_MODEL_DIR;
  options.tracking = tracking;
  options.num_threads = 1;  // CI has two cores shared by every test.
  auto regressor = BlazePoseRegressor::Create(options);
  EXPECT_TRUE(regressor.ok()) << regressor.status().ToString();
  return regressor.ok() ? std::move(regressor).value() : nullptr;
}

struct PixelErrors {
  double median = 0, worst = 0;
};

PixelErrors LandmarkErrors(const std::vector<Landmark>& ours, const std::vector<Landmark>& ref) {
  std::vector<double> d;
  for (size_t i = 0; i < ref.size(); ++i) d.push_back(std::hypot(ours[i].x - ref[i].x, ours[i].y - ref[i].y));
  std::sort(d.begin(), d.end());
  return {0.5 * (d[d.size() / 2] + d[(d.size() - 1) / 2]), d.back()};
}

double WorstWorldError(const std::vector<Landmark>& ours, const std::vector<Landmark>& ref) {
  double worst = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    worst = std::max({worst, double(std::abs(ours[i].x - ref[i].x)),
                      double(std::abs(ours[i].y - ref[i].y)), double(std::abs(ours[i].z - ref[i].z))});
  }
  return worst;
}

void ExpectRectNear(const NormalizedRect& ours, const NormalizedRect& ref, int width, int height,
                    const std::string& what) {
  EXPECT_NEAR(ours.x_center * width, ref.x_center * width, 0.5) << what;
  EXPECT_NEAR(ours.y_center * height, ref.y_center * height, 0.5) << what;
  EXPECT_NEAR(ours.width * width, ref.width * width, 1.0) << what;
  EXPECT_NEAR(ours.rotation, ref.rotation, 2e-3) << what;
}

// Compares one frame's result with MediaPipe's and returns the landmark errors.
PixelErrors CompareFrame(const BlazePoseResult& ours, const ReferenceFrame& ref,
                         const std::string& what) {
  EXPECT_EQ(ours.detected, ref.detected) << what;
  if (!ours.detected || !ref.detected) return {};
  if (ref.roi_from_detection) {
    EXPECT_TRUE(ours.from_detector) << what;
    ExpectRectNear(ours.roi, *ref.roi_from_detection, ref.width, ref.height, what + " roi");
  }
  if (ref.roi_from_landmarks && ours.next_roi) {
    ExpectRectNear(*ours.next_roi, *ref.roi_from_landmarks, ref.width, ref.height,
                   what + " next roi");
  }
  const PixelErrors errors = LandmarkErrors(ours.landmarks, ref.landmarks);
  EXPECT_LE(errors.median, kMedianBoundPx) << what;
  EXPECT_LE(errors.worst, kWorstBoundPx) << what;
  EXPECT_LE(WorstWorldError(ours.world_landmarks, ref.world_landmarks), 0.01) << what;
  for (size_t i = 0; i < ref.landmarks.size(); ++i) {
    EXPECT_NEAR(ours.landmarks[i].visibility, ref.landmarks[i].visibility, 0.02) << what << " " << i;
  }
  return errors;
}

TEST(BlazePoseRegressor, MissingModelSaysHowToFetchIt) {
  BlazePoseOptions options;
  options.model_dir = ::testing::TempDir() + "/no_models_here";
  auto regressor = BlazePoseRegressor::Create(options);
  ASSERT_FALSE(regressor.ok());
  EXPECT_EQ(regressor.status().code(), StatusCode::kNotFound);
  EXPECT_NE(regressor.status().message().find("scripts/fetch_models.sh"), std::string::npos)
      << regressor.status().ToString();
}

TEST(BlazePoseRegressor, RejectsEmptyAndNonBgrImages) {
  auto regressor = MakeRegressor(LandmarkModel::kLite, /*tracking=*/true);
  ASSERT_NE(regressor, nullptr);
  EXPECT_EQ(regressor->Process(cv::Mat(), 0).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(regressor->Process(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), 0).status().code(),
            StatusCode::kInvalidArgument);
  // A blank image is valid input with nobody in it.
  auto blank = regressor->Process(cv::Mat(240, 320, CV_8UC3, cv::Scalar(255, 255, 255)), 0);
  ASSERT_TRUE(blank.ok()) << blank.status().ToString();
  EXPECT_TRUE(blank->empty());
}

// Process() carries the person's whole landmark set, heels and fingers included, beside the 21
// joints mapped from it: the same numbers ProcessFrame gives, in the interface's units.
TEST(BlazePoseRegressor, ProcessCarriesThe33LandmarksAndTheMappedJoints) {
  cv::VideoCapture video(std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4");
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  auto regressor = MakeRegressor(LandmarkModel::kLite, /*tracking=*/false);
  ASSERT_NE(regressor, nullptr);
  auto full = regressor->ProcessFrame(frame, 0);
  ASSERT_TRUE(full.ok()) << full.status().ToString();
  ASSERT_TRUE(full->detected);
  auto people = regressor->Process(frame, 0);
  ASSERT_TRUE(people.ok()) << people.status().ToString();
  ASSERT_EQ(people->size(), 1u);
  const PersonEstimate& person = people->front();
  EXPECT_EQ(person.track_id, 0);
  EXPECT_TRUE(person.from_detector);
  ASSERT_EQ(person.landmarks.size(), static_cast<size_t>(kNumBodyLandmarks));
  for (int i = 0; i < kNumBodyLandmarks; ++i) {
    EXPECT_DOUBLE_EQ(person.landmarks[i].px.x(), full->landmarks[i].x) << i;
    EXPECT_DOUBLE_EQ(person.landmarks[i].px.y(), full->landmarks[i].y) << i;
    EXPECT_NEAR(person.landmarks[i].position_mm.z(), 1000.0 * full->world_landmarks[i].z, 1e-3) << i;
    EXPECT_DOUBLE_EQ(person.landmarks[i].visibility, full->landmarks[i].visibility) << i;
    EXPECT_DOUBLE_EQ(person.landmarks[i].presence, full->landmarks[i].presence) << i;
  }
  // The person stands in full view: the heels (29, 30), which no joint keeps, are seen.
  EXPECT_GT(person.landmarks[29].visibility, 0.5);
  EXPECT_GT(person.landmarks[30].visibility, 0.5);
  Keypoints2D keypoints;
  Joints3D joints;
  LandmarksToJoints(full->landmarks, full->world_landmarks, &keypoints, &joints);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(person.keypoints_2d[j].px, keypoints[j].px) << j;
    EXPECT_EQ(person.joints_3d_mm[j], joints[j]) << j;
  }
}

class BlazePoseReference : public ::testing::TestWithParam<int> {};

TEST_P(BlazePoseReference, PhotosMatchMediaPipe) {
  const int complexity = GetParam();
  auto regressor = MakeRegressor(static_cast<LandmarkModel>(complexity), /*tracking=*/false);
  ASSERT_NE(regressor, nullptr);
  const std::string dir = ReferenceDir() + "/static/complexity_" + std::to_string(complexity);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const ReferenceFrame ref = ReadReference(entry.path().string());
    const cv::Mat image = cv::imread(std::string(VNECT_DATA_DIR) + "/images/" + ref.image);
    ASSERT_FALSE(image.empty()) << ref.image;
    // OpenCV's libjpeg-turbo / libpng decode to the same pixels as Chromium's decoder.
    EXPECT_EQ(testing::RgbSha256(image), ref.rgb_sha256) << ref.image;
    regressor->Reset();  // The reference reset MediaPipe's graph before each photo.
    auto result = regressor->ProcessFrame(image, ref.timestamp_ms * 1000);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    const std::string what = ref.image + " " + kModelNames[complexity];
    const PixelErrors e = CompareFrame(*result, ref, what);
    if (result->detected && ref.detection) {
      ASSERT_TRUE(result->detection.has_value());
      EXPECT_NEAR(result->detection->score, ref.detection->score, 2e-3) << what;
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(result->detection->keypoints[k].x * ref.width,
                    ref.detection->keypoints[k].x * ref.width, 0.2) << what;
        EXPECT_NEAR(result->detection->keypoints[k].y * ref.height,
                    ref.detection->keypoints[k].y * ref.height, 0.2) << what;
      }
    }
    std::printf("%-24s %-5s detected=%d median %.4f px worst %.4f px\n", ref.image.c_str(),
                kModelNames[complexity], result->detected, e.median, e.worst);
    ++files;
  }
  EXPECT_EQ(files, 6);
}

const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

ReferenceFrame VideoReference(int complexity, int index) {
  char name[64];
  std::snprintf(name, sizeof(name), "/video/complexity_%d/frame_%05d.json", complexity, index);
  return ReadReference(ReferenceDir() + name);
}

// The video in tracking mode: the detector runs on frame 0 only, later regions come from the
// (smoothed) auxiliary landmarks, at MediaPipe's timestamps, on every 5th frame as the
// reference was made.
TEST_P(BlazePoseReference, VideoTrackingMatchesMediaPipe) {
  const int complexity = GetParam();
  auto regressor = MakeRegressor(static_cast<LandmarkModel>(complexity), /*tracking=*/true);
  ASSERT_NE(regressor, nullptr);
  FfmpegFrames frames(kVideo, 960, 540);
  cv::Mat frame;
  std::vector<double> medians;
  double worst = 0;
  int index = 0;
  for (; index <= 205 && frames.Read(&frame); ++index) {
    if (index % 5 != 0) continue;
    const ReferenceFrame ref = VideoReference(complexity, index);
    ASSERT_EQ(testing::RgbSha256(frame), ref.rgb_sha256) << "frame " << index;
    auto result = regressor->ProcessFrame(frame, ref.timestamp_ms * 1000);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    EXPECT_EQ(result->from_detector, index == 0) << index;
    const PixelErrors e = CompareFrame(*result, ref, "frame " + std::to_string(index));
    medians.push_back(e.median);
    worst = std::max(worst, e.worst);
  }
  ASSERT_EQ(medians.size(), 42u) << "could not decode the video with ffmpeg (scripts/setup.sh "
                                    "installs it)";
  std::sort(medians.begin(), medians.end());
  std::printf("video %-5s: per-frame median error: median %.4f px, worst %.4f px; worst landmark "
              "%.4f px\n", kModelNames[complexity], medians[21], medians.back(), worst);
}

// The brief's own path, frames decoded by OpenCV, does not reproduce the reference's pixels:
// OpenCV 4.6's VideoCapture converts YUV to BGR with BT.601 coefficients although the stream is
// tagged BT.709 (which the ffmpeg tool honours). Measured here: the frames differ by 0.15 grey
// levels on average, 9 at most, on 5 % of the values; the landmarks then differ from
// MediaPipe's by 0.41 px (median of the per-frame medians, lite; worst frame 0.96 px). This test
// pins that explanation: same tracking, same person, small colour difference.
TEST(BlazePoseReference, VideoFramesFromOpenCvDifferOnlyByTheColourMatrix) {
  auto regressor = MakeRegressor(LandmarkModel::kLite, /*tracking=*/true);
  ASSERT_NE(regressor, nullptr);
  cv::VideoCapture capture(kVideo);
  ASSERT_TRUE(capture.isOpened());
  FfmpegFrames exact(kVideo, 960, 540);
  cv::Mat frame, exact_frame;
  std::vector<double> medians;
  for (int index = 0; index <= 205 && capture.read(frame) && exact.Read(&exact_frame); ++index) {
    if (index % 5 != 0) continue;
    const ReferenceFrame ref = VideoReference(0, index);
    cv::Mat diff;
    cv::absdiff(frame, exact_frame, diff);
    double max_diff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    EXPECT_LT(cv::mean(diff)[0], 0.5) << index;
    EXPECT_LE(max_diff, 16) << index;
    auto result = regressor->ProcessFrame(frame, ref.timestamp_ms * 1000);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    ASSERT_EQ(result->detected, ref.detected) << index;
    EXPECT_EQ(result->from_detector, index == 0) << index;
    medians.push_back(LandmarkErrors(result->landmarks, ref.landmarks).median);
  }
  ASSERT_EQ(medians.size(), 42u);
  std::sort(medians.begin(), medians.end());
  std::printf("OpenCV-decoded video, lite: per-frame median error: median %.3f px, worst %.3f px\n",
              medians[21], medians.back());
  EXPECT_LT(medians[21], 2.0);
}

INSTANTIATE_TEST_SUITE_P(Models, BlazePoseReference, ::testing::Values(0, 1, 2),
                         [](const auto& info) { return std::string(kModelNames[info.param]); });

}  // namespace
}  // namespace vnect::blazepose
