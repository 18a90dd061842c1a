#include "vnect/infer/interpreter.h"

#include <algorithm>

#include "vnect/infer/executor.h"
#include "vnect/infer/graph_pruning.h"
#include "vnect/infer/tflite_reader.h"

namespace vnect::infer {
namespace {

// More threads than this is a typo, not a machine.
constexpr int kMaxThreads = 256;

class GraphInterpreter : public Interpreter {
 public:
  explicit GraphInterpreter(std::unique_ptr<Graph> graph) : graph_(std::move(graph)) {
    auto info = [&](int t) {
      return TensorInfo{graph_->tensors[t].name, graph_->tensors[t].shape};
    };
    for (int t : graph_->inputs) inputs_.push_back(info(t));
    for (int t : graph_->outputs) outputs_.push_back(info(t));
  }

  Status Prepare(const InterpreterOptions& options) {
    if (options.use_reference) {
      executor_ = CreateReferenceExecutor(*graph_);
    } else {
      VNECT_ASSIGN_OR_RETURN(executor_, CreateXnnpackExecutor(*graph_, options.num_threads));
    }
    return OkStatus();
  }

  const std::vector<TensorInfo>& inputs() const override { return inputs_; }
  const std::vector<TensorInfo>& outputs() const override { return outputs_; }

  float* input_data(int index) override {
    CHECK(index >= 0 && index < static_cast<int>(inputs_.size())) << "input " << index;
    return executor_->buffer(graph_->inputs[index]);
  }
  const float* output_data(int index) const override {
    CHECK(index >= 0 && index < static_cast<int>(outputs_.size())) << "output " << index;
    return executor_->buffer(graph_->outputs[index]);
  }

  Status Invoke() override { return executor_->Invoke(); }

 private:
  std::unique_ptr<Graph> graph_;  // On the heap: the executor keeps pointers into its constants.
  std::unique_ptr<Executor> executor_;
  std::vector<TensorInfo> inputs_;
  std::vector<TensorInfo> outputs_;
};

}  // namespace

size_t TensorInfo::num_elements() const {
  size_t n = 1;
  for (int d : shape) n *= static_cast<size_t>(d);
  return n;
}

Status InterpreterOptions::Validate() const {
  if (num_threads < 1 || num_threads > kMaxThreads) {
    return InvalidArgumentError("num_threads must be in [1, " + std::to_string(kMaxThreads) +
                                "], got " + std::to_string(num_threads));
  }
  return OkStatus();
}

Status Interpreter::SetInput(int index, std::span<const float> values) {
  if (index < 0 || index >= static_cast<int>(inputs().size())) {
    return InvalidArgumentError("input index " + std::to_string(index) +
                                " out of range; the model has " + std::to_string(inputs().size()) +
                                " inputs");
  }
  const TensorInfo& info = inputs()[index];
  if (values.size() != info.num_elements()) {
    return InvalidArgumentError("input '" + info.name + "' " + ShapeString(info.shape) + " takes " +
                                std::to_string(info.num_elements()) + " floats, got " +
                                std::to_string(values.size()));
  }
  std::copy(values.begin(), values.end(), input_data(index));
  return OkStatus();
}

StatusOr<int> Interpreter::FindOutput(const std::string& name) const {
  std::string names;
  for (size_t i = 0; i < outputs().size(); ++i) {
    if (outputs()[i].name == name) return static_cast<int>(i);
    names += (i ? ", '" : "'") + outputs()[i].name + "'";
  }
  return NotFoundError("the model has no output '" + name + "'; its outputs are " + names);
}

StatusOr<std::unique_ptr<Interpreter>> Interpreter::Create(const std::string& model_path,
                                                           const InterpreterOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  VNECT_ASSIGN_OR_RETURN(TfliteModel model, ReadTfliteModel(model_path));
  if (!options.outputs.empty()) {
    const Status pruned = PruneToOutputs(options.outputs, &model.graph);
    if (!pruned.ok()) return pruned.WithContext("model '" + model_path + "'");
  }
  auto interpreter =
      std::make_unique<GraphInterpreter>(std::make_unique<Graph>(std::move(model.graph)));
  VNECT_RETURN_IF_ERROR(interpreter->Prepare(options));
  return std::unique_ptr<Interpreter>(std::move(interpreter));
}

}  // namespace vnect::infer
