#include "vnect/infer/reference_ops.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace vnect::infer {
namespace {

template <typename T>
T Clamp(T x, Activation activation) {
  return std::min(std::max(x, static_cast<T>(ActivationMin(activation))),
                  static_cast<T>(ActivationMax(activation)));
}

// NHWC convolution; `depthwise` selects the [1, KH, KW, C*M] filter layout.
template <typename T>
void Convolution(const Op& op, const std::vector<int>& in, const std::vector<int>& filter,
                 const std::vector<int>& out, const T* x, const T* w, const T* bias, T* y,
                 bool depthwise) {
  const int kh = filter[1], kw = filter[2];
  const PaddedDim ph = ComputePadding(op.padding, in[1], kh, op.stride_h, op.dilation_h);
  const PaddedDim pw = ComputePadding(op.padding, in[2], kw, op.stride_w, op.dilation_w);
  const int in_c = in[3], out_c = out[3];
  for (int n = 0; n < out[0]; ++n) {
    for (int oy = 0; oy < out[1]; ++oy) {
      for (int ox = 0; ox < out[2]; ++ox) {
        for (int oc = 0; oc < out_c; ++oc) {
          T sum = bias ? bias[oc] : 0.0f;
          for (int fy = 0; fy < kh; ++fy) {
            const int iy = oy * op.stride_h - ph.before + fy * op.dilation_h;
            if (iy < 0 || iy >= in[1]) continue;
            for (int fx = 0; fx < kw; ++fx) {
              const int ix = ox * op.stride_w - pw.before + fx * op.dilation_w;
              if (ix < 0 || ix >= in[2]) continue;
              const T* px = x + ((static_cast<size_t>(n) * in[1] + iy) * in[2] + ix) * in_c;
              if (depthwise) {
                sum += px[oc / op.depth_multiplier] * w[(fy * kw + fx) * out_c + oc];
              } else {
                const T* pf = w + ((static_cast<size_t>(oc) * kh + fy) * kw + fx) * in_c;
                for (int ic = 0; ic < in_c; ++ic) sum += px[ic] * pf[ic];
              }
            }
          }
          y[((static_cast<size_t>(n) * out[1] + oy) * out[2] + ox) * out_c + oc] =
              Clamp(sum, op.activation);
        }
      }
    }
  }
}

// Row-major strides of `shape` aligned to the last `rank` dimensions, 0 where it broadcasts.
std::vector<size_t> BroadcastStrides(const std::vector<int>& shape, const std::vector<int>& out) {
  const size_t rank = out.size();
  std::vector<size_t> strides(rank, 0);
  size_t stride = 1;
  for (size_t i = 0; i < shape.size(); ++i) {
    const size_t d = shape.size() - 1 - i;
    const size_t od = rank - 1 - i;
    strides[od] = shape[d] == 1 && out[od] != 1 ? 0 : stride;
    stride *= shape[d];
  }
  return strides;
}

template <typename T>
void Add(const Op& op, const std::vector<int>& a_shape, const std::vector<int>& b_shape,
         const std::vector<int>& out, const T* a, const T* b, T* y) {
  const std::vector<size_t> sa = BroadcastStrides(a_shape, out);
  const std::vector<size_t> sb = BroadcastStrides(b_shape, out);
  const size_t rank = out.size();
  std::vector<int> index(rank, 0);
  size_t total = 1;
  for (int d : out) total *= d;
  for (size_t i = 0; i < total; ++i) {
    size_t ia = 0, ib = 0;
    for (size_t d = 0; d < rank; ++d) {
      ia += index[d] * sa[d];
      ib += index[d] * sb[d];
    }
    y[i] = Clamp(a[ia] + b[ib], op.activation);
    for (size_t d = rank; d-- > 0;) {
      if (++index[d] < out[d]) break;
      index[d] = 0;
    }
  }
}

template <typename T>
void Pad(const Op& op, const std::vector<int>& in, const std::vector<int>& out, const T* x, T* y) {
  size_t total = 1;
  for (int d : out) total *= d;
  std::fill(y, y + total, 0.0f);
  const size_t rank = in.size();
  std::vector<size_t> out_strides(rank, 1);
  for (size_t d = rank; d-- > 1;) out_strides[d - 1] = out_strides[d] * out[d];
  std::vector<int> index(rank, 0);
  size_t in_total = 1;
  for (int d : in) in_total *= d;
  for (size_t i = 0; i < in_total; ++i) {
    size_t o = 0;
    for (size_t d = 0; d < rank; ++d) o += (index[d] + op.pad_before[d]) * out_strides[d];
    y[o] = x[i];
    for (size_t d = rank; d-- > 0;) {
      if (++index[d] < in[d]) break;
      index[d] = 0;
    }
  }
}

template <typename T>
void MaxPool(const Op& op, const std::vector<int>& in, const std::vector<int>& out, const T* x,
             T* y) {
  const PaddedDim ph = ComputePadding(op.padding, in[1], op.filter_h, op.stride_h, 1);
  const PaddedDim pw = ComputePadding(op.padding, in[2], op.filter_w, op.stride_w, 1);
  const int c = in[3];
  for (int n = 0; n < out[0]; ++n) {
    for (int oy = 0; oy < out[1]; ++oy) {
      for (int ox = 0; ox < out[2]; ++ox) {
        for (int ch = 0; ch < c; ++ch) {
          // Padded positions do not take part, as in TF.
          T best = -std::numeric_limits<T>::infinity();
          for (int fy = 0; fy < op.filter_h; ++fy) {
            const int iy = oy * op.stride_h - ph.before + fy;
            if (iy < 0 || iy >= in[1]) continue;
            for (int fx = 0; fx < op.filter_w; ++fx) {
              const int ix = ox * op.stride_w - pw.before + fx;
              if (ix < 0 || ix >= in[2]) continue;
              best =
                  std::max(best, x[((static_cast<size_t>(n) * in[1] + iy) * in[2] + ix) * c + ch]);
            }
          }
          y[((static_cast<size_t>(n) * out[1] + oy) * out[2] + ox) * c + ch] =
              Clamp(best, op.activation);
        }
      }
    }
  }
}

// TF's source coordinate of output index `o`: the lower and upper source indices and the weight
// of the upper one.
template <typename T>
struct Sample {
  int lower, upper;
  T upper_weight;
};
template <typename T>
Sample<T> SourceCoordinate(const Op& op, int o, int in_size, int out_size) {
  T scale = static_cast<T>(in_size) / out_size;
  if (op.align_corners && out_size > 1) scale = static_cast<T>(in_size - 1) / (out_size - 1);
  const T src = op.half_pixel_centers ? (o + 0.5f) * scale - 0.5f : o * scale;
  const T floor = std::floor(src);
  Sample<T> s;
  s.lower = std::max(static_cast<int>(floor), 0);
  s.upper = std::min(static_cast<int>(std::ceil(src)), in_size - 1);
  s.upper_weight = src - static_cast<T>(s.lower);
  if (s.lower == s.upper) s.upper_weight = 0.0f;
  return s;
}

template <typename T>
void ResizeBilinear(const Op& op, const std::vector<int>& in, const std::vector<int>& out,
                    const T* x, T* y) {
  const int c = in[3];
  for (int n = 0; n < out[0]; ++n) {
    for (int oy = 0; oy < out[1]; ++oy) {
      const Sample<T> sy = SourceCoordinate<T>(op, oy, in[1], out[1]);
      for (int ox = 0; ox < out[2]; ++ox) {
        const Sample<T> sx = SourceCoordinate<T>(op, ox, in[2], out[2]);
        auto at = [&](int iy, int ix, int ch) {
          return x[((static_cast<size_t>(n) * in[1] + iy) * in[2] + ix) * c + ch];
        };
        for (int ch = 0; ch < c; ++ch) {
          const T top = at(sy.lower, sx.lower, ch) +
                        (at(sy.lower, sx.upper, ch) - at(sy.lower, sx.lower, ch)) * sx.upper_weight;
          const T bottom =
              at(sy.upper, sx.lower, ch) +
              (at(sy.upper, sx.upper, ch) - at(sy.upper, sx.lower, ch)) * sx.upper_weight;
          y[((static_cast<size_t>(n) * out[1] + oy) * out[2] + ox) * c + ch] =
              top + (bottom - top) * sy.upper_weight;
        }
      }
    }
  }
}

template <typename T>
void DepthToSpace(const Op& op, const std::vector<int>& in, const std::vector<int>& out, const T* x,
                  T* y) {
  const int b = op.block_size;
  const int oc = out[3];
  for (int n = 0; n < out[0]; ++n) {
    for (int oy = 0; oy < out[1]; ++oy) {
      for (int ox = 0; ox < out[2]; ++ox) {
        // TF's DCR order: input channel = (block row * b + block column) * oc + c.
        const int iy = oy / b, ix = ox / b;
        const int block = (oy % b) * b + (ox % b);
        const T* src =
            x + ((static_cast<size_t>(n) * in[1] + iy) * in[2] + ix) * in[3] + block * oc;
        std::memcpy(y + ((static_cast<size_t>(n) * out[1] + oy) * out[2] + ox) * oc, src,
                    sizeof(T) * oc);
      }
    }
  }
}

template <typename T>
void Concatenation(const Graph& graph, const Op& op, std::span<const T* const> inputs,
                   const std::vector<int>& out, T* y) {
  size_t outer = 1, inner = 1;
  for (int d = 0; d < op.axis; ++d) outer *= out[d];
  for (size_t d = op.axis + 1; d < out.size(); ++d) inner *= out[d];
  const size_t out_row = static_cast<size_t>(out[op.axis]) * inner;
  size_t offset = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const size_t row = graph.tensors[op.inputs[i]].shape[op.axis] * inner;
    for (size_t o = 0; o < outer; ++o) {
      for (size_t k = 0; k < row; ++k) {
        y[o * out_row + offset + k] = Clamp(inputs[i][o * row + k], op.activation);
      }
    }
    offset += row;
  }
}

template <typename T>
void FullyConnected(const Op& op, const std::vector<int>& w_shape, const std::vector<int>& out,
                    const T* x, const T* w, const T* bias, T* y) {
  const int rows = out[0], outputs = w_shape[0], inputs = w_shape[1];
  for (int r = 0; r < rows; ++r) {
    const T* row = x + static_cast<size_t>(r) * inputs;
    for (int o = 0; o < outputs; ++o) {
      const T* weights = w + static_cast<size_t>(o) * inputs;
      T sum = bias ? bias[o] : 0.0f;
      for (int i = 0; i < inputs; ++i) sum += row[i] * weights[i];
      y[static_cast<size_t>(r) * outputs + o] = Clamp(sum, op.activation);
    }
  }
}

template <typename T>
void SpatialMean(const std::vector<int>& in, const T* x, T* y) {
  const size_t pixels = static_cast<size_t>(in[1]) * in[2];
  const int c = in[3];
  for (int n = 0; n < in[0]; ++n) {
    for (int ch = 0; ch < c; ++ch) {
      T sum = 0.0f;
      for (size_t p = 0; p < pixels; ++p) sum += x[(n * pixels + p) * c + ch];
      y[static_cast<size_t>(n) * c + ch] = sum / static_cast<T>(pixels);
    }
  }
}

template <typename T>
void Prelu(const std::vector<int>& in, const T* x, const T* alpha, T* y) {
  const int c = in.back();
  size_t total = 1;
  for (int d : in) total *= d;
  for (size_t i = 0; i < total; ++i) y[i] = x[i] >= 0 ? x[i] : alpha[i % c] * x[i];
}

template <typename T>
void StridedSlice(const Op& op, const std::vector<int>& in, const std::vector<int>& out,
                  const T* x, T* y) {
  const size_t rank = in.size();
  std::vector<size_t> in_strides(rank, 1);
  for (size_t d = rank; d-- > 1;) in_strides[d - 1] = in_strides[d] * in[d];
  std::vector<int> index(rank, 0);
  size_t total = 1;
  for (int d : out) total *= d;
  for (size_t i = 0; i < total; ++i) {
    size_t source = 0;
    for (size_t d = 0; d < rank; ++d) {
      source += (op.slice_begin[d] + static_cast<size_t>(index[d]) * op.slice_stride[d]) *
                in_strides[d];
    }
    y[i] = x[source];
    for (size_t d = rank; d-- > 0;) {
      if (++index[d] < out[d]) break;
      index[d] = 0;
    }
  }
}

}  // namespace

template <typename T>
void RunReferenceOp(const Graph& graph, const Op& op, std::span<const T* const> inputs, T* output) {
  const std::vector<int>& in = graph.tensors[op.inputs[0]].shape;
  const Tensor& out_tensor = graph.tensors[op.outputs[0]];
  const std::vector<int>& out = out_tensor.shape;
  switch (op.type) {
    case OpType::kConv2D:
    case OpType::kDepthwiseConv2D:
      Convolution(op, in, graph.tensors[op.inputs[1]].shape, out, inputs[0], inputs[1],
                  inputs.size() > 2 ? inputs[2] : nullptr, output,
                  op.type == OpType::kDepthwiseConv2D);
      return;
    case OpType::kAdd:
      Add(op, in, graph.tensors[op.inputs[1]].shape, out, inputs[0], inputs[1], output);
      return;
    case OpType::kPad:
      Pad(op, in, out, inputs[0], output);
      return;
    case OpType::kMaxPool2D:
      MaxPool(op, in, out, inputs[0], output);
      return;
    case OpType::kResizeBilinear:
      ResizeBilinear(op, in, out, inputs[0], output);
      return;
    case OpType::kReshape:
      std::memcpy(output, inputs[0], sizeof(T) * out_tensor.num_elements());
      return;
    case OpType::kLogistic:
      for (size_t i = 0; i < out_tensor.num_elements(); ++i) {
        output[i] = 1.0f / (1.0f + std::exp(-inputs[0][i]));
      }
      return;
    case OpType::kDepthToSpace:
      DepthToSpace(op, in, out, inputs[0], output);
      return;
    case OpType::kConcatenation:
      Concatenation(graph, op, inputs, out, output);
      return;
    case OpType::kFullyConnected:
      FullyConnected(op, graph.tensors[op.inputs[1]].shape, out, inputs[0], inputs[1],
                     inputs.size() > 2 ? inputs[2] : nullptr, output);
      return;
    case OpType::kMean:
      SpatialMean(in, inputs[0], output);
      return;
    case OpType::kPrelu:
      Prelu(in, inputs[0], inputs[1], output);
      return;
    case OpType::kStridedSlice:
      StridedSlice(op, in, out, inputs[0], output);
      return;
  }
  LOG(FATAL) << "unknown op type";
}

template void RunReferenceOp<float>(const Graph&, const Op&, std::span<const float* const>, float*);
template void RunReferenceOp<double>(const Graph&, const Op&, std::span<const double* const>,
                                     double*);

}  // namespace vnect::infer
