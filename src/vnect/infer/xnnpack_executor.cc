#include <pthreadpool.h>
#include <xnnpack.h>

#include <memory>
#include <mutex>
#include <vector>

#include "vnect/infer/executor.h"
#include "vnect/infer/reference_ops.h"

namespace vnect::infer {
namespace {

// Ops that XNNPACK's 2022-02 subgraph API lacks; they run on the host between XNNPACK subgraphs.
bool RunsOnHost(OpType type) {
  return type == OpType::kConcatenation || type == OpType::kStridedSlice;
}

Status XnnStatus(xnn_status status, const std::string& what) {
  if (status == xnn_status_success) return OkStatus();
  return InternalError("XNNPACK rejected " + what + " (xnn_status " +
                       std::to_string(static_cast<int>(status)) + ")");
}

Status InitializeXnnpack() {
  static const xnn_status status = xnn_initialize(nullptr);
  return XnnStatus(status, "initialisation (does this CPU lack SSE2?)");
}

struct RuntimeDeleter {
  void operator()(xnn_runtime_t runtime) const { xnn_delete_runtime(runtime); }
};
struct SubgraphDeleter {
  void operator()(xnn_subgraph_t subgraph) const { xnn_delete_subgraph(subgraph); }
};
struct ThreadpoolDeleter {
  void operator()(pthreadpool_t pool) const { pthreadpool_destroy(pool); }
};

// One step of the plan: an XNNPACK runtime over a run of ops, or one op on the host.
struct Step {
  std::unique_ptr<xnn_runtime, RuntimeDeleter> runtime;
  int host_op = -1;
};

class XnnpackExecutor : public Executor {
 public:
  explicit XnnpackExecutor(const Graph& graph) : graph_(graph), host_(graph.tensors.size()) {}

  Status Build(int num_threads);

  float* buffer(int tensor) override {
    CHECK(tensor >= 0 && tensor < static_cast<int>(host_.size()) && !host_[tensor].empty())
        << "tensor " << tensor << " has no host buffer";
    return host_[tensor].data();
  }

  Status Invoke() override;

 private:
  Status BuildSegment(size_t begin, size_t end);
  Status DefineOp(xnn_subgraph_t subgraph, const Op& op, size_t index,
                  const std::vector<uint32_t>& ids);
  const float* HostInput(int t) const {
    return graph_.tensors[t].is_constant ? graph_.tensors[t].data.data() : host_[t].data();
  }

  const Graph& graph_;
  std::vector<std::vector<float>> host_;  // Per tensor: host memory where a step boundary needs it.
  std::vector<std::vector<float>> zero_biases_;
  std::unique_ptr<pthreadpool, ThreadpoolDeleter> threadpool_;
  std::vector<Step> steps_;
};

Status XnnpackExecutor::Build(int num_threads) {
  VNECT_RETURN_IF_ERROR(InitializeXnnpack());
  if (num_threads > 1) {
    threadpool_.reset(pthreadpool_create(static_cast<size_t>(num_threads)));
    if (!threadpool_)
      return InternalError("cannot create a pool of " + std::to_string(num_threads) + " threads");
  }
  // Segment of every op: runs of XNNPACK ops share one, each host op has its own.
  const size_t num_ops = graph_.ops.size();
  std::vector<int> segment(num_ops);
  int current = -1;
  for (size_t i = 0; i < num_ops; ++i) {
    const bool host = RunsOnHost(graph_.ops[i].type);
    if (host || i == 0 || RunsOnHost(graph_.ops[i - 1].type)) ++current;
    segment[i] = current;
  }
  // A tensor lives in host memory if it is a graph input/output, crosses a segment boundary, or is
  // never used: XNNPACK gives an unused internal value no memory and then asserts when it sets up
  // the op that writes it (found by the fuzzer).
  std::vector<int> producer(graph_.tensors.size(), -1);
  std::vector<bool> needs_host(graph_.tensors.size(), false);
  std::vector<bool> consumed(graph_.tensors.size(), false);
  for (const Op& op : graph_.ops) {
    for (int t : op.inputs) {
      if (t >= 0) consumed[t] = true;
    }
  }
  for (int t : graph_.inputs) needs_host[t] = true;
  for (int t : graph_.outputs) needs_host[t] = true;
  for (size_t i = 0; i < num_ops; ++i) {
    const Op& op = graph_.ops[i];
    for (int t : op.inputs) {
      if (t < 0 || graph_.tensors[t].is_constant) continue;
      if (producer[t] != segment[i] || RunsOnHost(op.type)) needs_host[t] = true;
    }
    for (int t : op.outputs) {
      producer[t] = segment[i];
      if (RunsOnHost(op.type) || !consumed[t]) needs_host[t] = true;
    }
  }
  for (size_t t = 0; t < graph_.tensors.size(); ++t) {
    if (needs_host[t]) host_[t].resize(graph_.tensors[t].num_elements());
  }
  for (size_t begin = 0; begin < num_ops;) {
    size_t end = begin + 1;
    while (end < num_ops && segment[end] == segment[begin]) ++end;
    if (RunsOnHost(graph_.ops[begin].type)) {
      steps_.push_back(Step{nullptr, static_cast<int>(begin)});
    } else {
      VNECT_RETURN_IF_ERROR(BuildSegment(begin, end));
    }
    begin = end;
  }
  return OkStatus();
}

Status XnnpackExecutor::BuildSegment(size_t begin, size_t end) {
  const uint32_t num_tensors = static_cast<uint32_t>(graph_.tensors.size());
  xnn_subgraph_t raw_subgraph = nullptr;
  VNECT_RETURN_IF_ERROR(
      XnnStatus(xnn_create_subgraph(num_tensors, 0, &raw_subgraph), "a subgraph"));
  std::unique_ptr<xnn_subgraph, SubgraphDeleter> subgraph(raw_subgraph);

  std::vector<bool> produced_here(num_tensors, false);
  for (size_t i = begin; i < end; ++i) {
    for (int t : graph_.ops[i].outputs) produced_here[t] = true;
  }
  std::vector<uint32_t> ids(num_tensors, XNN_INVALID_VALUE_ID);
  std::vector<xnn_external_value> externals;
  auto define = [&](int t) -> Status {
    if (t < 0 || ids[t] != XNN_INVALID_VALUE_ID) return OkStatus();
    const Tensor& tensor = graph_.tensors[t];
    std::vector<size_t> dims(tensor.shape.begin(), tensor.shape.end());
    const void* data = tensor.is_constant ? tensor.data.data() : nullptr;
    uint32_t external_id = XNN_INVALID_VALUE_ID;
    uint32_t flags = 0;
    if (!tensor.is_constant && !host_[t].empty()) {
      external_id = static_cast<uint32_t>(t);
      flags = produced_here[t] ? XNN_VALUE_FLAG_EXTERNAL_OUTPUT : XNN_VALUE_FLAG_EXTERNAL_INPUT;
      externals.push_back({external_id, host_[t].data()});
    }
    return XnnStatus(xnn_define_tensor_value(subgraph.get(), xnn_datatype_fp32, dims.size(),
                                             dims.data(), data, external_id, flags, &ids[t]),
                     "tensor '" + tensor.name + "'");
  };
  for (size_t i = begin; i < end; ++i) {
    const Op& op = graph_.ops[i];
    for (int t : op.inputs) VNECT_RETURN_IF_ERROR(define(t));
    for (int t : op.outputs) VNECT_RETURN_IF_ERROR(define(t));
    VNECT_RETURN_IF_ERROR(DefineOp(subgraph.get(), op, i, ids));
  }
  xnn_runtime_t runtime = nullptr;
  // Workers yield after the last op so they do not spin on cores the rest of the frame needs.
  const uint32_t flags = threadpool_ ? XNN_FLAG_YIELD_WORKERS : 0;
  VNECT_RETURN_IF_ERROR(XnnStatus(
      xnn_create_runtime_v2(subgraph.get(), threadpool_.get(), flags, &runtime), "the runtime"));
  Step step;
  step.runtime.reset(runtime);
  VNECT_RETURN_IF_ERROR(XnnStatus(xnn_setup_runtime(runtime, externals.size(), externals.data()),
                                  "the runtime's external tensors"));
  steps_.push_back(std::move(step));
  return OkStatus();
}

Status XnnpackExecutor::DefineOp(xnn_subgraph_t subgraph, const Op& op, size_t index,
                                 const std::vector<uint32_t>& ids) {
  const std::string what =
      std::string("op ") + std::to_string(index) + " (" + OpTypeName(op.type) + ")";
  const std::vector<int>& in = graph_.tensors[op.inputs[0]].shape;
  const std::vector<int>& out = graph_.tensors[op.outputs[0]].shape;
  const uint32_t x = ids[op.inputs[0]];
  const uint32_t y = ids[op.outputs[0]];
  const float lo = ActivationMin(op.activation);
  const float hi = ActivationMax(op.activation);
  switch (op.type) {
    case OpType::kConv2D:
    case OpType::kDepthwiseConv2D: {
      const std::vector<int>& w = graph_.tensors[op.inputs[1]].shape;
      const PaddedDim ph = ComputePadding(op.padding, in[1], w[1], op.stride_h, op.dilation_h);
      const PaddedDim pw = ComputePadding(op.padding, in[2], w[2], op.stride_w, op.dilation_w);
      uint32_t bias = XNN_INVALID_VALUE_ID;
      if (op.inputs.size() > 2 && op.inputs[2] >= 0) {
        bias = ids[op.inputs[2]];
      } else {
        std::vector<float>& zeros = zero_biases_.emplace_back(out[3], 0.0f);
        const size_t dims[1] = {zeros.size()};
        VNECT_RETURN_IF_ERROR(
            XnnStatus(xnn_define_tensor_value(subgraph, xnn_datatype_fp32, 1, dims, zeros.data(),
                                              XNN_INVALID_VALUE_ID, 0, &bias),
                      what + " zero bias"));
      }
      if (op.type == OpType::kConv2D) {
        return XnnStatus(
            xnn_define_convolution_2d(subgraph, ph.before, pw.after, ph.after, pw.before, w[1],
                                      w[2], op.stride_h, op.stride_w, op.dilation_h, op.dilation_w,
                                      1, in[3], w[0], lo, hi, x, ids[op.inputs[1]], bias, y, 0),
            what);
      }
      return XnnStatus(xnn_define_depthwise_convolution_2d(
                           subgraph, ph.before, pw.after, ph.after, pw.before, w[1], w[2],
                           op.stride_h, op.stride_w, op.dilation_h, op.dilation_w,
                           op.depth_multiplier, in[3], lo, hi, x, ids[op.inputs[1]], bias, y, 0),
                       what);
    }
    case OpType::kAdd:
      return XnnStatus(xnn_define_add2(subgraph, lo, hi, x, ids[op.inputs[1]], y, 0), what);
    case OpType::kPad: {
      std::vector<size_t> before(op.pad_before.begin(), op.pad_before.end());
      std::vector<size_t> after(op.pad_after.begin(), op.pad_after.end());
      return XnnStatus(
          xnn_define_static_constant_pad(subgraph, before.data(), after.data(), 0.0f, x, y, 0),
          what);
    }
    case OpType::kMaxPool2D: {
      const PaddedDim ph = ComputePadding(op.padding, in[1], op.filter_h, op.stride_h, 1);
      const PaddedDim pw = ComputePadding(op.padding, in[2], op.filter_w, op.stride_w, 1);
      return XnnStatus(
          xnn_define_max_pooling_2d(subgraph, ph.before, pw.after, ph.after, pw.before, op.filter_h,
                                    op.filter_w, op.stride_h, op.stride_w, 1, 1, lo, hi, x, y, 0),
          what);
    }
    case OpType::kResizeBilinear: {
      // XNNPACK's default is half-pixel centres; legacy mode is TF's neither-flag case.
      const uint32_t flags = op.align_corners        ? XNN_FLAG_ALIGN_CORNERS
                             : op.half_pixel_centers ? 0
                                                     : XNN_FLAG_TENSORFLOW_LEGACY_MODE;
      return XnnStatus(xnn_define_static_resize_bilinear_2d(subgraph, out[1], out[2], x, y, flags),
                       what);
    }
    case OpType::kReshape: {
      std::vector<size_t> dims(out.begin(), out.end());
      return XnnStatus(xnn_define_static_reshape(subgraph, dims.size(), dims.data(), x, y, 0),
                       what);
    }
    case OpType::kLogistic:
      return XnnStatus(xnn_define_sigmoid(subgraph, x, y, 0), what);
    case OpType::kDepthToSpace:
      return XnnStatus(xnn_define_depth_to_space(subgraph, x, y, op.block_size, 0), what);
    case OpType::kFullyConnected: {
      // Inputs of another rank are rows of their last dimension, as in TFLite.
      const uint32_t flags = in.size() == 2 ? 0 : XNN_FLAG_TENSORFLOW_RESHAPE_2D;
      const uint32_t bias =
          op.inputs.size() > 2 && op.inputs[2] >= 0 ? ids[op.inputs[2]] : XNN_INVALID_VALUE_ID;
      return XnnStatus(
          xnn_define_fully_connected(subgraph, lo, hi, x, ids[op.inputs[1]], bias, y, flags),
          what);
    }
    case OpType::kMean: {
      // XNNPACK's global average pooling writes [N, 1, 1, C]; a [N, C] output is a reshape of it.
      if (out.size() == 4) {
        return XnnStatus(xnn_define_global_average_pooling_2d(subgraph, lo, hi, x, y, 0), what);
      }
      const size_t pooled_dims[4] = {static_cast<size_t>(in[0]), 1, 1, static_cast<size_t>(in[3])};
      uint32_t pooled = XNN_INVALID_VALUE_ID;
      VNECT_RETURN_IF_ERROR(XnnStatus(
          xnn_define_tensor_value(subgraph, xnn_datatype_fp32, 4, pooled_dims, nullptr,
                                  XNN_INVALID_VALUE_ID, 0, &pooled),
          what + " pooled value"));
      VNECT_RETURN_IF_ERROR(
          XnnStatus(xnn_define_global_average_pooling_2d(subgraph, lo, hi, x, pooled, 0), what));
      const size_t out_dims[2] = {static_cast<size_t>(out[0]), static_cast<size_t>(out[1])};
      return XnnStatus(xnn_define_static_reshape(subgraph, 2, out_dims, pooled, y, 0), what);
    }
    case OpType::kPrelu: {
      // XNNPACK wants the slope as a [C] vector; the model's [1, 1, C] holds the same values.
      const Tensor& alpha = graph_.tensors[op.inputs[1]];
      const size_t slope_dims[1] = {alpha.data.size()};
      uint32_t slope = XNN_INVALID_VALUE_ID;
      VNECT_RETURN_IF_ERROR(XnnStatus(
          xnn_define_tensor_value(subgraph, xnn_datatype_fp32, 1, slope_dims, alpha.data.data(),
                                  XNN_INVALID_VALUE_ID, 0, &slope),
          what + " slope"));
      return XnnStatus(xnn_define_prelu(subgraph, x, slope, y, 0), what);
    }
    case OpType::kConcatenation:
    case OpType::kStridedSlice:
      break;
  }
  return InternalError(what + " cannot run on XNNPACK");
}

Status XnnpackExecutor::Invoke() {
  std::vector<const float*> inputs;
  for (const Step& step : steps_) {
    if (step.runtime) {
      VNECT_RETURN_IF_ERROR(XnnStatus(xnn_invoke_runtime(step.runtime.get()), "invocation"));
      continue;
    }
    const Op& op = graph_.ops[step.host_op];
    inputs.clear();
    for (int t : op.inputs) inputs.push_back(HostInput(t));
    RunReferenceOp<float>(graph_, op, inputs, host_[op.outputs[0]].data());
  }
  return OkStatus();
}

}  // namespace

StatusOr<std::unique_ptr<Executor>> CreateXnnpackExecutor(const Graph& graph, int num_threads) {
  auto executor = std::make_unique<XnnpackExecutor>(graph);
  VNECT_RETURN_IF_ERROR(executor->Build(num_threads));
  return std::unique_ptr<Executor>(std::move(executor));
}

}  // namespace vnect::infer
