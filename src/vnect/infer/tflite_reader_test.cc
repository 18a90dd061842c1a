#include "vnect/infer/tflite_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "vnect/infer/executor.h"
#include "vnect/infer/interpreter.h"
#include "vnect/infer/test_model_builder.h"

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
  // Every weight is fp16 behind a DEQUANTIZE (docs/inference.md), so those ops are all folded away.
  EXPECT_GT(model->op_counts["DEQUANTIZE"], 0);
  EXPECT_GT(model->op_counts["CONV_2D"], 0);
  EXPECT_GT(model->parameter_count, 1000000);
}

TEST(ReadTfliteModel, DensifiesTheDetectorsSparseWeights) {
  auto model = ReadTfliteModel(kModelDir + "/pose_detection.tflite");
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  EXPECT_EQ(model->op_counts["DENSIFY"], 38);  // docs/inference.md: 38 DENSIFY ops.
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
  for (int trial = 0; trial < 20; ++trial) {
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

using testing::EveryOpModel;
using testing::TestModel;

// Parses `model` and expects `code` with `fragment` in the message.
void ExpectRejected(const TestModel& model, StatusCode code, const std::string& fragment) {
  const std::vector<uint8_t> bytes = model.Build();
  auto parsed = ParseTfliteModel(bytes);
  ASSERT_FALSE(parsed.ok()) << "expected an error mentioning '" << fragment << "'";
  EXPECT_EQ(parsed.status().code(), code) << parsed.status().ToString();
  EXPECT_NE(parsed.status().message().find(fragment), std::string::npos)
      << parsed.status().ToString();
}

int TensorNamed(const TestModel& model, const std::string& name) {
  for (size_t t = 0; t < model.tensors.size(); ++t) {
    if (model.tensors[t].name == name) return static_cast<int>(t);
  }
  ADD_FAILURE() << "no tensor " << name;
  return 0;
}

TEST(ParseTfliteModel, EveryOpModelDecodesWeightsAndRunsAlikeOnBothBackends) {
  const std::vector<uint8_t> bytes = EveryOpModel().Build();
  auto model = ParseTfliteModel(bytes);
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  const Graph& graph = model->graph;
  EXPECT_EQ(graph.ops.size(), 10u);  // 12 ops less the folded DEQUANTIZE and DENSIFY.
  EXPECT_EQ(model->op_counts["DENSIFY"], 1);
  const TestModel spec = EveryOpModel();
  // fp16 0xB400 = -0.25, 0xB000 = -0.125 (weights k = i % 5 - 2 scaled by 1/8).
  const Tensor& conv_w = graph.tensors[TensorNamed(spec, "conv_w")];
  ASSERT_TRUE(conv_w.is_constant);
  EXPECT_EQ(conv_w.data[0], -0.25f);
  EXPECT_EQ(conv_w.data[1], -0.125f);
  EXPECT_EQ(conv_w.data[2], 0.0f);
  EXPECT_EQ(conv_w.data[4], 0.25f);
  // CSR row 0 keeps channels 0 and 2 with values 0.25 * (0 - 3) and 0.25 * (1 - 3).
  const Tensor& dw_w = graph.tensors[TensorNamed(spec, "dw_w")];
  ASSERT_TRUE(dw_w.is_constant);
  EXPECT_EQ(dw_w.data[0], -0.75f);
  EXPECT_EQ(dw_w.data[1], 0.0f);
  EXPECT_EQ(dw_w.data[2], -0.5f);
  EXPECT_EQ(dw_w.data[3], 0.0f);
  // Row 1 keeps channels 1 and 3.
  EXPECT_EQ(dw_w.data[4], 0.0f);
  EXPECT_NE(dw_w.data[5], 0.0f);

  std::unique_ptr<Executor> reference = CreateReferenceExecutor(graph);
  auto xnnpack = CreateXnnpackExecutor(graph, 1);
  ASSERT_TRUE(xnnpack.ok()) << xnnpack.status().ToString();
  for (int i = 0; i < 32; ++i) {
    reference->buffer(graph.inputs[0])[i] = 0.1f * static_cast<float>(i % 9) - 0.3f;
    (*xnnpack)->buffer(graph.inputs[0])[i] = 0.1f * static_cast<float>(i % 9) - 0.3f;
  }
  ASSERT_TRUE(reference->Invoke().ok());
  ASSERT_TRUE((*xnnpack)->Invoke().ok());
  for (int t : graph.outputs) {
    for (size_t i = 0; i < graph.tensors[t].num_elements(); ++i) {
      EXPECT_NEAR(reference->buffer(t)[i], (*xnnpack)->buffer(t)[i], 1e-5f)
          << graph.tensors[t].name;
    }
  }
}

// The ops MediaPipe's hand models add: PRELU → STRIDED_SLICE → MEAN → FULLY_CONNECTED.
TestModel HandOpsModel() {
  TestModel m;
  const int x = m.AddTensor({"input", {1, 4, 4, 2}});
  const int alpha =
      m.AddTensor({"alpha", {1, 1, 2}, 0, m.AddBuffer(std::vector<float>{0.25f, -0.5f})});
  const int prelu = m.AddTensor({"prelu", {1, 4, 4, 2}});
  auto ints = [&](const char* name, std::vector<int32_t> values) {
    return m.AddTensor({name, {static_cast<int>(values.size())}, 2, m.AddBuffer(values)});
  };
  const int begin = ints("begin", {0, 1, 0, 0});
  const int end = ints("end", {1, 4, 4, 1});
  const int strides = ints("strides", {1, 2, 1, 1});
  const int sliced = m.AddTensor({"sliced", {1, 2, 4, 1}});
  const int axes = ints("axes", {1, 2});
  const int mean = m.AddTensor({"mean", {1, 1}});
  const int w = m.AddTensor({"fc_w", {3, 1}, 0, m.AddBuffer(std::vector<float>{1.0f, -2.0f, 3.0f})});
  const int b = m.AddTensor({"fc_b", {3}, 0, m.AddBuffer(std::vector<float>{0.5f, 0.0f, -0.5f})});
  const int out = m.AddTensor({"output", {1, 3}});
  m.inputs = {x};
  m.outputs = {out};
  m.ops = {
      {54, {x, alpha}, {prelu}, 0, {}},                            // PRELU
      {45, {prelu, begin, end, strides}, {sliced}, 32, {{0, 4, 0}}},  // STRIDED_SLICE
      {40, {sliced, axes}, {mean}, 27, {{0, 1, 0}}},               // MEAN, keep_dims false
      {9, {mean, w, b}, {out}, 8, {{0, 1, 0}}},                    // FULLY_CONNECTED
  };
  return m;
}

TEST(ParseTfliteModel, HandModelOpsComputeAsSpecifiedOnBothBackends) {
  const std::vector<uint8_t> bytes = HandOpsModel().Build();
  auto model = ParseTfliteModel(bytes);
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  const Graph& graph = model->graph;
  ASSERT_EQ(graph.ops.size(), 4u);
  EXPECT_EQ(graph.ops[1].slice_begin, (std::vector<int>{0, 1, 0, 0}));
  EXPECT_EQ(graph.ops[1].slice_stride, (std::vector<int>{1, 2, 1, 1}));
  std::unique_ptr<Executor> reference = CreateReferenceExecutor(graph);
  auto xnnpack = CreateXnnpackExecutor(graph, 1);
  ASSERT_TRUE(xnnpack.ok()) << xnnpack.status().ToString();
  // Input value of (row, column, channel) = row − 2 for channel 0: rows 1 and 3 are sliced,
  // giving −1 (PReLU 0.25 → −0.25) and +1; their mean is 0.375.
  for (int i = 0; i < 32; ++i) {
    const float v = static_cast<float>(i / 8) - 2.0f;
    reference->buffer(graph.inputs[0])[i] = v;
    (*xnnpack)->buffer(graph.inputs[0])[i] = v;
  }
  ASSERT_TRUE(reference->Invoke().ok());
  ASSERT_TRUE((*xnnpack)->Invoke().ok());
  const int out = graph.outputs[0];
  const float expected[3] = {0.375f + 0.5f, -0.75f, 1.125f - 0.5f};
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(reference->buffer(out)[i], expected[i]) << i;
    EXPECT_NEAR((*xnnpack)->buffer(out)[i], expected[i], 1e-6f) << i;
  }
}

TEST(ParseTfliteModel, RefusesHandOpVariantsItDoesNotRun) {
  TestModel m = HandOpsModel();
  m.ops[1].options = {{4, 4, 1}};  // shrink_axis_mask
  ExpectRejected(m, StatusCode::kUnimplemented, "shrink-axis");
  m = HandOpsModel();
  m.tensors[TensorNamed(m, "sliced")].shape = {1, 3, 4, 1};
  ExpectRejected(m, StatusCode::kDataLoss, "differs from the slice's [1,2,4,1]");
  m = HandOpsModel();
  m.buffers[m.tensors[TensorNamed(m, "axes")].buffer] = m.buffers[m.AddBuffer(std::vector<int32_t>{3, 3})];
  ExpectRejected(m, StatusCode::kUnimplemented, "spatial dimensions");
  m = HandOpsModel();
  m.tensors[TensorNamed(m, "fc_w")].shape = {1, 3};
  m.buffers[m.tensors[TensorNamed(m, "fc_w")].buffer] =
      m.buffers[m.AddBuffer(std::vector<float>{1.0f, 2.0f, 3.0f})];
  ExpectRejected(m, StatusCode::kDataLoss, "FULLY_CONNECTED");
  m = HandOpsModel();
  m.tensors[TensorNamed(m, "alpha")].shape = {2, 1, 1};
  ExpectRejected(m, StatusCode::kDataLoss, "not one value per channel");
}

TEST(ParseTfliteModel, EveryTruncationOfASmallModelIsDataLoss) {
  const std::vector<uint8_t> bytes = EveryOpModel().Build();
  for (size_t length = 0; length < bytes.size(); ++length) {
    auto model = ParseTfliteModel(std::span<const uint8_t>(bytes.data(), length));
    ASSERT_FALSE(model.ok()) << "truncated to " << length << " of " << bytes.size() << " bytes";
  }
}

TEST(ParseTfliteModel, EverySingleBitFlipGivesAValidGraphOrAStatus) {
  const std::vector<uint8_t> original = EveryOpModel().Build();
  std::vector<uint8_t> bytes = original;
  int rejected = 0;
  for (size_t at = 0; at < bytes.size(); ++at) {
    for (int bit = 0; bit < 8; ++bit) {
      bytes[at] ^= static_cast<uint8_t>(1u << bit);
      auto model = ParseTfliteModel(bytes);
      if (model.ok()) {
        EXPECT_TRUE(ValidateGraph(model->graph).ok());
      } else {
        ++rejected;
        EXPECT_FALSE(model.status().message().empty());
      }
      bytes[at] = original[at];
    }
  }
  EXPECT_GT(rejected, static_cast<int>(original.size()));
}

TEST(ParseTfliteModel, TensorIndexOutOfRange) {
  TestModel m = EveryOpModel();
  m.ops[1].inputs[0] = 99;
  ExpectRejected(m, StatusCode::kDataLoss, "tensor index 99 is out of range");
  m = EveryOpModel();
  m.outputs.push_back(-3);
  ExpectRejected(m, StatusCode::kDataLoss, "tensor index -3 is out of range");
}

TEST(ParseTfliteModel, BufferIndexOutOfRange) {
  TestModel m = EveryOpModel();
  m.tensors[TensorNamed(m, "conv_b")].buffer = 50;
  ExpectRejected(m, StatusCode::kDataLoss, "buffer index 50 out of range");
}

TEST(ParseTfliteModel, BufferSizeNotMatchingShape) {
  TestModel m = EveryOpModel();
  m.buffers[m.tensors[TensorNamed(m, "conv_b")].buffer].resize(12);  // 3 floats for shape [4].
  ExpectRejected(m, StatusCode::kDataLoss, "buffer holds 12 bytes");
}

TEST(ParseTfliteModel, UnknownOpIsUnimplemented) {
  TestModel m = EveryOpModel();
  m.ops[11].builtin_code = 18;  // MUL
  ExpectRejected(m, StatusCode::kUnimplemented, "builtin op 18");
}

TEST(ParseTfliteModel, OptionsOfTheWrongType) {
  TestModel m = EveryOpModel();
  m.ops[1].options_type = 2;  // Depthwise options on a CONV_2D.
  ExpectRejected(m, StatusCode::kDataLoss, "options of type 2");
}

TEST(ParseTfliteModel, ZeroStride) {
  TestModel m = EveryOpModel();
  m.ops[1].options[1].value = 0;  // stride_w
  ExpectRejected(m, StatusCode::kDataLoss, "stride_w = 0");
}

TEST(ParseTfliteModel, SparseIndexOutOfRange) {
  TestModel m = EveryOpModel();
  m.tensors[TensorNamed(m, "dw_w_sparse")].indices[3] = 9;
  ExpectRejected(m, StatusCode::kDataLoss, "sparse index 9");
}

TEST(ParseTfliteModel, SparseSegmentsDecreasing) {
  TestModel m = EveryOpModel();
  m.tensors[TensorNamed(m, "dw_w_sparse")].segments[4] = 1;
  ExpectRejected(m, StatusCode::kDataLoss, "segments of level 3 decrease");
}

TEST(ParseTfliteModel, ImplausibleShapes) {
  TestModel m = EveryOpModel();
  m.tensors[TensorNamed(m, "input")].shape = {1, 0, 4, 2};
  ExpectRejected(m, StatusCode::kDataLoss, "below 1");
  m = EveryOpModel();
  m.tensors[TensorNamed(m, "output")].shape = {1 << 20, 1 << 20};
  ExpectRejected(m, StatusCode::kDataLoss, "implausibly large");
}

TEST(ParseTfliteModel, SparseWeightsThatDecodeToGigabytesAreRefused) {
  // CSR tensors of 2^26 elements each with no stored values: 256 KiB in the file, 256 MiB of
  // floats once dense. Five of them pass the per-tensor cap but not the whole-graph one, and are
  // refused before any is decoded.
  TestModel m = EveryOpModel();
  for (int i = 0; i < 5; ++i) {
    testing::TestTensor huge{"huge" + std::to_string(i), {64, 1024, 1024}};
    huge.sparse = true;
    huge.traversal_order = {0, 1, 2};
    huge.dense_sizes = {64, 1024, 1024};
    huge.segments.assign(64 * 1024 + 1, 0);
    const int in = m.AddTensor(huge);
    const int out = m.AddTensor({"dense" + std::to_string(i), {64, 1024, 1024}});
    m.ops.insert(m.ops.begin(), {124, {in}, {out}, 0, {}});
  }
  ExpectRejected(m, StatusCode::kDataLoss, "(DENSIFY): the weights decode to more");
}

TEST(ParseTfliteModel, OutputShapeContradictingTheOp) {
  TestModel m = EveryOpModel();
  m.tensors[TensorNamed(m, "pooled")].shape = {1, 3, 3, 4};
  ExpectRejected(m, StatusCode::kDataLoss, "MAX_POOL_2D");
}

TEST(ParseTfliteModel, OtherSchemaVersionIsUnimplemented) {
  TestModel m = EveryOpModel();
  m.version = 2;
  ExpectRejected(m, StatusCode::kUnimplemented, "schema version 2");
}

}  // namespace
}  // namespace vnect::infer
