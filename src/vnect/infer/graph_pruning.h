#pragma once

#include <string>
#include <vector>

#include "vnect/core/status.h"
#include "vnect/infer/graph.h"

namespace vnect::infer {

// Cuts `graph` down to the ops that the outputs named in `output_names` depend on: the other ops
// are removed, the constants only they read are freed, and graph->outputs keeps just the named
// outputs (in the model's order). Inputs stay as they are, even one no kept op reads. The values
// of the kept outputs do not change: the same ops run on the same inputs. A name that is not an
// output of the graph is kNotFound listing the outputs there are; an empty list or a repeated
// name is kInvalidArgument. `graph` must have passed ValidateGraph; it still does afterwards.
Status PruneToOutputs(const std::vector<std::string>& output_names, Graph* graph);

}  // namespace vnect::infer
