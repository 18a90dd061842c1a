#include "vnect/infer/graph.h"

#include <algorithm>
#include <limits>

namespace vnect::infer {
namespace {

// Larger tensors are not in any model this engine is for; the cap keeps a hostile shape from
// turning into a multi-gigabyte allocation.
constexpr int64_t kMaxTensorElements = int64_t{1} << 26;
constexpr int kMaxRank = 6;
// Strides, dilations and windows beyond this are corrupt fields, not real models.
constexpr int kMaxWindowParameter = 1 << 12;

}  // namespace

std::string ShapeString(const std::vector<int>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? "," : "") + std::to_string(shape[i]);
  return s + "]";
}

namespace {

class OpChecker {
 public:
  OpChecker(const Graph& graph, size_t index, const Op& op)
      : graph_(graph),
        op_(op),
        where_("op " + std::to_string(index) + " (" + OpTypeName(op.type) + ")") {}

  Status Error(const std::string& message) const { return DataLossError(where_ + ": " + message); }

  Status Arity(size_t min_inputs, size_t max_inputs) const {
    if (op_.inputs.size() < min_inputs || op_.inputs.size() > max_inputs) {
      return Error("has " + std::to_string(op_.inputs.size()) + " inputs, expected " +
                   std::to_string(min_inputs) +
                   (max_inputs == min_inputs ? "" : " to " + std::to_string(max_inputs)));
    }
    if (op_.outputs.size() != 1) {
      return Error("has " + std::to_string(op_.outputs.size()) + " outputs, expected 1");
    }
    for (size_t i = 0; i < op_.inputs.size(); ++i) {
      if (op_.inputs[i] == -1 && i == 2 && HasBias()) continue;  // Absent bias.
      if (op_.inputs[i] < 0) return Error("input " + std::to_string(i) + " is absent");
    }
    return OkStatus();
  }

  const Tensor& In(size_t i) const { return graph_.tensors[op_.inputs[i]]; }
  const Tensor& Out() const { return graph_.tensors[op_.outputs[0]]; }

  Status Rank(size_t i, size_t rank) const {
    if (In(i).shape.size() != rank) {
      return Error("input '" + In(i).name + "' has shape " + ShapeString(In(i).shape) +
                   ", expected rank " + std::to_string(rank));
    }
    return OkStatus();
  }

  Status Constant(size_t i) const {
    if (!In(i).is_constant) return Error("input '" + In(i).name + "' must be a constant");
    return OkStatus();
  }

  Status Positive(int value, const char* field) const {
    if (value < 1 || value > kMaxWindowParameter) {
      return Error(std::string(field) + " = " + std::to_string(value) + " is out of range");
    }
    return OkStatus();
  }

  Status OutputShape(const std::vector<int>& expected) const {
    if (Out().shape != expected) {
      return Error("output '" + Out().name + "' has shape " + ShapeString(Out().shape) +
                   " but its inputs give " + ShapeString(expected));
    }
    return OkStatus();
  }

  bool IsConvolution() const {
    return op_.type == OpType::kConv2D || op_.type == OpType::kDepthwiseConv2D;
  }
  bool HasBias() const { return IsConvolution() || op_.type == OpType::kFullyConnected; }

  Status Check() const;

 private:
  Status CheckConvolution() const;
  Status CheckFullyConnected() const;
  Status CheckMean() const;
  Status CheckPrelu() const;
  Status CheckStridedSlice() const;
  Status CheckWindow(int input_h, int input_w, int filter_h, int filter_w, int dilation_h,
                     int dilation_w, std::vector<int>* output) const;

  const Graph& graph_;
  const Op& op_;
  std::string where_;
};

Status OpChecker::CheckWindow(int input_h, int input_w, int filter_h, int filter_w, int dilation_h,
                              int dilation_w, std::vector<int>* output) const {
  VNECT_RETURN_IF_ERROR(Positive(op_.stride_h, "stride_h"));
  VNECT_RETURN_IF_ERROR(Positive(op_.stride_w, "stride_w"));
  VNECT_RETURN_IF_ERROR(Positive(dilation_h, "dilation_h"));
  VNECT_RETURN_IF_ERROR(Positive(dilation_w, "dilation_w"));
  VNECT_RETURN_IF_ERROR(Positive(filter_h, "filter height"));
  VNECT_RETURN_IF_ERROR(Positive(filter_w, "filter width"));
  const PaddedDim h = ComputePadding(op_.padding, input_h, filter_h, op_.stride_h, dilation_h);
  const PaddedDim w = ComputePadding(op_.padding, input_w, filter_w, op_.stride_w, dilation_w);
  if (h.output < 1 || w.output < 1) return Error("filter is larger than its input");
  (*output)[1] = h.output;
  (*output)[2] = w.output;
  return OkStatus();
}

Status OpChecker::CheckConvolution() const {
  VNECT_RETURN_IF_ERROR(Arity(2, 3));
  VNECT_RETURN_IF_ERROR(Rank(0, 4));
  VNECT_RETURN_IF_ERROR(Rank(1, 4));
  VNECT_RETURN_IF_ERROR(Constant(1));
  const std::vector<int>& x = In(0).shape;
  const std::vector<int>& w = In(1).shape;
  int output_channels = 0;
  if (op_.type == OpType::kConv2D) {
    if (w[3] != x[3]) {
      return Error("filter " + ShapeString(w) + " does not match " + std::to_string(x[3]) +
                   " input channels");
    }
    output_channels = w[0];
  } else {
    if (w[0] != 1 || w[3] != x[3] * op_.depth_multiplier) {
      return Error("depthwise filter " + ShapeString(w) + " does not match " +
                   std::to_string(x[3]) + " input channels times depth multiplier " +
                   std::to_string(op_.depth_multiplier));
    }
    output_channels = w[3];
  }
  if (op_.inputs.size() == 3 && op_.inputs[2] >= 0) {
    VNECT_RETURN_IF_ERROR(Constant(2));
    if (In(2).shape != std::vector<int>{output_channels}) {
      return Error("bias has shape " + ShapeString(In(2).shape) + ", expected [" +
                   std::to_string(output_channels) + "]");
    }
  }
  std::vector<int> expected = {x[0], 0, 0, output_channels};
  VNECT_RETURN_IF_ERROR(
      CheckWindow(x[1], x[2], w[1], w[2], op_.dilation_h, op_.dilation_w, &expected));
  return OutputShape(expected);
}

Status OpChecker::CheckFullyConnected() const {
  VNECT_RETURN_IF_ERROR(Arity(2, 3));
  VNECT_RETURN_IF_ERROR(Rank(1, 2));
  VNECT_RETURN_IF_ERROR(Constant(1));
  const std::vector<int>& x = In(0).shape;
  const std::vector<int>& w = In(1).shape;
  if (x.empty() || x.back() != w[1]) {
    return Error("weights " + ShapeString(w) + " do not match input " + ShapeString(x));
  }
  if (op_.inputs.size() == 3 && op_.inputs[2] >= 0) {
    VNECT_RETURN_IF_ERROR(Constant(2));
    if (In(2).shape != std::vector<int>{w[0]}) {
      return Error("bias has shape " + ShapeString(In(2).shape) + ", expected [" +
                   std::to_string(w[0]) + "]");
    }
  }
  return OutputShape({static_cast<int>(In(0).num_elements() / w[1]), w[0]});
}

Status OpChecker::CheckMean() const {
  VNECT_RETURN_IF_ERROR(Arity(1, 1));
  VNECT_RETURN_IF_ERROR(Rank(0, 4));
  const std::vector<int>& x = In(0).shape;
  if (Out().shape == std::vector<int>{x[0], 1, 1, x[3]}) return OkStatus();
  return OutputShape({x[0], x[3]});
}

Status OpChecker::CheckPrelu() const {
  VNECT_RETURN_IF_ERROR(Arity(2, 2));
  VNECT_RETURN_IF_ERROR(Rank(0, 4));
  VNECT_RETURN_IF_ERROR(Constant(1));
  const std::vector<int>& x = In(0).shape;
  const std::vector<int>& alpha = In(1).shape;
  const bool per_channel =
      !alpha.empty() && alpha.size() <= x.size() && alpha.back() == x.back() &&
      std::all_of(alpha.begin(), alpha.end() - 1, [](int d) { return d == 1; });
  if (!per_channel) {
    return Error("alpha " + ShapeString(alpha) + " is not one value per channel of " +
                 ShapeString(x));
  }
  return OutputShape(x);
}

Status OpChecker::CheckStridedSlice() const {
  VNECT_RETURN_IF_ERROR(Arity(1, 1));
  const std::vector<int>& x = In(0).shape;
  const std::vector<int>& y = Out().shape;
  if (op_.slice_begin.size() != x.size() || op_.slice_stride.size() != x.size() ||
      y.size() != x.size()) {
    return Error("slice of " + ShapeString(x) + " to " + ShapeString(y) +
                 " does not have one begin and stride per dimension");
  }
  for (size_t d = 0; d < x.size(); ++d) {
    const int begin = op_.slice_begin[d];
    const int stride = op_.slice_stride[d];
    if (begin < 0 || begin >= x[d] || stride < 1 || stride > kMaxWindowParameter ||
        begin + static_cast<int64_t>(y[d] - 1) * stride >= x[d]) {
      return Error("slice of dimension " + std::to_string(d) + " (begin " +
                   std::to_string(begin) + ", stride " + std::to_string(stride) + ", " +
                   std::to_string(y[d]) + " elements) leaves " + ShapeString(x));
    }
  }
  return OkStatus();
}

Status OpChecker::Check() const {
  switch (op_.type) {
    case OpType::kConv2D:
    case OpType::kDepthwiseConv2D:
      return CheckConvolution();
    case OpType::kAdd: {
      VNECT_RETURN_IF_ERROR(Arity(2, 2));
      const std::vector<int>& a = In(0).shape;
      const std::vector<int>& b = In(1).shape;
      std::vector<int> expected(std::max(a.size(), b.size()));
      for (size_t i = 0; i < expected.size(); ++i) {
        const int da = i < expected.size() - a.size() ? 1 : a[i - (expected.size() - a.size())];
        const int db = i < expected.size() - b.size() ? 1 : b[i - (expected.size() - b.size())];
        if (da != db && da != 1 && db != 1) {
          return Error("cannot broadcast " + ShapeString(a) + " with " + ShapeString(b));
        }
        expected[i] = std::max(da, db);
      }
      return OutputShape(expected);
    }
    case OpType::kPad: {
      VNECT_RETURN_IF_ERROR(Arity(1, 1));
      const std::vector<int>& x = In(0).shape;
      if (op_.pad_before.size() != x.size() || op_.pad_after.size() != x.size()) {
        return Error("paddings do not have one row per dimension of " + ShapeString(x));
      }
      std::vector<int> expected = x;
      for (size_t i = 0; i < x.size(); ++i) {
        if (op_.pad_before[i] < 0 || op_.pad_after[i] < 0 ||
            op_.pad_before[i] > kMaxWindowParameter || op_.pad_after[i] > kMaxWindowParameter) {
          return Error("padding of dimension " + std::to_string(i) + " is out of range");
        }
        expected[i] += op_.pad_before[i] + op_.pad_after[i];
      }
      return OutputShape(expected);
    }
    case OpType::kMaxPool2D: {
      VNECT_RETURN_IF_ERROR(Arity(1, 1));
      VNECT_RETURN_IF_ERROR(Rank(0, 4));
      const std::vector<int>& x = In(0).shape;
      std::vector<int> expected = {x[0], 0, 0, x[3]};
      VNECT_RETURN_IF_ERROR(CheckWindow(x[1], x[2], op_.filter_h, op_.filter_w, 1, 1, &expected));
      return OutputShape(expected);
    }
    case OpType::kResizeBilinear: {
      VNECT_RETURN_IF_ERROR(Arity(1, 1));
      VNECT_RETURN_IF_ERROR(Rank(0, 4));
      if (op_.align_corners && op_.half_pixel_centers) {
        return Error("align_corners and half_pixel_centers are both set");
      }
      const std::vector<int>& x = In(0).shape;
      if (Out().shape.size() != 4) return Error("output is not 4-D");
      return OutputShape({x[0], Out().shape[1], Out().shape[2], x[3]});
    }
    case OpType::kReshape:
      VNECT_RETURN_IF_ERROR(Arity(1, 1));
      if (In(0).num_elements() != Out().num_elements()) {
        return Error("reshape from " + ShapeString(In(0).shape) + " to " +
                     ShapeString(Out().shape) + " changes the element count");
      }
      return OkStatus();
    case OpType::kLogistic:
      VNECT_RETURN_IF_ERROR(Arity(1, 1));
      return OutputShape(In(0).shape);
    case OpType::kDepthToSpace: {
      VNECT_RETURN_IF_ERROR(Arity(1, 1));
      VNECT_RETURN_IF_ERROR(Rank(0, 4));
      VNECT_RETURN_IF_ERROR(Positive(op_.block_size, "block_size"));
      const std::vector<int>& x = In(0).shape;
      const int b = op_.block_size;
      if (x[3] % (b * b) != 0) {
        return Error(std::to_string(x[3]) + " channels do not divide into blocks of " +
                     std::to_string(b) + "x" + std::to_string(b));
      }
      return OutputShape({x[0], x[1] * b, x[2] * b, x[3] / (b * b)});
    }
    case OpType::kConcatenation: {
      VNECT_RETURN_IF_ERROR(Arity(1, 64));
      const std::vector<int>& first = In(0).shape;
      if (op_.axis < 0 || op_.axis >= static_cast<int>(first.size())) {
        return Error("axis " + std::to_string(op_.axis) + " out of range");
      }
      std::vector<int> expected = first;
      expected[op_.axis] = 0;
      for (size_t i = 0; i < op_.inputs.size(); ++i) {
        const std::vector<int>& s = In(i).shape;
        bool same = s.size() == first.size();
        for (size_t d = 0; same && d < s.size(); ++d) {
          same = static_cast<int>(d) == op_.axis || s[d] == first[d];
        }
        if (!same) {
          return Error("input shapes " + ShapeString(first) + " and " + ShapeString(s) +
                       " differ off axis " + std::to_string(op_.axis));
        }
        expected[op_.axis] += s[op_.axis];
      }
      return OutputShape(expected);
    }
    case OpType::kFullyConnected:
      return CheckFullyConnected();
    case OpType::kMean:
      return CheckMean();
    case OpType::kPrelu:
      return CheckPrelu();
    case OpType::kStridedSlice:
      return CheckStridedSlice();
  }
  return Error("unknown op type");
}

}  // namespace

const char* OpTypeName(OpType type) {
  switch (type) {
    case OpType::kConv2D:
      return "CONV_2D";
    case OpType::kDepthwiseConv2D:
      return "DEPTHWISE_CONV_2D";
    case OpType::kAdd:
      return "ADD";
    case OpType::kPad:
      return "PAD";
    case OpType::kMaxPool2D:
      return "MAX_POOL_2D";
    case OpType::kResizeBilinear:
      return "RESIZE_BILINEAR";
    case OpType::kReshape:
      return "RESHAPE";
    case OpType::kLogistic:
      return "LOGISTIC";
    case OpType::kDepthToSpace:
      return "DEPTH_TO_SPACE";
    case OpType::kConcatenation:
      return "CONCATENATION";
    case OpType::kFullyConnected:
      return "FULLY_CONNECTED";
    case OpType::kMean:
      return "MEAN";
    case OpType::kPrelu:
      return "PRELU";
    case OpType::kStridedSlice:
      return "STRIDED_SLICE";
  }
  return "?";
}

float ActivationMin(Activation activation) {
  switch (activation) {
    case Activation::kNone:
      return -std::numeric_limits<float>::infinity();
    case Activation::kRelu:
    case Activation::kRelu6:
      return 0.0f;
    case Activation::kReluN1To1:
      return -1.0f;
  }
  return -std::numeric_limits<float>::infinity();
}

float ActivationMax(Activation activation) {
  switch (activation) {
    case Activation::kNone:
    case Activation::kRelu:
      return std::numeric_limits<float>::infinity();
    case Activation::kRelu6:
      return 6.0f;
    case Activation::kReluN1To1:
      return 1.0f;
  }
  return std::numeric_limits<float>::infinity();
}

size_t Tensor::num_elements() const {
  size_t n = 1;
  for (int d : shape) n *= static_cast<size_t>(d);
  return n;
}

PaddedDim ComputePadding(Padding padding, int input, int filter, int stride, int dilation) {
  const int effective_filter = (filter - 1) * dilation + 1;
  PaddedDim dim;
  if (padding == Padding::kSame) {
    // TF: out = ceil(in / stride); total padding makes the last window fit; floor half before.
    dim.output = (input + stride - 1) / stride;
    const int total = std::max((dim.output - 1) * stride + effective_filter - input, 0);
    dim.before = total / 2;
    dim.after = total - dim.before;
  } else {
    dim.output = input >= effective_filter ? (input - effective_filter) / stride + 1 : 0;
  }
  return dim;
}

StatusOr<size_t> CheckedNumElements(const std::vector<int>& shape) {
  if (shape.size() > kMaxRank) {
    return DataLossError("shape " + ShapeString(shape) + " has more than " +
                         std::to_string(kMaxRank) + " dimensions");
  }
  int64_t elements = 1;
  for (int d : shape) {
    if (d < 1) return DataLossError("shape " + ShapeString(shape) + " has a dimension below 1");
    elements *= d;
    if (elements > kMaxTensorElements) {
      return DataLossError("shape " + ShapeString(shape) + " is implausibly large");
    }
  }
  return static_cast<size_t>(elements);
}

Status ValidateGraph(const Graph& graph) {
  const int num_tensors = static_cast<int>(graph.tensors.size());
  auto in_range = [&](int t) { return t >= 0 && t < num_tensors; };
  // Only the tensors the graph uses must be sane: a model may carry unused int tensors.
  std::vector<bool> used(num_tensors, false);
  for (int t : graph.inputs)
    if (in_range(t)) used[t] = true;
  for (int t : graph.outputs)
    if (in_range(t)) used[t] = true;
  for (const Op& op : graph.ops) {
    for (int t : op.inputs)
      if (in_range(t)) used[t] = true;
    for (int t : op.outputs)
      if (in_range(t)) used[t] = true;
  }
  size_t total_elements = 0;
  for (int t = 0; t < num_tensors; ++t) {
    if (!used[t]) continue;
    const Tensor& tensor = graph.tensors[t];
    const std::string where = "tensor " + std::to_string(t) + " ('" + tensor.name + "')";
    StatusOr<size_t> elements = CheckedNumElements(tensor.shape);
    if (!elements.ok()) return elements.status().WithContext(where);
    total_elements += *elements;
    if (total_elements > kMaxGraphElements) {
      return DataLossError("the tensors up to " + where + " hold more than " +
                           std::to_string(kMaxGraphElements) + " floats together");
    }
    if (tensor.is_constant && tensor.data.size() != *elements) {
      return DataLossError(where + " holds " + std::to_string(tensor.data.size()) +
                           " values for shape " + ShapeString(tensor.shape));
    }
  }
  std::vector<bool> available(num_tensors, false);
  for (int t = 0; t < num_tensors; ++t) available[t] = graph.tensors[t].is_constant;
  for (int t : graph.inputs) {
    if (!in_range(t))
      return DataLossError("graph input index " + std::to_string(t) + " is out of range");
    if (graph.tensors[t].is_constant) {
      return DataLossError("graph input '" + graph.tensors[t].name + "' is a constant");
    }
    available[t] = true;
  }
  for (size_t i = 0; i < graph.ops.size(); ++i) {
    const Op& op = graph.ops[i];
    const std::string where = "op " + std::to_string(i) + " (" + OpTypeName(op.type) + ")";
    for (int t : op.inputs) {
      if (t == -1) continue;
      if (!in_range(t)) {
        return DataLossError(where + ": input tensor index " + std::to_string(t) +
                             " is out of range");
      }
      if (!available[t]) {
        return DataLossError(where + ": input '" + graph.tensors[t].name +
                             "' is not computed before it is used");
      }
    }
    for (int t : op.outputs) {
      if (!in_range(t)) {
        return DataLossError(where + ": output tensor index " + std::to_string(t) +
                             " is out of range");
      }
      if (available[t]) {
        return DataLossError(where + ": output '" + graph.tensors[t].name +
                             "' is a constant, an input or already computed");
      }
    }
    VNECT_RETURN_IF_ERROR(OpChecker(graph, i, op).Check());
    for (int t : op.outputs) available[t] = true;
  }
  for (int t : graph.outputs) {
    if (!in_range(t))
      return DataLossError("graph output index " + std::to_string(t) + " is out of range");
    if (!available[t] || graph.tensors[t].is_constant) {
      return DataLossError("graph output '" + graph.tensors[t].name + "' is never computed");
    }
  }
  return OkStatus();
}

}  // namespace vnect::infer
