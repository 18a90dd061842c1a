#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vnect/core/status.h"

namespace vnect::infer {

// The float32 dataflow graph both backends run: what is left of a TFLite model once its fp16 and
// sparse weights are decoded (DEQUANTIZE and DENSIFY are folded away at load) and its int
// parameter tensors are read into the ops. Tensor indices are the TFLite file's, so names and
// error messages match the model.

enum class OpType {
  kConv2D,
  kDepthwiseConv2D,
  kAdd,
  kPad,
  kMaxPool2D,
  kResizeBilinear,
  kReshape,
  kLogistic,
  kDepthToSpace,
  kConcatenation,
  kFullyConnected,
  kMean,
  kPrelu,
  kStridedSlice,
};
const char* OpTypeName(OpType type);

enum class Padding { kSame, kValid };

// Fused activation, applied as a clamp to [min, max].
enum class Activation { kNone, kRelu, kReluN1To1, kRelu6 };
float ActivationMin(Activation activation);
float ActivationMax(Activation activation);

struct Tensor {
  std::string name;
  std::vector<int> shape;   // NHWC for images; every dimension >= 1.
  std::vector<float> data;  // The values of a constant (weights); empty for activations.
  bool is_constant = false;
  size_t num_elements() const;
};

// One op. Only the fields its type uses are meaningful; the rest keep their defaults.
struct Op {
  OpType type = OpType::kAdd;
  std::vector<int> inputs;   // Tensor indices; -1 for an absent optional input (a conv's bias).
  std::vector<int> outputs;  // Tensor indices.
  Activation activation = Activation::kNone;  // Conv, depthwise, add, max pool, concatenation,
                                              // fully connected.
  Padding padding = Padding::kValid;          // Conv, depthwise, max pool.
  int stride_h = 1, stride_w = 1;             // Conv, depthwise, max pool.
  int dilation_h = 1, dilation_w = 1;         // Conv, depthwise.
  int filter_h = 1, filter_w = 1;             // Max pool window.
  int depth_multiplier = 1;                   // Depthwise.
  std::vector<int> pad_before, pad_after;     // Pad: elements per dimension.
  bool align_corners = false;                 // Resize bilinear.
  bool half_pixel_centers = false;            // Resize bilinear.
  int block_size = 1;                         // Depth to space.
  int axis = 0;                               // Concatenation, normalised to [0, rank).
  // Strided slice: output element i of dimension d is input element begin[d] + i * stride[d]
  // (the output shape gives the count; begin normalised to [0, dim), strides >= 1).
  std::vector<int> slice_begin, slice_stride;
};
// Fully connected: inputs x (any rank; rows of its last dimension), weights [outputs, inputs]
// constant, optional bias [outputs]; output [rows, outputs].
// Mean: the average over the spatial dimensions (1, 2) of an NHWC tensor; output [N, C] or
// [N, 1, 1, C] (the same values either way).
// Prelu: x where x >= 0, else alpha * x; alpha is a constant [1, ..., 1, C] per channel.

struct Graph {
  std::vector<Tensor> tensors;
  std::vector<Op> ops;  // In execution order: every input is a constant, a graph input or the
                        // output of an earlier op.
  std::vector<int> inputs;
  std::vector<int> outputs;
};

// Checks that the used tensors' shapes are sane and together within kMaxGraphElements, every op's
// arity, input shapes, constant weights and parameters, and that its declared output shape is the
// one its inputs imply; checks the execution order. kDataLoss naming the op and tensor on failure.
// Both backends rely on a graph that passed this.
Status ValidateGraph(const Graph& graph);

// Upper bound on the floats all tensors of a graph hold together (weights and activations, 1 GiB):
// more is a hostile file, not a model, and is refused before it is allocated.
inline constexpr size_t kMaxGraphElements = size_t{1} << 28;

// Element count of `shape`, or kDataLoss when a dimension is below 1, the rank above 6 or the
// count implausibly large (over 2^26): the guard before allocating anything a file describes.
StatusOr<size_t> CheckedNumElements(const std::vector<int>& shape);
std::string ShapeString(const std::vector<int>& shape);

// TF's padding for one spatial dimension: output size and the padding before and after it
// (SAME can be uneven: the extra element goes after, as in TF).
struct PaddedDim {
  int output = 0;
  int before = 0;
  int after = 0;
};
PaddedDim ComputePadding(Padding padding, int input, int filter, int stride, int dilation);

}  // namespace vnect::infer
