// The colour test network written as a TFLite FlatBuffer (with the infer module's test builder)
// and run through the project's engine: same maps as ONNX and Caffe, same readout.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vnect/infer/test_model_builder.h"
#include "vnect/regressor/location_map/location_map_network.h"
#include "vnect/regressor/location_map/location_map_regressor.h"
#include "vnect/regressor/location_map/testing/blob_frames.h"

namespace vnect::location_map {
namespace {

using infer::testing::TestModel;
using infer::testing::TestOp;
using infer::testing::TestTensor;
using testing::FixturePath;

constexpr int kJ = kNumJoints;
constexpr int kConv2D = 3, kDepthwise = 4;  // TFLite builtin codes.
constexpr int kConvOptions = 1, kDepthwiseOptions = 2;

// Conv2DOptions / DepthwiseConv2DOptions fields (schema.fbs): padding (0 SAME, 1 VALID), strides,
// [depth multiplier,] fused activation (0 none, 1 RELU).
TestOp Conv(int input, int filter, int bias, int output, bool relu) {
  return {kConv2D, {input, filter, bias}, {output}, kConvOptions,
          {{0, 1, 1}, {1, 4, 1}, {2, 4, 1}, {3, 1, relu ? 1 : 0}}};
}
TestOp Depthwise(int input, int filter, int bias, int output, int stride, bool same) {
  return {kDepthwise, {input, filter, bias}, {output}, kDepthwiseOptions,
          {{0, 1, same ? 0 : 1}, {1, 4, stride}, {2, 4, stride}, {3, 4, 1}, {4, 1, 0}}};
}

// The colour network of make_test_networks.py: 1×1 conv (36, ReLU) → 1×1 conv (21, ReLU) → 8×8/8
// depthwise conv of 1/64 (the average pool; TFLite's AVERAGE_POOL_2D is not in the engine) → 3×3
// binomial depthwise blur → heatmaps; X, Y, Z = 1×1 convolutions of the heatmaps with zero weights.
// Built from the same colour codes and κ as make_test_networks.py's (colour_codes.json).
std::string WriteColourTflite() {
  std::ifstream in(FixturePath("colour_codes.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  const double kappa = j["kappa"].get<double>();
  const int levels = 6, hidden = 3 * levels * 2;
  std::vector<float> w1(hidden * 3, 0.f), b1(hidden, 0.f), w2(kJ * hidden, 0.f), b2(kJ, 1.f);
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < levels; ++l) {
      const int up = 2 * (k * levels + l), down = up + 1;
      w1[up * 3 + k] = 1.f;  // OHWI with H = W = 1.
      b1[up] = float(0.4 - l / 5.0);
      w1[down * 3 + k] = -1.f;
      b1[down] = float(l / 5.0 - 0.4);
    }
  }
  for (int o = 0; o < kJ; ++o) {
    for (int k = 0; k < 3; ++k) {
      const int l = int(std::lround(j["codes_bgr"][o][k].get<double>() * 5));
      w2[o * hidden + 2 * (k * levels + l)] = float(-kappa);
      w2[o * hidden + 2 * (k * levels + l) + 1] = float(-kappa);
    }
  }
  std::vector<float> pool(8 * 8 * kJ, 1.f / 64), blur(3 * 3 * kJ), zero(kJ * kJ, 0.f),
      no_bias(kJ, 0.f);
  const float binomial[3] = {1, 2, 1};
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      for (int c = 0; c < kJ; ++c) blur[(y * 3 + x) * kJ + c] = binomial[y] * binomial[x] / 16;
    }
  }
  TestModel m;
  auto constant = [&](const std::string& name, std::vector<int> shape, const std::vector<float>& v) {
    return m.AddTensor({name, std::move(shape), 0, m.AddBuffer(v)});
  };
  auto activation = [&](const std::string& name, std::vector<int> shape) {
    return m.AddTensor({name, std::move(shape)});
  };
  const int data = activation("data", {1, 368, 368, 3});
  const int h1 = activation("hidden", {1, 368, 368, hidden});
  const int score = activation("score", {1, 368, 368, kJ});
  const int pooled = activation("pooled", {1, 46, 46, kJ});
  const int heat = activation("heatmaps", {1, 46, 46, kJ});
  m.ops.push_back(Conv(data, constant("w1", {hidden, 1, 1, 3}, w1), constant("b1", {hidden}, b1), h1, true));
  m.ops.push_back(Conv(h1, constant("w2", {kJ, 1, 1, hidden}, w2), constant("b2", {kJ}, b2), score, true));
  m.ops.push_back(Depthwise(score, constant("pool", {1, 8, 8, kJ}, pool), constant("pool_b", {kJ}, no_bias), pooled, 8, false));
  m.ops.push_back(Depthwise(pooled, constant("blur", {1, 3, 3, kJ}, blur), constant("blur_b", {kJ}, no_bias), heat, 1, true));
  m.inputs = {data};
  m.outputs = {heat};
  for (const char* axis : {"x", "y", "z"}) {
    const int out = activation(axis, {1, 46, 46, kJ});
    m.ops.push_back(Conv(heat, constant(std::string(axis) + "_w", {kJ, 1, 1, kJ}, zero),
                         constant(std::string(axis) + "_b", {kJ}, no_bias), out, false));
    m.outputs.push_back(out);
  }
  const std::vector<uint8_t> bytes = m.Build();
  std::ofstream(FixturePath("colour.tflite"), std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  // The description: the ONNX one with the format and file swapped.
  std::ifstream desc_in(FixturePath("colour_onnx.json"));
  nlohmann::json desc = nlohmann::json::parse(desc_in);
  desc["format"] = "tflite";
  desc["weights"] = "colour.tflite";
  desc["name"] = "colour_tflite";
  std::ofstream(FixturePath("colour_tflite.json")) << desc.dump(2);
  return FixturePath("colour_tflite.json");
}

std::unique_ptr<LocationMapNetwork> Load(const std::string& path) {
  StatusOr<ModelDescription> d = LoadModelDescription(path);
  CHECK(d.ok()) << d.status().ToString();
  StatusOr<std::unique_ptr<LocationMapNetwork>> net = LoadLocationMapNetwork(*d);
  CHECK(net.ok()) << net.status().ToString();
  return std::move(net).value();
}

cv::Mat BlobInput() {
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

TEST(TfliteNetwork, ColourNetworkGivesTheSameMapsAsOnnx) {
  auto tflite = Load(WriteColourTflite());
  auto onnx = Load(FixturePath("colour_onnx.json"));
  EXPECT_FALSE(tflite->accepts_any_input_size());
  const cv::Mat input = BlobInput();
  LocationMaps a, b;
  ASSERT_TRUE(tflite->Run(input, &a).ok());
  ASSERT_TRUE(onnx->Run(input, &b).ok());
  ASSERT_EQ(a.planes.size(), b.planes.size());
  double worst = 0, peak = 0;
  for (size_t p = 0; p < a.planes.size(); ++p) {
    worst = std::max(worst, cv::norm(a.planes[p], b.planes[p], cv::NORM_INF));
    double m = 0;
    cv::minMaxLoc(b.planes[p], nullptr, &m);
    peak = std::max(peak, m);
  }
  LOG(INFO) << "TFLite vs ONNX: max |difference| " << worst << " (largest heatmap value " << peak << ")";
  EXPECT_GT(peak, 0.1);  // The maps are not all zero: there is something to agree on.
  EXPECT_LT(worst, 1e-4);
}

TEST(TfliteNetwork, RegressorReadsTheSameKeypointsAsOnnx) {
  WriteColourTflite();
  std::array<Eigen::Vector2d, kNumJoints> centres;
  std::array<double, kNumJoints> sigmas;
  for (int j = 0; j < kNumJoints; ++j) {
    centres[j] = {120.3 + 55.0 * (j % 7), 90.7 + 120.0 * (j / 7)};
    sigmas[j] = 14.0;
  }
  const cv::Mat frame = testing::RenderBlobs({640, 480}, centres, sigmas, testing::LoadColourCodes());
  const BoundingBox region{80, 40, 520, 440};
  std::array<RegionEstimate, 2> estimates;
  int i = 0;
  for (const char* name : {"colour_tflite.json", "colour_onnx.json"}) {
    StatusOr<ModelDescription> d = LoadModelDescription(FixturePath(name));
    ASSERT_TRUE(d.ok());
    StatusOr<std::unique_ptr<LocationMapNetwork>> net = LoadLocationMapNetwork(*d);
    ASSERT_TRUE(net.ok()) << net.status().ToString();
    StatusOr<std::unique_ptr<LocationMapRegressor>> r =
        LocationMapRegressor::Create(*d, std::move(net).value(), LocationMapRegressorOptions());
    ASSERT_TRUE(r.ok());
    StatusOr<RegionEstimate> e = (*r)->EstimateRegion(frame, region, {1.0, 0.7});
    ASSERT_TRUE(e.ok()) << e.status().ToString();
    estimates[i++] = *e;
  }
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_LT((estimates[0].keypoints_2d[j].px - estimates[1].keypoints_2d[j].px).norm(), 1e-3);
    EXPECT_LT((estimates[0].keypoints_2d[j].px - centres[j]).norm(), 1.5) << kJointName[j];
  }
}

TEST(TfliteNetwork, BadModelsAreNamed) {
  WriteColourTflite();
  std::ofstream(FixturePath("garbage.tflite")) << "not a flatbuffer at all";
  auto variant = [](const std::function<void(nlohmann::json&)>& edit) {
    std::ifstream in(FixturePath("colour_tflite.json"));
    nlohmann::json j = nlohmann::json::parse(in);
    edit(j);
    std::ofstream(FixturePath("tflite_variant.json")) << j.dump(2);
    StatusOr<ModelDescription> d = LoadModelDescription(FixturePath("tflite_variant.json"));
    CHECK(d.ok()) << d.status().ToString();
    return LoadLocationMapNetwork(*d).status();
  };
  EXPECT_EQ(variant([](nlohmann::json& j) { j["weights"] = "garbage.tflite"; }).code(),
            StatusCode::kDataLoss);
  const Status blob = variant([](nlohmann::json& j) { j["outputs"]["x"] = "nope"; });
  EXPECT_EQ(blob.code(), StatusCode::kNotFound);
  EXPECT_THAT(blob.message(), ::testing::HasSubstr("nope"));
  const Status size = variant([](nlohmann::json& j) { j["input"]["width"] = 256; });
  EXPECT_EQ(size.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(size.message(), ::testing::HasSubstr("1×368×368×3"));
  const Status channels = variant([](nlohmann::json& j) {
    j["outputs"] = {{"blob", "heatmaps"}};
  });
  EXPECT_THAT(channels.message(), ::testing::HasSubstr("expected 1×H×W×84"));
}

}  // namespace
}  // namespace vnect::location_map
