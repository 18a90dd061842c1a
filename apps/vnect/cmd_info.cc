// `vnect info --model FILE.tflite`: what a TFLite model takes and gives, and what it is made of.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "command_registry.h"
#include "vnect/infer/tflite_reader.h"

namespace vnect::app {
namespace {

void PrintTensors(const char* heading, const infer::Graph& graph, const std::vector<int>& ids) {
  std::printf("%s:\n", heading);
  for (int t : ids) {
    std::printf("  %-24s %s\n", graph.tensors[t].name.c_str(),
                infer::ShapeString(graph.tensors[t].shape).c_str());
  }
}

int RunInfo(int argc, char** argv) {
  CLI::App app("Print a TFLite model's inputs, outputs, op counts and parameter count.");
  std::string model_path;
  app.add_option("--model", model_path, "TFLite model file")->required();
  CLI11_PARSE(app, argc, argv);

  StatusOr<infer::TfliteModel> model = infer::ReadTfliteModel(model_path);
  if (!model.ok()) {
    std::fprintf(stderr, "vnect info: %s\n", model.status().ToString().c_str());
    return 1;
  }
  std::printf("model: %s\n", model_path.c_str());
  if (!model->description.empty()) std::printf("description: %s\n", model->description.c_str());
  PrintTensors("inputs", model->graph, model->graph.inputs);
  PrintTensors("outputs", model->graph, model->graph.outputs);
  int total_ops = 0;
  for (const auto& [name, count] : model->op_counts) total_ops += count;
  std::printf("ops in the file: %d\n", total_ops);
  for (const auto& [name, count] : model->op_counts)
    std::printf("  %-24s %d\n", name.c_str(), count);
  std::printf("ops after folding DEQUANTIZE/DENSIFY into fp32 weights: %zu\n",
              model->graph.ops.size());
  std::printf("parameters: %lld\n", static_cast<long long>(model->parameter_count));
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("info", "print a TFLite model's inputs, outputs, op counts, parameters",
                       RunInfo);

}  // namespace vnect::app
