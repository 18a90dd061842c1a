#include "vnect/infer/graph_pruning.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "vnect/infer/interpreter.h"
#include "vnect/infer/tflite_reader.h"

namespace vnect::infer {
namespace {

const std::string kModelDir = VNECT_MODEL_DIR;

// What the BlazePose regressor reads of a landmark model: everything but the segmentation mask
// (Identity_2).
const std::vector<std::string> kRegressorOutputs = {"Identity", "Identity_1", "Identity_3",
                                                    "Identity_4"};

TEST(PruneToOutputs, DropsTheSegmentationHeadOfTheLandmarkModel) {
  auto model = ReadTfliteModel(kModelDir + "/pose_landmark_lite.tflite");
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  Graph graph = std::move(model->graph);
  const size_t all_ops = graph.ops.size();
  ASSERT_TRUE(PruneToOutputs(kRegressorOutputs, &graph).ok());
  EXPECT_LT(graph.ops.size(), all_ops);
  ASSERT_EQ(graph.outputs.size(), 4u);
  for (size_t i = 0; i < graph.outputs.size(); ++i) {
    EXPECT_EQ(graph.tensors[graph.outputs[i]].name, kRegressorOutputs[i]);
  }
  EXPECT_TRUE(ValidateGraph(graph).ok()) << ValidateGraph(graph).ToString();

  // The pose flag alone needs still less: the heatmap and landmark heads go too.
  const size_t regressor_ops = graph.ops.size();
  ASSERT_TRUE(PruneToOutputs({"Identity_1"}, &graph).ok());
  EXPECT_LT(graph.ops.size(), regressor_ops);
  EXPECT_TRUE(ValidateGraph(graph).ok()) << ValidateGraph(graph).ToString();
}

TEST(PruneToOutputs, RefusesUnknownRepeatedAndNoOutputs) {
  auto model = ReadTfliteModel(kModelDir + "/pose_detection.tflite");
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  Graph graph = model->graph;
  const Status unknown = PruneToOutputs({"Identity", "segmentation"}, &graph);
  EXPECT_EQ(unknown.code(), StatusCode::kNotFound);
  EXPECT_NE(unknown.message().find("'segmentation'"), std::string::npos) << unknown.ToString();
  EXPECT_NE(unknown.message().find("'Identity', 'Identity_1'"), std::string::npos)
      << unknown.ToString();
  EXPECT_EQ(PruneToOutputs({"Identity", "Identity"}, &graph).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(PruneToOutputs({}, &graph).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(graph.ops.size(), model->graph.ops.size());  // A refused prune changes nothing.
}

TEST(InterpreterOutputs, UnknownOutputNamesTheModelAndItsOutputs) {
  InterpreterOptions options;
  options.outputs = {"Identity", "mask"};
  auto net = Interpreter::Create(kModelDir + "/pose_landmark_lite.tflite", options);
  ASSERT_FALSE(net.ok());
  EXPECT_EQ(net.status().code(), StatusCode::kNotFound);
  EXPECT_NE(net.status().message().find("pose_landmark_lite.tflite"), std::string::npos)
      << net.status().ToString();
  EXPECT_NE(net.status().message().find("'Identity_4'"), std::string::npos)
      << net.status().ToString();
}

struct PruneCase {
  std::string file;
  std::vector<std::string> outputs;
  int num_threads;
};

class PrunedModelTest : public testing::TestWithParam<PruneCase> {};

// The kept outputs must be bit for bit those of the whole model: pruning removes ops, it must
// not change how the remaining ones run.
TEST_P(PrunedModelTest, KeptOutputsAreBitIdenticalToTheWholeModel) {
  const PruneCase& c = GetParam();
  InterpreterOptions whole_options;
  whole_options.num_threads = c.num_threads;
  InterpreterOptions pruned_options = whole_options;
  pruned_options.outputs = c.outputs;
  auto whole = Interpreter::Create(kModelDir + "/" + c.file, whole_options);
  auto pruned = Interpreter::Create(kModelDir + "/" + c.file, pruned_options);
  ASSERT_TRUE(whole.ok()) << whole.status().ToString();
  ASSERT_TRUE(pruned.ok()) << pruned.status().ToString();
  ASSERT_EQ((*pruned)->outputs().size(), c.outputs.size());
  ASSERT_EQ((*whole)->inputs()[0].num_elements(), (*pruned)->inputs()[0].num_elements());
  const size_t n = (*whole)->inputs()[0].num_elements();
  for (size_t i = 0; i < n; ++i) {
    // tflite_golden's "ramp" input: every value of [0, 1] in steps of 1/250.
    (*whole)->input_data(0)[i] = (*pruned)->input_data(0)[i] = static_cast<float>(i % 251) / 250;
  }
  ASSERT_TRUE((*whole)->Invoke().ok());
  ASSERT_TRUE((*pruned)->Invoke().ok());
  for (size_t o = 0; o < c.outputs.size(); ++o) {
    const TensorInfo& info = (*pruned)->outputs()[o];
    EXPECT_EQ(info.name, c.outputs[o]);
    auto whole_index = (*whole)->FindOutput(info.name);
    ASSERT_TRUE(whole_index.ok());
    ASSERT_EQ((*whole)->outputs()[*whole_index].shape, info.shape);
    EXPECT_EQ(std::memcmp((*whole)->output_data(*whole_index), (*pruned)->output_data(o),
                          info.num_elements() * sizeof(float)),
              0)
        << info.name;
  }
}

std::string PruneCaseName(const testing::TestParamInfo<PruneCase>& info) {
  std::string name = info.param.file.substr(0, info.param.file.find('.'));
  for (const std::string& output : info.param.outputs) name += "_" + output;
  return name + "_" + std::to_string(info.param.num_threads) + "threads";
}

INSTANTIATE_TEST_SUITE_P(
    RealModels, PrunedModelTest,
    testing::Values(PruneCase{"pose_landmark_lite.tflite", kRegressorOutputs, 1},
                    PruneCase{"pose_landmark_lite.tflite", kRegressorOutputs, 2},
                    PruneCase{"pose_landmark_full.tflite", kRegressorOutputs, 2},
                    PruneCase{"pose_landmark_heavy.tflite", kRegressorOutputs, 2},
                    PruneCase{"pose_landmark_lite.tflite", {"Identity_1", "Identity_4"}, 1},
                    PruneCase{"pose_detection.tflite", {"Identity_1"}, 2}),
    PruneCaseName);

}  // namespace
}  // namespace vnect::infer
