#include "vnect/infer/executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace vnect::infer {
namespace {

// Builds one-op (or few-op) graphs with random inputs and weights, runs them on both backends and
// compares. The reference ops are plain loops; XNNPACK must agree within float32 rounding.
class GraphBuilder {
 public:
  int Input(std::vector<int> shape) {
    const int t = AddTensor(std::move(shape));
    graph_.inputs.push_back(t);
    return t;
  }
  int Constant(std::vector<int> shape) {
    const int t = AddTensor(std::move(shape));
    Tensor& tensor = graph_.tensors[t];
    tensor.is_constant = true;
    tensor.data.resize(tensor.num_elements());
    for (float& v : tensor.data) v = uniform_(rng_);
    return t;
  }
  int Intermediate(std::vector<int> shape) { return AddTensor(std::move(shape)); }
  void Output(int t) { graph_.outputs.push_back(t); }
  Op& AddOp(OpType type, std::vector<int> inputs, int output) {
    Op& op = graph_.ops.emplace_back();
    op.type = type;
    op.inputs = std::move(inputs);
    op.outputs = {output};
    return op;
  }
  Graph& graph() { return graph_; }
  std::mt19937& rng() { return rng_; }

 private:
  int AddTensor(std::vector<int> shape) {
    Tensor& tensor = graph_.tensors.emplace_back();
    tensor.name = "t" + std::to_string(graph_.tensors.size() - 1);
    tensor.shape = std::move(shape);
    return static_cast<int>(graph_.tensors.size() - 1);
  }

  Graph graph_;
  std::mt19937 rng_{42};
  std::uniform_real_distribution<float> uniform_{-1.0f, 1.0f};
};

// Runs `graph` on both backends with the same random inputs; returns the worst absolute
// difference over all outputs.
float WorstDifference(GraphBuilder& builder, int num_threads = 1) {
  const Graph& graph = builder.graph();
  const Status valid = ValidateGraph(graph);
  EXPECT_TRUE(valid.ok()) << valid.ToString();
  if (!valid.ok()) return INFINITY;
  std::unique_ptr<Executor> reference = CreateReferenceExecutor(graph);
  auto xnnpack = CreateXnnpackExecutor(graph, num_threads);
  EXPECT_TRUE(xnnpack.ok()) << xnnpack.status().ToString();
  if (!xnnpack.ok()) return INFINITY;
  std::uniform_real_distribution<float> uniform(-2.0f, 2.0f);
  for (int t : graph.inputs) {
    for (size_t i = 0; i < graph.tensors[t].num_elements(); ++i) {
      const float v = uniform(builder.rng());
      reference->buffer(t)[i] = v;
      (*xnnpack)->buffer(t)[i] = v;
    }
  }
  EXPECT_TRUE(reference->Invoke().ok());
  EXPECT_TRUE((*xnnpack)->Invoke().ok());
  float worst = 0.0f;
  for (int t : graph.outputs) {
    for (size_t i = 0; i < graph.tensors[t].num_elements(); ++i) {
      const float diff = std::abs(reference->buffer(t)[i] - (*xnnpack)->buffer(t)[i]);
      if (!(diff <= worst)) worst = diff;
    }
  }
  return worst;
}

// Accumulating ops (conv, add) differ by float32 summation order only; data movement ops are exact.
constexpr float kAccumulateTolerance = 1e-4f;
constexpr float kExactTolerance = 0.0f;

struct ConvCase {
  std::string name;
  int height, width, in_channels, out_channels, kernel, stride, dilation;
  Padding padding;
  Activation activation;
  bool bias;
};

class ConvTest : public testing::TestWithParam<ConvCase> {};

TEST_P(ConvTest, XnnpackMatchesReference) {
  const ConvCase& c = GetParam();
  GraphBuilder b;
  const int x = b.Input({1, c.height, c.width, c.in_channels});
  const int w = b.Constant({c.out_channels, c.kernel, c.kernel, c.in_channels});
  std::vector<int> inputs = {x, w};
  if (c.bias) inputs.push_back(b.Constant({c.out_channels}));
  const PaddedDim h = ComputePadding(c.padding, c.height, c.kernel, c.stride, c.dilation);
  const PaddedDim wd = ComputePadding(c.padding, c.width, c.kernel, c.stride, c.dilation);
  const int y = b.Intermediate({1, h.output, wd.output, c.out_channels});
  Op& op = b.AddOp(OpType::kConv2D, inputs, y);
  op.padding = c.padding;
  op.stride_h = op.stride_w = c.stride;
  op.dilation_h = op.dilation_w = c.dilation;
  op.activation = c.activation;
  b.Output(y);
  EXPECT_LE(WorstDifference(b), kAccumulateTolerance);
}

TEST_P(ConvTest, DepthwiseXnnpackMatchesReference) {
  const ConvCase& c = GetParam();
  GraphBuilder b;
  const int multiplier = c.out_channels % c.in_channels == 0 ? c.out_channels / c.in_channels : 1;
  const int channels = c.in_channels * multiplier;
  const int x = b.Input({1, c.height, c.width, c.in_channels});
  const int w = b.Constant({1, c.kernel, c.kernel, channels});
  std::vector<int> inputs = {x, w};
  if (c.bias) inputs.push_back(b.Constant({channels}));
  const PaddedDim h = ComputePadding(c.padding, c.height, c.kernel, c.stride, c.dilation);
  const PaddedDim wd = ComputePadding(c.padding, c.width, c.kernel, c.stride, c.dilation);
  const int y = b.Intermediate({1, h.output, wd.output, channels});
  Op& op = b.AddOp(OpType::kDepthwiseConv2D, inputs, y);
  op.padding = c.padding;
  op.stride_h = op.stride_w = c.stride;
  op.dilation_h = op.dilation_w = c.dilation;
  op.depth_multiplier = multiplier;
  op.activation = c.activation;
  b.Output(y);
  EXPECT_LE(WorstDifference(b), kAccumulateTolerance);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, ConvTest,
    testing::Values(
        // 8 rows, kernel 3, stride 2: SAME pads 0 before and 1 after (uneven).
        ConvCase{"same_uneven_stride2", 8, 8, 3, 16, 3, 2, 1, Padding::kSame, Activation::kNone,
                 true},
        // 7x9, kernel 5, stride 2: pads 2/2 and 2/2; odd sizes.
        ConvCase{"same_odd_kernel5", 7, 9, 8, 8, 5, 2, 1, Padding::kSame, Activation::kRelu6, true},
        ConvCase{"same_stride1", 12, 10, 16, 32, 3, 1, 1, Padding::kSame, Activation::kRelu, true},
        ConvCase{"valid_stride2", 9, 11, 4, 8, 3, 2, 1, Padding::kValid, Activation::kNone, true},
        ConvCase{"dilation2", 13, 13, 8, 8, 3, 1, 2, Padding::kSame, Activation::kReluN1To1, true},
        ConvCase{"pointwise_no_bias", 6, 6, 24, 12, 1, 1, 1, Padding::kSame, Activation::kNone,
                 false}),
    [](const auto& info) { return info.param.name; });

TEST(ComputePadding, MatchesTensorFlowSame) {
  // TF: out = ceil(in / stride), total = max((out - 1) * stride + k - in, 0), before = total / 2.
  EXPECT_EQ(ComputePadding(Padding::kSame, 8, 3, 2, 1).before, 0);
  EXPECT_EQ(ComputePadding(Padding::kSame, 8, 3, 2, 1).after, 1);
  EXPECT_EQ(ComputePadding(Padding::kSame, 256, 5, 2, 1).output, 128);
  EXPECT_EQ(ComputePadding(Padding::kSame, 256, 5, 2, 1).before, 1);
  EXPECT_EQ(ComputePadding(Padding::kSame, 256, 5, 2, 1).after, 2);
  EXPECT_EQ(ComputePadding(Padding::kSame, 7, 3, 1, 2).before, 2);  // Dilated kernel spans 5.
  EXPECT_EQ(ComputePadding(Padding::kSame, 7, 3, 1, 2).after, 2);
  EXPECT_EQ(ComputePadding(Padding::kSame, 5, 1, 2, 1).after, 0);
  EXPECT_EQ(ComputePadding(Padding::kValid, 7, 3, 2, 1).output, 3);
  EXPECT_EQ(ComputePadding(Padding::kValid, 2, 3, 1, 1).output, 0);
}

TEST(AddOp, BroadcastAndClampMatch) {
  GraphBuilder b;
  const int x = b.Input({1, 5, 6, 8});
  const int bias = b.Constant({8});
  const int x2 = b.Input({1, 5, 6, 8});
  const int y1 = b.Intermediate({1, 5, 6, 8});
  const int y2 = b.Intermediate({1, 5, 6, 8});
  b.AddOp(OpType::kAdd, {x, bias}, y1).activation = Activation::kRelu6;
  b.AddOp(OpType::kAdd, {y1, x2}, y2);
  b.Output(y2);
  EXPECT_LE(WorstDifference(b), 1e-6f);
}

TEST(PadOp, ChannelAndSpatialPaddingMatch) {
  GraphBuilder b;
  const int x = b.Input({1, 4, 5, 3});
  const int y = b.Intermediate({1, 7, 5, 11});
  Op& op = b.AddOp(OpType::kPad, {x}, y);
  op.pad_before = {0, 1, 0, 0};
  op.pad_after = {0, 2, 0, 8};
  b.Output(y);
  EXPECT_LE(WorstDifference(b), kExactTolerance);
}

TEST(MaxPoolOp, ValidAndUnevenSameMatch) {
  for (Padding padding : {Padding::kValid, Padding::kSame}) {
    GraphBuilder b;
    const int x = b.Input({1, 7, 9, 5});
    const PaddedDim h = ComputePadding(padding, 7, 2, 2, 1);
    const PaddedDim w = ComputePadding(padding, 9, 2, 2, 1);
    const int y = b.Intermediate({1, h.output, w.output, 5});
    Op& op = b.AddOp(OpType::kMaxPool2D, {x}, y);
    op.padding = padding;
    op.filter_h = op.filter_w = 2;
    op.stride_h = op.stride_w = 2;
    b.Output(y);
    EXPECT_LE(WorstDifference(b), kExactTolerance);
  }
}

TEST(ResizeBilinearOp, AllCoordinateModesMatch) {
  struct Mode {
    bool align_corners, half_pixel_centers;
  };
  for (Mode mode : {Mode{false, true}, Mode{true, false}, Mode{false, false}}) {
    for (auto [out_h, out_w] : {std::pair{16, 12}, std::pair{11, 7}}) {
      GraphBuilder b;
      const int x = b.Input({1, 8, 6, 4});
      const int y = b.Intermediate({1, out_h, out_w, 4});
      Op& op = b.AddOp(OpType::kResizeBilinear, {x}, y);
      op.align_corners = mode.align_corners;
      op.half_pixel_centers = mode.half_pixel_centers;
      b.Output(y);
      EXPECT_LE(WorstDifference(b), 1e-5f)
          << "align_corners " << mode.align_corners << " half_pixel " << mode.half_pixel_centers
          << " " << out_h << "x" << out_w;
    }
  }
}

TEST(ResizeBilinearOp, HalfPixelCentresInterpolateAsTensorFlow) {
  // 1x2 -> 1x4 with half-pixel centres samples at x = -0.25, 0.25, 0.75, 1.25 (clamped).
  GraphBuilder b;
  const int x = b.Input({1, 1, 2, 1});
  const int y = b.Intermediate({1, 1, 4, 1});
  b.AddOp(OpType::kResizeBilinear, {x}, y).half_pixel_centers = true;
  b.Output(y);
  std::unique_ptr<Executor> reference = CreateReferenceExecutor(b.graph());
  reference->buffer(x)[0] = 0.0f;
  reference->buffer(x)[1] = 4.0f;
  ASSERT_TRUE(reference->Invoke().ok());
  const float* out = reference->buffer(y);
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[1], 1.0f);
  EXPECT_FLOAT_EQ(out[2], 3.0f);
  EXPECT_FLOAT_EQ(out[3], 4.0f);
}

TEST(DepthToSpaceOp, MatchesAndUsesTensorFlowChannelOrder) {
  GraphBuilder b;
  const int x = b.Input({1, 3, 4, 12});
  const int y = b.Intermediate({1, 6, 8, 3});
  b.AddOp(OpType::kDepthToSpace, {x}, y).block_size = 2;
  b.Output(y);
  EXPECT_LE(WorstDifference(b), kExactTolerance);

  std::unique_ptr<Executor> reference = CreateReferenceExecutor(b.graph());
  for (int i = 0; i < 3 * 4 * 12; ++i) reference->buffer(x)[i] = static_cast<float>(i);
  ASSERT_TRUE(reference->Invoke().ok());
  // Output (row 1, column 0, channel 2) comes from input pixel (0, 0), block (1, 0): channel
  // (1 * 2 + 0) * 3 + 2 = 8.
  EXPECT_EQ(reference->buffer(y)[(1 * 8 + 0) * 3 + 2], 8.0f);
}

TEST(ReshapeAndLogisticOps, Match) {
  GraphBuilder b;
  const int x = b.Input({1, 4, 4, 6});
  const int r = b.Intermediate({1, 96});
  const int y = b.Intermediate({1, 96});
  b.AddOp(OpType::kReshape, {x}, r);
  b.AddOp(OpType::kLogistic, {r}, y);
  b.Output(y);
  EXPECT_LE(WorstDifference(b), 1e-6f);
}

TEST(ConcatenationOp, RunsOnHostBetweenXnnpackSubgraphs) {
  // conv -> concat(conv output, input) -> conv: two XNNPACK subgraphs around a host op, with the
  // first conv's output needed both by the host op and as a graph output.
  GraphBuilder b;
  const int x = b.Input({1, 6, 6, 4});
  const int c1 = b.Intermediate({1, 6, 6, 8});
  Op& conv1 = b.AddOp(OpType::kConv2D, {x, b.Constant({8, 3, 3, 4}), b.Constant({8})}, c1);
  conv1.padding = Padding::kSame;
  const int cat = b.Intermediate({1, 6, 6, 12});
  b.AddOp(OpType::kConcatenation, {c1, x}, cat).axis = 3;
  const int c2 = b.Intermediate({1, 6, 6, 2});
  b.AddOp(OpType::kConv2D, {cat, b.Constant({2, 1, 1, 12}), b.Constant({2})}, c2);
  const int flat = b.Intermediate({1, 72});
  b.AddOp(OpType::kReshape, {c2}, flat);
  const int rows = b.Intermediate({2, 72});
  b.AddOp(OpType::kConcatenation, {flat, flat}, rows).axis = 0;
  b.Output(c1);
  b.Output(rows);
  EXPECT_LE(WorstDifference(b), kAccumulateTolerance);
  EXPECT_LE(WorstDifference(b, /*num_threads=*/2), kAccumulateTolerance);
}

TEST(FullyConnectedOp, MatchesWithAndWithoutBiasOnRowsOfAnyRank) {
  for (bool bias : {true, false}) {
    for (std::vector<int> in_shape : {std::vector<int>{1, 96}, std::vector<int>{3, 96},
                                      std::vector<int>{1, 2, 2, 96}}) {
      GraphBuilder b;
      const int x = b.Input(in_shape);
      std::vector<int> inputs = {x, b.Constant({20, 96})};
      if (bias) inputs.push_back(b.Constant({20}));
      const int rows = static_cast<int>(b.graph().tensors[x].num_elements() / 96);
      const int y = b.Intermediate({rows, 20});
      b.AddOp(OpType::kFullyConnected, inputs, y).activation =
          bias ? Activation::kRelu6 : Activation::kNone;
      b.Output(y);
      EXPECT_LE(WorstDifference(b), kAccumulateTolerance)
          << ShapeString(in_shape) << (bias ? " with" : " without") << " bias";
    }
  }
}

TEST(FullyConnectedOp, ComputesRowsTimesWeights) {
  GraphBuilder b;
  const int x = b.Input({1, 2});
  const int w = b.Constant({2, 2});
  const int bias = b.Constant({2});
  const int y = b.Intermediate({1, 2});
  b.AddOp(OpType::kFullyConnected, {x, w, bias}, y);
  b.Output(y);
  b.graph().tensors[w].data = {1.0f, 2.0f, 3.0f, 4.0f};  // Row o holds output o's weights.
  b.graph().tensors[bias].data = {0.5f, -1.0f};
  std::unique_ptr<Executor> reference = CreateReferenceExecutor(b.graph());
  reference->buffer(x)[0] = 1.0f;
  reference->buffer(x)[1] = 10.0f;
  ASSERT_TRUE(reference->Invoke().ok());
  EXPECT_FLOAT_EQ(reference->buffer(y)[0], 1.0f + 20.0f + 0.5f);
  EXPECT_FLOAT_EQ(reference->buffer(y)[1], 3.0f + 40.0f - 1.0f);
}

TEST(MeanOp, SpatialMeanMatchesToBothOutputShapes) {
  for (std::vector<int> out_shape : {std::vector<int>{2, 24}, std::vector<int>{2, 1, 1, 24}}) {
    GraphBuilder b;
    const int x = b.Input({2, 7, 5, 24});
    const int y = b.Intermediate(out_shape);
    b.AddOp(OpType::kMean, {x}, y);
    b.Output(y);
    EXPECT_LE(WorstDifference(b), 1e-6f) << ShapeString(out_shape);
  }
  GraphBuilder b;
  const int x = b.Input({1, 1, 2, 1});
  const int y = b.Intermediate({1, 1});
  b.AddOp(OpType::kMean, {x}, y);
  b.Output(y);
  std::unique_ptr<Executor> reference = CreateReferenceExecutor(b.graph());
  reference->buffer(x)[0] = 1.0f;
  reference->buffer(x)[1] = 4.0f;
  ASSERT_TRUE(reference->Invoke().ok());
  EXPECT_FLOAT_EQ(reference->buffer(y)[0], 2.5f);
}

TEST(PreluOp, MatchesWithPerChannelAlpha) {
  GraphBuilder b;
  const int x = b.Input({1, 6, 5, 8});
  const int alpha = b.Constant({1, 1, 8});
  const int y = b.Intermediate({1, 6, 5, 8});
  b.AddOp(OpType::kPrelu, {x, alpha}, y);
  b.Output(y);
  EXPECT_LE(WorstDifference(b), 1e-7f);
  std::unique_ptr<Executor> reference = CreateReferenceExecutor(b.graph());
  for (int i = 0; i < 6 * 5 * 8; ++i) reference->buffer(x)[i] = i % 2 ? 2.0f : -2.0f;
  ASSERT_TRUE(reference->Invoke().ok());
  EXPECT_FLOAT_EQ(reference->buffer(y)[0], -2.0f * b.graph().tensors[alpha].data[0]);
  EXPECT_FLOAT_EQ(reference->buffer(y)[1], 2.0f);
}

TEST(StridedSliceOp, RunsOnHostAndPicksTheStridedElements) {
  // conv -> slice (channels 0..3 and every 2nd row) -> conv: the host op between two subgraphs.
  GraphBuilder b;
  const int x = b.Input({1, 6, 4, 3});
  const int c1 = b.Intermediate({1, 6, 4, 8});
  b.AddOp(OpType::kConv2D, {x, b.Constant({8, 1, 1, 3}), b.Constant({8})}, c1);
  const int sliced = b.Intermediate({1, 3, 4, 4});
  Op& slice = b.AddOp(OpType::kStridedSlice, {c1}, sliced);
  slice.slice_begin = {0, 1, 0, 2};
  slice.slice_stride = {1, 2, 1, 1};
  const int c2 = b.Intermediate({1, 3, 4, 2});
  b.AddOp(OpType::kConv2D, {sliced, b.Constant({2, 1, 1, 4}), b.Constant({2})}, c2);
  b.Output(c2);
  EXPECT_LE(WorstDifference(b), kAccumulateTolerance);

  GraphBuilder s;
  const int in = s.Input({1, 4, 1, 6});
  const int out = s.Intermediate({1, 2, 1, 2});
  Op& op = s.AddOp(OpType::kStridedSlice, {in}, out);
  op.slice_begin = {0, 1, 0, 3};
  op.slice_stride = {1, 2, 1, 2};
  s.Output(out);
  ASSERT_TRUE(ValidateGraph(s.graph()).ok());
  std::unique_ptr<Executor> reference = CreateReferenceExecutor(s.graph());
  for (int i = 0; i < 24; ++i) reference->buffer(in)[i] = static_cast<float>(i);
  ASSERT_TRUE(reference->Invoke().ok());
  // Rows 1 and 3, channels 3 and 5: elements 6 * row + channel.
  EXPECT_EQ(reference->buffer(out)[0], 9.0f);
  EXPECT_EQ(reference->buffer(out)[1], 11.0f);
  EXPECT_EQ(reference->buffer(out)[2], 21.0f);
  EXPECT_EQ(reference->buffer(out)[3], 23.0f);

  op.slice_begin = {0, 1, 0, 4};  // Channel 4 + 2 = 6 leaves the tensor.
  const Status status = ValidateGraph(s.graph());
  EXPECT_EQ(status.code(), StatusCode::kDataLoss);
  EXPECT_NE(status.message().find("STRIDED_SLICE"), std::string::npos) << status.message();
}

TEST(XnnpackExecutor, RunsAGraphWithAnUnusedOpOutput) {
  // A valid graph may compute a tensor nobody reads; XNNPACK must still get memory for it.
  GraphBuilder b;
  const int x = b.Input({1, 8});
  const int dead = b.Intermediate({1, 8});
  const int y = b.Intermediate({1, 8});
  b.AddOp(OpType::kLogistic, {x}, dead);
  b.AddOp(OpType::kAdd, {x, x}, y);
  b.Output(y);
  EXPECT_LE(WorstDifference(b), 1e-6f);
}

TEST(ValidateGraph, RejectsWrongOutputShapeNamingTheOp) {
  GraphBuilder b;
  const int x = b.Input({1, 8, 8, 3});
  const int y = b.Intermediate({1, 8, 8, 4});  // Stride 2 gives 4x4.
  Op& op = b.AddOp(OpType::kConv2D, {x, b.Constant({4, 3, 3, 3}), b.Constant({4})}, y);
  op.padding = Padding::kSame;
  op.stride_h = op.stride_w = 2;
  b.Output(y);
  const Status status = ValidateGraph(b.graph());
  EXPECT_EQ(status.code(), StatusCode::kDataLoss);
  EXPECT_NE(status.message().find("op 0 (CONV_2D)"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("[1,4,4,4]"), std::string::npos) << status.message();
}

TEST(ValidateGraph, RejectsUseBeforeDefinition) {
  GraphBuilder b;
  const int x = b.Input({1, 4});
  const int mid = b.Intermediate({1, 4});
  const int y = b.Intermediate({1, 4});
  b.AddOp(OpType::kLogistic, {mid}, y);
  b.AddOp(OpType::kLogistic, {x}, mid);
  b.Output(y);
  const Status status = ValidateGraph(b.graph());
  EXPECT_EQ(status.code(), StatusCode::kDataLoss);
  EXPECT_NE(status.message().find("not computed before"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace vnect::infer
