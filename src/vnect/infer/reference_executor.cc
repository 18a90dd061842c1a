#include <vector>

#include "vnect/infer/executor.h"
#include "vnect/infer/reference_ops.h"

namespace vnect::infer {
namespace {

class ReferenceExecutor : public Executor {
 public:
  explicit ReferenceExecutor(const Graph& graph) : graph_(graph), values_(graph.tensors.size()) {
    auto allocate = [&](int t) {
      if (t >= 0 && !graph_.tensors[t].is_constant)
        values_[t].resize(graph_.tensors[t].num_elements());
    };
    for (int t : graph_.inputs) allocate(t);
    for (const Op& op : graph_.ops) {
      for (int t : op.outputs) allocate(t);
    }
  }

  float* buffer(int tensor) override {
    CHECK(tensor >= 0 && tensor < static_cast<int>(values_.size()) && !values_[tensor].empty())
        << "tensor " << tensor << " has no buffer";
    return values_[tensor].data();
  }

  Status Invoke() override {
    std::vector<const float*> inputs;
    for (const Op& op : graph_.ops) {
      inputs.clear();
      for (int t : op.inputs) {
        inputs.push_back(t < 0                           ? nullptr
                         : graph_.tensors[t].is_constant ? graph_.tensors[t].data.data()
                                                         : values_[t].data());
      }
      RunReferenceOp<float>(graph_, op, inputs, values_[op.outputs[0]].data());
    }
    return OkStatus();
  }

 private:
  const Graph& graph_;
  std::vector<std::vector<float>> values_;  // Per tensor; empty for constants and unused ones.
};

}  // namespace

std::unique_ptr<Executor> CreateReferenceExecutor(const Graph& graph) {
  return std::make_unique<ReferenceExecutor>(graph);
}

}  // namespace vnect::infer
