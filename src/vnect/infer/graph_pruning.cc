#include "vnect/infer/graph_pruning.h"

#include <algorithm>

namespace vnect::infer {
namespace {

std::string OutputNames(const Graph& graph) {
  std::string names;
  for (size_t i = 0; i < graph.outputs.size(); ++i) {
    names += (i ? ", '" : "'") + graph.tensors[graph.outputs[i]].name + "'";
  }
  return names;
}

}  // namespace

Status PruneToOutputs(const std::vector<std::string>& output_names, Graph* graph) {
  if (output_names.empty()) return InvalidArgumentError("no outputs asked for");
  std::vector<bool> wanted_output(graph->outputs.size(), false);
  for (size_t n = 0; n < output_names.size(); ++n) {
    if (std::find(output_names.begin(), output_names.begin() + n, output_names[n]) !=
        output_names.begin() + n) {
      return InvalidArgumentError("output '" + output_names[n] + "' is asked for twice");
    }
    auto found = std::find_if(graph->outputs.begin(), graph->outputs.end(),
                              [&](int t) { return graph->tensors[t].name == output_names[n]; });
    if (found == graph->outputs.end()) {
      return NotFoundError("the model has no output '" + output_names[n] + "'; its outputs are " +
                           OutputNames(*graph));
    }
    wanted_output[found - graph->outputs.begin()] = true;
  }
  std::vector<int> outputs;
  for (size_t i = 0; i < graph->outputs.size(); ++i) {
    if (wanted_output[i]) outputs.push_back(graph->outputs[i]);
  }

  // Ops are in execution order, so one backward sweep finds everything the outputs need.
  std::vector<bool> needed(graph->tensors.size(), false);
  for (int t : outputs) needed[t] = true;
  std::vector<bool> keep(graph->ops.size(), false);
  for (size_t i = graph->ops.size(); i-- > 0;) {
    const Op& op = graph->ops[i];
    keep[i] = std::any_of(op.outputs.begin(), op.outputs.end(), [&](int t) { return needed[t]; });
    if (!keep[i]) continue;
    for (int t : op.inputs) {
      if (t >= 0) needed[t] = true;
    }
  }
  std::vector<Op> ops;
  for (size_t i = 0; i < graph->ops.size(); ++i) {
    if (keep[i]) ops.push_back(std::move(graph->ops[i]));
  }
  graph->ops = std::move(ops);
  graph->outputs = std::move(outputs);
  // The weights of the removed heads are dead memory (megabytes for the segmentation head).
  for (size_t t = 0; t < graph->tensors.size(); ++t) {
    Tensor& tensor = graph->tensors[t];
    if (tensor.is_constant && !needed[t]) std::vector<float>().swap(tensor.data);
  }
  return OkStatus();
}

}  // namespace vnect::infer
