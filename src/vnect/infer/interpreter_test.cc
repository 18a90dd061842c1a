#include "vnect/infer/interpreter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "vnect/infer/executor.h"
#include "vnect/infer/reference_ops.h"
#include "vnect/infer/tflite_reader.h"

namespace vnect::infer {
namespace {

const std::string kModelDir = VNECT_MODEL_DIR;
const std::string kGoldenDir = std::string(VNECT_DATA_DIR) + "/tflite_golden";

std::vector<float> ReadFloats(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  EXPECT_TRUE(file) << "cannot open " << path;
  file.seekg(0, std::ios::end);
  std::vector<float> values(static_cast<size_t>(file.tellg()) / sizeof(float));
  file.seekg(0);
  file.read(reinterpret_cast<char*>(values.data()), values.size() * sizeof(float));
  return values;
}

// The golden inputs of tflite_golden/README.md.
void FillInput(const std::string& input, float* data, size_t n) {
  for (size_t i = 0; i < n; ++i)
    data[i] = input == "0.5" ? 0.5f : static_cast<float>(i % 251) / 250.0f;
}

float Sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

// Tolerance of one output: the absolute bound of tflite_golden/README.md ("how close two correct
// fp32 engines come") plus kRelativeTolerance of the golden value. The relative term is ours: x86
// XNNPACK sums in another order than the WebAssembly build that made the goldens, and measured
// here that moves the pose flag by up to 2.5e-6 (README: 5e-7) and detector values of magnitude
// 230-320 by up to 5.1e-3 (README: 5e-3), i.e. float32 rounding of 1e-5 relative.
constexpr float kRelativeTolerance = 3e-5f;
struct Tolerance {
  float abs = 0.0f;
  bool after_sigmoid = false;
};
Tolerance ToleranceFor(const std::string& model, const std::string& output) {
  if (model == "det") return {output == "Identity" ? 5e-3f : 1.4e-3f};
  // The hand models: README's float64 agreement (9.2e-5 px, 3e-7 m, 3.1e-5 px) with room for
  // x86's summation order; measured here 1.8e-7 m (world) over the relative term, 0 elsewhere.
  if (model == "recrop") return {1e-3f};  // Two keypoints, px of the 256 input.
  if (model == "hand") {
    if (output == "Identity") return {1e-3f};    // Landmarks, px of the 224 input.
    if (output == "Identity_3") return {1e-6f};  // World landmarks (m).
    return {1e-6f};                              // Hand flag and handedness.
  }
  if (output == "Identity") return {0.025f};   // Landmarks (px) and their logits.
  if (output == "Identity_1") return {5e-7f};  // Pose flag.
  // Segmentation, compared after the sigmoid; README says "about 1e-2", measured here 1.18e-2.
  if (output == "Identity_2") return {1.5e-2f, true};
  if (output == "Identity_3") return {2.5e-3f};  // Heatmaps.
  return {1.4e-4f};                              // World landmarks (m).
}

struct GoldenCase {
  std::string model;  // Name in tflite_golden: lite, full, heavy, det.
  std::string file;
  std::string input;
  bool use_reference;
};

std::string CaseName(const testing::TestParamInfo<GoldenCase>& info) {
  return info.param.model + "_" + (info.param.input == "0.5" ? "half" : "ramp") +
         (info.param.use_reference ? "_reference" : "_xnnpack");
}

class GoldenTest : public testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenTest, MatchesTfliteRuntime) {
  const GoldenCase& c = GetParam();
  InterpreterOptions options;
  options.num_threads = 2;
  options.use_reference = c.use_reference;
  auto interpreter = Interpreter::Create(kModelDir + "/" + c.file, options);
  ASSERT_TRUE(interpreter.ok()) << interpreter.status().ToString();
  Interpreter& net = **interpreter;
  ASSERT_EQ(net.inputs().size(), 1u);
  FillInput(c.input, net.input_data(0), net.inputs()[0].num_elements());
  ASSERT_TRUE(net.Invoke().ok());
  const size_t expected_outputs = c.model == "det"      ? 2
                                  : c.model == "hand"   ? 4
                                  : c.model == "recrop" ? 1
                                                        : 5;
  ASSERT_EQ(net.outputs().size(), expected_outputs);
  for (size_t o = 0; o < net.outputs().size(); ++o) {
    const TensorInfo& info = net.outputs()[o];
    const std::vector<float> golden =
        ReadFloats(kGoldenDir + "/" + c.model + "_" + c.input + "_" + info.name + ".f32");
    ASSERT_EQ(golden.size(), info.num_elements()) << info.name;
    const Tolerance tol = ToleranceFor(c.model, info.name);
    const float* ours = net.output_data(static_cast<int>(o));
    float worst = 0.0f;
    size_t worst_at = 0;
    for (size_t i = 0; i < golden.size(); ++i) {
      const float a = tol.after_sigmoid ? Sigmoid(ours[i]) : ours[i];
      const float b = tol.after_sigmoid ? Sigmoid(golden[i]) : golden[i];
      const float diff = std::max(std::abs(a - b) - kRelativeTolerance * std::abs(b), 0.0f);
      if (!(diff <= worst)) {  // Also catches NaN.
        worst = diff;
        worst_at = i;
      }
    }
    EXPECT_LE(worst, tol.abs) << info.name << " element " << worst_at
                              << " (excess over the relative term): ours " << ours[worst_at]
                              << ", TFLite " << golden[worst_at];
  }
}

std::vector<GoldenCase> AllCases() {
  std::vector<GoldenCase> cases;
  for (const auto& [model, file] :
       std::vector<std::pair<std::string, std::string>>{{"lite", "pose_landmark_lite.tflite"},
                                                        {"full", "pose_landmark_full.tflite"},
                                                        {"heavy", "pose_landmark_heavy.tflite"},
                                                        {"det", "pose_detection.tflite"},
                                                        {"hand", "hand_landmark_full.tflite"},
                                                        {"recrop", "hand_recrop.tflite"}}) {
    for (const std::string input : {"0.5", "ramp"}) cases.push_back({model, file, input, false});
  }
  // The reference ops end to end (slow loops: the lite landmark model and the detector only).
  cases.push_back({"lite", "pose_landmark_lite.tflite", "ramp", true});
  cases.push_back({"det", "pose_detection.tflite", "ramp", true});
  cases.push_back({"recrop", "hand_recrop.tflite", "ramp", true});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllModels, GoldenTest, testing::ValuesIn(AllCases()), CaseName);

// Where the README's absolute bounds are tighter than float32 rounding allows, a float64 run of the
// reference ops is the judge: XNNPACK here must be no further from it than the real TFLite runtime
// is (within a factor of 2), output by output. A systematic error in an op would break this. A
// model without goldens (hand_landmark_lite, from @mediapipe/hands) must come within the bounds of
// its kind (ToleranceFor) of float64 instead.
struct Float64Case {
  std::string model;  // Name in tflite_golden, or the kind of ToleranceFor for a model without.
  std::string file;
  bool has_golden = true;
};

class Float64Test : public testing::TestWithParam<Float64Case> {};

TEST_P(Float64Test, XnnpackIsAsCloseToFloat64AsTfliteIs) {
  const std::string& model_name = GetParam().model;
  const std::string& file = GetParam().file;
  auto model = ReadTfliteModel(kModelDir + "/" + file);
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  const Graph& graph = model->graph;
  std::vector<std::vector<double>> values(graph.tensors.size());
  for (size_t t = 0; t < graph.tensors.size(); ++t) {
    const Tensor& tensor = graph.tensors[t];
    if (tensor.is_constant) {
      values[t].assign(tensor.data.begin(), tensor.data.end());
    } else {
      values[t].resize(tensor.num_elements());
    }
  }
  auto xnnpack = CreateXnnpackExecutor(graph, 1);
  ASSERT_TRUE(xnnpack.ok()) << xnnpack.status().ToString();
  const int input = graph.inputs[0];
  FillInput("ramp", (*xnnpack)->buffer(input), values[input].size());
  for (size_t i = 0; i < values[input].size(); ++i) values[input][i] = (*xnnpack)->buffer(input)[i];
  ASSERT_TRUE((*xnnpack)->Invoke().ok());
  std::vector<const double*> inputs;
  for (const Op& op : graph.ops) {
    inputs.clear();
    for (int t : op.inputs) inputs.push_back(t < 0 ? nullptr : values[t].data());
    RunReferenceOp<double>(graph, op, inputs, values[op.outputs[0]].data());
  }
  for (int t : graph.outputs) {
    const std::string& name = graph.tensors[t].name;
    double our_error = 0.0, excess = 0.0;  // Excess: over the relative term, as GoldenTest.
    for (size_t i = 0; i < values[t].size(); ++i) {
      const double diff = std::abs((*xnnpack)->buffer(t)[i] - values[t][i]);
      our_error = std::max(our_error, diff);
      excess = std::max(excess, diff - kRelativeTolerance * std::abs(values[t][i]));
    }
    if (!GetParam().has_golden) {
      EXPECT_LE(excess, ToleranceFor(model_name, name).abs) << name << ": " << our_error;
      continue;
    }
    const std::vector<float> golden =
        ReadFloats(kGoldenDir + "/" + model_name + "_ramp_" + name + ".f32");
    ASSERT_EQ(golden.size(), values[t].size());
    double tflite_error = 0.0;
    for (size_t i = 0; i < golden.size(); ++i) {
      tflite_error = std::max(tflite_error, std::abs(golden[i] - values[t][i]));
    }
    EXPECT_LE(our_error, 2.0 * tflite_error)
        << name << ": TFLite is " << tflite_error << " from float64, we are " << our_error;
  }
}

INSTANTIATE_TEST_SUITE_P(LiteDetectorAndHands, Float64Test,
                         testing::Values(Float64Case{"lite", "pose_landmark_lite.tflite"},
                                         Float64Case{"det", "pose_detection.tflite"},
                                         Float64Case{"hand", "hand_landmark_full.tflite"},
                                         Float64Case{"hand", "hand_landmark_lite.tflite", false},
                                         Float64Case{"recrop", "hand_recrop.tflite"}),
                         [](const auto& info) {
                           return info.param.has_golden ? info.param.model
                                                        : info.param.model + "_lite_no_golden";
                         });

}  // namespace
}  // namespace vnect::infer
