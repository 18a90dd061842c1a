#include "vnect/regressor/location_map/location_map_regressor.h"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vnect/regressor/location_map/testing/blob_frames.h"

namespace vnect::location_map {
namespace {

using testing::FixturePath;

struct PlantedJoint {
  Eigen::Vector2d input_px;
  Eigen::Vector3d location_dm;
  double confidence;
};

std::array<PlantedJoint, kNumJoints> LoadPlanted() {
  std::ifstream in(FixturePath("planted_truth.json"));
  const nlohmann::json truth = nlohmann::json::parse(in);
  std::array<PlantedJoint, kNumJoints> planted;
  for (int j = 0; j < kNumJoints; ++j) {
    const nlohmann::json& t = truth["joints"][j];
    CHECK_EQ(t["joint"].get<std::string>(), kJointName[j]);
    planted[j].input_px = {t["input_px"][0].get<double>(), t["input_px"][1].get<double>()};
    planted[j].location_dm = {t["location"][0].get<double>(), t["location"][1].get<double>(),
                              t["location"][2].get<double>()};
    planted[j].confidence = t["confidence"].get<double>();
  }
  return planted;
}

LocationMapRegressorOptions SingleScale() {
  LocationMapRegressorOptions options;
  options.scales = {1.0};
  options.search_scales = {1.0};
  return options;
}

std::unique_ptr<PoseRegressor> Create(const std::string& description,
                                      const LocationMapRegressorOptions& options) {
  StatusOr<std::unique_ptr<PoseRegressor>> r =
      CreateLocationMapRegressor(FixturePath(description), options);
  CHECK(r.ok()) << r.status().ToString();
  return std::move(r).value();
}

// The full frame is the first region (search); a square frame is resized to 368, so an input
// pixel c maps to the frame point centre + (c − 184)·side/368. (The planted network's maps do not
// depend on its input, so only square frames, whose search input is 368×368, make sense here.)
Eigen::Vector2d FramePx(const Eigen::Vector2d& input_px, cv::Size frame) {
  const double side = std::max(frame.width, frame.height);
  return Eigen::Vector2d(0.5 * frame.width, 0.5 * frame.height) +
         (input_px - Eigen::Vector2d(184, 184)) * side / 368.0;
}

TEST(LocationMapRegressor, ReadsThePlantedJointsExactlyInEveryFormat) {
  const std::array<PlantedJoint, kNumJoints> planted = LoadPlanted();
  for (const cv::Size frame : {cv::Size(368, 368), cv::Size(736, 736), cv::Size(552, 552)}) {
    std::array<PersonEstimate, 2> estimates;
    int f = 0;
    for (const char* description : {"planted_caffe.json", "planted_onnx.json"}) {
      auto regressor = Create(description, SingleScale());
      const cv::Mat image(frame, CV_8UC3, cv::Scalar::all(90));
      StatusOr<std::vector<PersonEstimate>> people = regressor->Process(image, 0);
      ASSERT_TRUE(people.ok()) << people.status().ToString();
      ASSERT_EQ(people->size(), 1u);
      const PersonEstimate* e = &people->front();
      EXPECT_TRUE(e->from_detector);
      ASSERT_EQ(e->landmarks.size(), static_cast<size_t>(kNumJoints));
      for (int j = 0; j < kNumJoints; ++j) {
        EXPECT_EQ(e->landmarks[j].px, e->keypoints_2d[j].px);
        EXPECT_EQ(e->landmarks[j].visibility, e->keypoints_2d[j].confidence);
      }
      const double px_per_input_px = std::max(frame.width, frame.height) / 368.0;
      for (int j = 0; j < kNumJoints; ++j) {
        const Eigen::Vector2d expected = FramePx(planted[j].input_px, frame);
        // Paper-facing requirement: within 0.1 px after refinement on smooth peaks.
        EXPECT_LT((e->keypoints_2d[j].px - expected).norm(), 0.1 * px_per_input_px)
            << description << " " << kJointName[j] << " frame " << frame;
        EXPECT_LT((e->keypoints_2d[j].px - expected).norm(), 0.01 * px_per_input_px);
        EXPECT_NEAR(e->keypoints_2d[j].confidence, planted[j].confidence,
                    0.1 * planted[j].confidence);
        const Eigen::Vector3d expected_mm =
            100.0 * (planted[j].location_dm - planted[kPelvis].location_dm);
        EXPECT_LT((e->joints_3d_mm[j] - expected_mm).norm(), 0.05) << kJointName[j];
      }
      EXPECT_EQ(e->joints_3d_mm[kPelvis], Eigen::Vector3d::Zero());
      estimates[f++] = *e;
    }
    for (int j = 0; j < kNumJoints; ++j) {  // The formats agree.
      EXPECT_LT((estimates[0].keypoints_2d[j].px - estimates[1].keypoints_2d[j].px).norm(), 1e-4);
      EXPECT_LT((estimates[0].joints_3d_mm[j] - estimates[1].joints_3d_mm[j]).norm(), 1e-3);
    }
  }
}

// A static "person": blobs at a fixed layout, 260 px tall, in a 640×480 frame.
std::array<Eigen::Vector2d, kNumJoints> StandingLayout() {
  std::array<Eigen::Vector2d, kNumJoints> p;
  const double x = 300.3, y = 110.6;  // Head top.
  const std::array<std::pair<double, double>, kNumJoints> offsets = {{
      {0, 0},    {0, 55},   {-35, 62},  {-48, 110}, {-55, 155}, {35, 62},  {48, 110},
      {55, 155}, {-22, 140}, {-25, 200}, {-27, 255}, {22, 140}, {25, 200}, {27, 255},
      {0, 138},  {0, 100},  {0, 25},    {-60, 178}, {60, 178}, {-35, 272}, {35, 272}}};
  for (int j = 0; j < kNumJoints; ++j) p[j] = {x + offsets[j].first, y + offsets[j].second};
  return p;
}

cv::Mat StandingFrame() {
  std::array<double, kNumJoints> sigma;
  sigma.fill(14.0);
  return testing::RenderBlobs({640, 480}, StandingLayout(), sigma, testing::LoadColourCodes());
}

double WorstError(const PersonEstimate& e) {
  const auto truth = StandingLayout();
  double worst = 0;
  for (int j = 0; j < kNumJoints; ++j) worst = std::max(worst, (e.keypoints_2d[j].px - truth[j]).norm());
  return worst;
}

TEST(LocationMapRegressor, MultiScaleAveragingStaysInTheCropsCoordinates) {
  const cv::Mat frame = StandingFrame();
  LocationMapRegressorOptions multi;  // Defaults: scales 1.0 and 0.7.
  multi.tracker.search_frames = 1;
  LocationMapRegressorOptions single = multi;
  single.scales = {1.0};
  single.search_scales = {1.0};
  LocationMapRegressorOptions small = single;
  small.scales = {0.7};
  auto run = [&](const LocationMapRegressorOptions& options) {
    auto regressor = Create("colour_onnx.json", options);
    std::vector<PersonEstimate> last;
    for (int i = 0; i < 4; ++i) {  // One search frame, then tracked crops.
      StatusOr<std::vector<PersonEstimate>> e = regressor->Process(frame, i * 33333);
      CHECK(e.ok()) << e.status().ToString();
      last = *e;
    }
    CHECK_EQ(last.size(), 1u);
    EXPECT_FALSE(last.front().from_detector);
    return last.front();
  };
  const PersonEstimate m = run(multi), s = run(single), p = run(small);
  const double err_multi = WorstError(m), err_single = WorstError(s), err_small = WorstError(p);
  LOG(INFO) << "worst 2D error, px: scales {1, 0.7} " << err_multi << ", {1} " << err_single
            << ", {0.7} " << err_small;
  // Each scale alone finds the blobs; a wrong mapping of the 0.7 maps would put the average
  // tens of pixels off.
  EXPECT_LT(err_single, 3.0);
  EXPECT_LT(err_small, 3.0);
  EXPECT_LT(err_multi, 3.0);
}

TEST(LocationMapRegressor, EmptyFrameIsNotDetectedAndKeepsSearching) {
  auto regressor = Create("colour_onnx.json", SingleScale());
  const cv::Mat black(480, 640, CV_8UC3, cv::Scalar::all(0));
  for (int64_t t : {0, 1}) {
    StatusOr<std::vector<PersonEstimate>> e = regressor->Process(black, t);
    ASSERT_TRUE(e.ok());
    EXPECT_TRUE(e->empty()) << t;
  }
  // Still searching: the person who then appears is found by the full-image search.
  StatusOr<std::vector<PersonEstimate>> e = regressor->Process(StandingFrame(), 2);
  ASSERT_TRUE(e.ok());
  ASSERT_EQ(e->size(), 1u);
  EXPECT_TRUE(e->front().from_detector);
}

TEST(LocationMapRegressor, RejectsImagesThatAreNotBgr) {
  auto regressor = Create("colour_onnx.json", SingleScale());
  EXPECT_EQ(regressor->Process(cv::Mat(), 0).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(regressor->Process(cv::Mat(10, 10, CV_8UC1), 0).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(regressor->name(), "vnect:colour_onnx");
}

TEST(LocationMapRegressorOptions, RejectsBadScales) {
  LocationMapRegressorOptions options;
  options.scales = {};
  EXPECT_FALSE(options.Validate().ok());
  options.scales = {1.0, -0.7};
  EXPECT_FALSE(options.Validate().ok());
  EXPECT_FALSE(CreateLocationMapRegressor(FixturePath("colour_onnx.json"), options).ok());
}

}  // namespace
}  // namespace vnect::location_map
