#pragma once

#include <memory>

#include "vnect/core/status.h"
#include "vnect/infer/graph.h"

namespace vnect::infer {

// Runs a validated Graph on one backend. The graph (its constants) must outlive the executor.
class Executor {
 public:
  virtual ~Executor() = default;
  // Host buffer of a graph input or output tensor: num_elements() floats, stable for the
  // executor's lifetime. CHECKs that `tensor` is one of them.
  virtual float* buffer(int tensor) = 0;
  virtual Status Invoke() = 0;
};

// The plain loops of reference_ops.h, one op after another.
std::unique_ptr<Executor> CreateReferenceExecutor(const Graph& graph);

// XNNPACK subgraphs (split around the ops XNNPACK lacks, which run on the host) on a pthreadpool
// of `num_threads` (1 = no pool). kInternal if XNNPACK rejects the graph.
StatusOr<std::unique_ptr<Executor>> CreateXnnpackExecutor(const Graph& graph, int num_threads);

}  // namespace vnect::infer
