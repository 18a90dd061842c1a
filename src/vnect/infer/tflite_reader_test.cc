#include "vnect/infer/tflite_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "vnect/infer/interpreter.h"

namespace vnect::infer {
namespace {

const std::string kModelDir = VNECT_MODEL_DIR;

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  EXPECT_TRUE(file) << "cannot open " << path;
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(file)),
                              std::istreambuf_iterator<char>());
}

TEST(ReadTfliteModel, MissingFileSaysHowToFetchModels) {
  auto model = Interpreter::Create("/nonexistent/pose_landmark_lite.tflite", {});
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.status().code(), StatusCode::kNotFound);
  EXPECT_NE(model.status().message().find("bash scripts/fetch_models.sh"), std::string::npos)
      << model.status().message();
}

TEST(ReadTfliteModel, ReadsLiteLandmarkModel) {
  auto model = ReadTfliteModel(kModelDir + "/pose_landmark_lite.tflite");
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  ASSERT_EQ(model->graph.inputs.size(), 1u);
  EXPECT_EQ(model->graph.tensors[model->graph.inputs[0]].shape, (std::vector<int>{1, 256, 256, 3}));
  ASSERT_EQ(model->graph.outputs.size(), 5u);
  EXPECT_EQ(model->graph.tensors[model->graph.outputs[0]].name, "Identity");
  EXPECT_EQ(model->graph.tensors[model->graph.outputs[3]].shape, (std::vector<int>{1, 64, 64, 39}));
  // Every weight is fp16 behind a DEQUANTIZE (DESIGN.md), so those ops are all folded away.
  EXPECT_GT(model->op_counts["DEQUANTIZE"], 0);
  EXPECT_GT(model->op_counts["CONV_2D"], 0);
  EXPECT_GT(model->parameter_count, 1000000);
}

TEST(ReadTfliteModel, DensifiesTheDetectorsSparseWeights) {
  auto model = ReadTfliteModel(kModelDir + "/pose_detection.tflite");
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  EXPECT_EQ(model->op_counts["DENSIFY"], 38);  // DESIGN.md: 38 DENSIFY ops.
}

TEST(ParseTfliteModel, RejectsTinyAndForeignBuffers) {
  for (size_t size : {0, 1, 7, 8, 16, 64}) {
    std::vector<uint8_t> bytes(size, 0);
    auto model = ParseTfliteModel(bytes);
    EXPECT_FALSE(model.ok()) << size;
  }
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13};
  auto model = ParseTfliteModel(png);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.status().code(), StatusCode::kDataLoss);
}

TEST(ParseTfliteModel, TruncatedFileIsDataLoss) {
  const std::vector<uint8_t> bytes = ReadBytes(kModelDir + "/pose_landmark_lite.tflite");
  for (size_t length : {size_t{12}, size_t{100}, size_t{4096}, bytes.size() / 3, bytes.size() / 2,
                        bytes.size() - 4096, bytes.size() - 1}) {
    auto model = ParseTfliteModel(std::span<const uint8_t>(bytes.data(), length));
    ASSERT_FALSE(model.ok()) << "truncated to " << length << " bytes";
    EXPECT_EQ(model.status().code(), StatusCode::kDataLoss) << model.status().ToString();
    EXPECT_FALSE(model.status().message().empty());
  }
}

TEST(ParseTfliteModel, FlippedBytesGiveAStatusNotACrash) {
  // The detector has every structure the reader knows (fp16, CSR sparsity, all op options).
  // Flipping bytes must give either a model that validates or an error; run under ASan (the
  // fuzzer build) this is also a check for out-of-bounds reads.
  const std::vector<uint8_t> original = ReadBytes(kModelDir + "/pose_detection.tflite");
  std::mt19937 rng(7);
  // FlatBuffers are written back to front: the tables sit in the first and last few KB, the weight
  // bytes in between, so most flips go where the structure is.
  std::uniform_int_distribution<size_t> head(0, 64 * 1024);
  std::uniform_int_distribution<size_t> anywhere(0, original.size() - 1);
  int rejected = 0;
  std::vector<uint8_t> bytes;
  for (int trial = 0; trial < 60; ++trial) {
    bytes = original;
    for (int flip = 0; flip < 4; ++flip) {
      const size_t at = flip == 0 ? anywhere(rng) : head(rng) % bytes.size();
      bytes[at] ^= static_cast<uint8_t>(1u << (rng() % 8));
    }
    auto model = ParseTfliteModel(bytes);
    if (!model.ok()) {
      ++rejected;
      EXPECT_FALSE(model.status().message().empty());
    } else {
      EXPECT_TRUE(ValidateGraph(model->graph).ok());
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(Interpreter, WrongSizedInputIsInvalidArgument) {
  auto interpreter = Interpreter::Create(kModelDir + "/pose_landmark_lite.tflite", {});
  ASSERT_TRUE(interpreter.ok()) << interpreter.status().ToString();
  std::vector<float> too_small(256 * 256);
  const Status status = (*interpreter)->SetInput(0, too_small);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("[1,256,256,3]"), std::string::npos) << status.message();
  std::vector<float> right(256 * 256 * 3, 0.5f);
  EXPECT_TRUE((*interpreter)->SetInput(0, right).ok());
  EXPECT_EQ((*interpreter)->SetInput(1, right).code(), StatusCode::kInvalidArgument);
}

TEST(Interpreter, FindOutputListsTheNamesThereAre) {
  auto interpreter = Interpreter::Create(kModelDir + "/pose_detection.tflite", {});
  ASSERT_TRUE(interpreter.ok()) << interpreter.status().ToString();
  EXPECT_EQ(*(*interpreter)->FindOutput("Identity_1"), 1);
  auto missing = (*interpreter)->FindOutput("Identity_4");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("'Identity', 'Identity_1'"), std::string::npos)
      << missing.status().message();
}

TEST(InterpreterOptions, RejectsZeroThreads) {
  InterpreterOptions options;
  options.num_threads = 0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(Interpreter::Create(kModelDir + "/pose_detection.tflite", options).ok());
}

}  // namespace
}  // namespace vnect::infer
