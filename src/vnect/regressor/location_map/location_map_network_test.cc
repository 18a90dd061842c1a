#include "vnect/regressor/location_map/location_map_network.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "vnect/regressor/location_map/testing/blob_frames.h"

namespace vnect::location_map {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::FixturePath;

std::unique_ptr<LocationMapNetwork> Load(const std::string& name, ModelDescription* d = nullptr) {
  StatusOr<ModelDescription> desc = LoadModelDescription(FixturePath(name));
  CHECK(desc.ok()) << desc.status().ToString();
  StatusOr<std::unique_ptr<LocationMapNetwork>> net = LoadLocationMapNetwork(*desc);
  CHECK(net.ok()) << net.status().ToString();
  if (d != nullptr) *d = *desc;
  return std::move(net).value();
}

double MaxAbsDifference(const LocationMaps& a, const LocationMaps& b) {
  double worst = 0;
  for (size_t p = 0; p < a.planes.size(); ++p) {
    worst = std::max(worst, cv::norm(a.planes[p], b.planes[p], cv::NORM_INF));
  }
  return worst;
}

// A normalised input (pixel/255 − 0.4) with blobs of all 21 colour codes.
cv::Mat ColourInput() {
  std::array<Eigen::Vector2d, kNumJoints> centres;
  std::array<double, kNumJoints> sigmas;
  for (int j = 0; j < kNumJoints; ++j) {
    centres[j] = {30.0 + 50.0 * (j % 7), 60.0 + 110.0 * (j / 7)};
    sigmas[j] = 9.0;
  }
  cv::Mat image = testing::RenderBlobs({368, 368}, centres, sigmas, testing::LoadColourCodes());
  cv::Mat input;
  image.convertTo(input, CV_32FC3, 1.0 / 255.0, -0.4);
  return input;
}

TEST(LocationMapNetwork, PlantedCaffeAndOnnxNetworksGiveThePlantedMaps) {
  ModelDescription d;
  auto caffe = Load("planted_caffe.json", &d);
  auto onnx = Load("planted_onnx.json");
  cv::Mat input(368, 368, CV_32FC3, cv::Scalar::all(0.3));
  LocationMaps from_caffe, from_onnx;
  ASSERT_TRUE(caffe->Run(input, &from_caffe).ok());
  ASSERT_TRUE(onnx->Run(input, &from_onnx).ok());
  EXPECT_EQ(from_caffe.num_joints, 21);
  EXPECT_EQ(from_caffe.width(), 46);
  EXPECT_EQ(from_caffe.height(), 46);
  EXPECT_LT(MaxAbsDifference(from_caffe, from_onnx), 1e-6);
  // The planted 3D of joint 0 sits at its planted cell (read at the nearest cell: close).
  std::ifstream in(FixturePath("planted_truth.json"));
  const nlohmann::json truth = nlohmann::json::parse(in);
  const int u = int(std::round(truth["joints"][0]["cell"][0].get<double>()));
  const int v = int(std::round(truth["joints"][0]["cell"][1].get<double>()));
  EXPECT_NEAR(from_caffe.x(0).at<float>(v, u), truth["joints"][0]["location"][0].get<double>(), 0.3);
}

TEST(LocationMapNetwork, ColourNetworkAgreesAcrossFormatsOnARealInput) {
  auto caffe = Load("colour_caffe.json");
  auto onnx = Load("colour_onnx.json");
  const cv::Mat input = ColourInput();
  LocationMaps from_caffe, from_onnx;
  ASSERT_TRUE(caffe->Run(input, &from_caffe).ok());
  ASSERT_TRUE(onnx->Run(input, &from_onnx).ok());
  EXPECT_LT(MaxAbsDifference(from_caffe, from_onnx), 1e-5);
  // Heatmap j peaks at blob j: (30 + 50·(j%7), 60 + 110·(j/7)) px → cell (px/8 − 0.5).
  for (int j = 0; j < kNumJoints; ++j) {
    cv::Point at;
    cv::minMaxLoc(from_onnx.heatmap(j), nullptr, nullptr, nullptr, &at);
    EXPECT_NEAR(at.x, (30.0 + 50.0 * (j % 7)) / 8 - 0.5, 1.0) << j;
    EXPECT_NEAR(at.y, (60.0 + 110.0 * (j / 7)) / 8 - 0.5, 1.0) << j;
  }
}

// Writes a variant of a fixture description beside it.
std::string Variant(const std::string& base, const std::string& name,
                    const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in(FixturePath(base));
  nlohmann::json j = nlohmann::json::parse(in);
  edit(j);
  const std::string path = FixturePath(name);
  std::ofstream(path) << j.dump(2);
  return path;
}

Status LoadStatus(const std::string& path) {
  StatusOr<ModelDescription> d = LoadModelDescription(path);
  if (!d.ok()) return d.status();
  return LoadLocationMapNetwork(*d).status();
}

TEST(LocationMapNetwork, MissingBlobIsNamedWithTheOutputsThereAre) {
  for (const char* base : {"planted_caffe.json", "planted_onnx.json"}) {
    const Status s = LoadStatus(Variant(base, "bad_blob.json", [](nlohmann::json& j) {
      j["outputs"] = {{"blob", "res5c_branch2d"}};
    }));
    EXPECT_EQ(s.code(), StatusCode::kNotFound) << base;
    EXPECT_THAT(s.message(), HasSubstr("'res5c_branch2d'"));
    EXPECT_THAT(s.message(), HasSubstr("res5c_branch2c"));  // What the network does have.
  }
}

TEST(LocationMapNetwork, WrongChannelCountSaysWhatWasFound) {
  // 20 joints described: 80 channels expected, the network gives 84.
  const Status s = LoadStatus(Variant("planted_onnx.json", "bad_channels.json", [](nlohmann::json& j) {
    j["joints"].erase(j["joints"].end() - 1);
  }));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("1×84×46×46"));
  EXPECT_THAT(s.message(), HasSubstr("expected 1×80×H×W"));
  // Separate blobs of J channels each, pointed at the 84-channel blob.
  const Status separate = LoadStatus(Variant("planted_onnx.json", "bad_separate.json", [](nlohmann::json& j) {
    j["outputs"] = {{"heatmaps", "res5c_branch2c"}, {"x", "res5c_branch2c"},
                    {"y", "res5c_branch2c"}, {"z", "res5c_branch2c"}};
  }));
  EXPECT_THAT(separate.message(), HasSubstr("expected 1×21×H×W"));
}

TEST(LocationMapNetwork, WrongStrideIsReported) {
  const Status s = LoadStatus(Variant("planted_caffe.json", "bad_stride.json", [](nlohmann::json& j) {
    j["stride"] = 4;
  }));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("'stride'"));
  EXPECT_THAT(s.message(), HasSubstr("46×46"));
}

TEST(LocationMapNetwork, WeightsThatDoNotMatchThePrototxtAreAnError) {
  const Status s = LoadStatus(FixturePath("mismatched.json"));
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_THAT(s.message(), HasSubstr("do not fit"));
  EXPECT_THAT(s.message(), HasSubstr("mismatched"));
  LOG(INFO) << "mismatched weights: " << s.ToString();
}

TEST(LocationMapNetwork, CorruptFilesAreDataLoss) {
  const std::string garbage = FixturePath("garbage.onnx");
  std::ofstream(garbage) << "this is not a protobuf";
  const Status onnx = LoadStatus(Variant("planted_onnx.json", "garbage_onnx.json", [](nlohmann::json& j) {
    j["weights"] = "garbage.onnx";
  }));
  EXPECT_EQ(onnx.code(), StatusCode::kDataLoss);
  EXPECT_THAT(onnx.message(), HasSubstr("garbage.onnx"));
  const Status caffe = LoadStatus(Variant("planted_caffe.json", "garbage_caffe.json", [](nlohmann::json& j) {
    j["weights"] = "garbage.onnx";
  }));
  EXPECT_EQ(caffe.code(), StatusCode::kDataLoss);
}

}  // namespace
}  // namespace vnect::location_map
