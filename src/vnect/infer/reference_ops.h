#pragma once

#include <span>

#include "vnect/infer/graph.h"

namespace vnect::infer {

// Computes `op` of `graph` with straightforward loops (float accumulation): the specification the
// XNNPACK backend is tested against. `inputs[i]` holds op.inputs[i]'s values (nullptr for an
// absent bias); `output` has room for the output tensor. The op must have passed ValidateGraph.
void RunReferenceOp(const Graph& graph, const Op& op, std::span<const float* const> inputs,
                    float* output);

}  // namespace vnect::infer
