#pragma once

#include <span>

#include "vnect/infer/graph.h"

namespace vnect::infer {

// Computes `op` of `graph` with straightforward loops: the specification the XNNPACK backend is
// tested against. T = float is the reference backend; T = double (constants widened from the
// graph's fp32) is the float64 check that tells float32 rounding apart from errors. `inputs[i]`
// holds op.inputs[i]'s values (nullptr for an absent bias); `output` has room for the output
// tensor. The op must have passed ValidateGraph.
template <typename T>
void RunReferenceOp(const Graph& graph, const Op& op, std::span<const T* const> inputs, T* output);

}  // namespace vnect::infer
