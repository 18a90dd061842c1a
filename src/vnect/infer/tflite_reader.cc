#include "vnect/infer/tflite_reader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>

#include "vnect/infer/flatbuffer_reader.h"

namespace vnect::infer {
namespace {

// Field ids of the TFLite schema subset read here (tensorflow/lite/schema/schema.fbs, version 3).
// A union occupies two ids: its type, then its value.
namespace model_field {
constexpr int kVersion = 0, kOperatorCodes = 1, kSubgraphs = 2, kDescription = 3, kBuffers = 4;
}
namespace opcode_field {
constexpr int kDeprecatedBuiltinCode = 0, kCustomCode = 1, kBuiltinCode = 3;
}
namespace subgraph_field {
constexpr int kTensors = 0, kInputs = 1, kOutputs = 2, kOperators = 3;
}
namespace tensor_field {
constexpr int kShape = 0, kType = 1, kBuffer = 2, kName = 3, kSparsity = 6;
}
namespace operator_field {
constexpr int kOpcodeIndex = 0, kInputs = 1, kOutputs = 2, kOptionsType = 3, kOptions = 4;
}
namespace buffer_field {
constexpr int kData = 0, kOffset = 1, kSize = 2;
}
namespace sparsity_field {
constexpr int kTraversalOrder = 0, kBlockMap = 1, kDimMetadata = 2;
}
namespace dim_field {
constexpr int kFormat = 0, kDenseSize = 1, kSegmentsType = 2, kSegments = 3, kIndicesType = 4,
              kIndices = 5;
}

// BuiltinOperator codes of the ops the engine knows.
enum BuiltinCode : int32_t {
  kAdd = 0,
  kConcatenation = 2,
  kConv2D = 3,
  kDepthwiseConv2D = 4,
  kDepthToSpace = 5,
  kDequantize = 6,
  kFullyConnected = 9,
  kLogistic = 14,
  kMaxPool2D = 17,
  kReshape = 22,
  kResizeBilinear = 23,
  kPad = 34,
  kMean = 40,
  kStridedSlice = 45,
  kPrelu = 54,
  kDensify = 124,
};

// BuiltinOptions union tags of those ops' option tables.
enum OptionsType : uint8_t {
  kNoOptions = 0,
  kConv2DOptions = 1,
  kDepthwiseConv2DOptions = 2,
  kPool2DOptions = 5,
  kFullyConnectedOptions = 8,
  kConcatenationOptions = 10,
  kAddOptions = 11,
  kResizeBilinearOptions = 15,
  kReshapeOptions = 17,
  kPadOptions = 22,
  kReducerOptions = 27,
  kStridedSliceOptions = 32,
  kDequantizeOptions = 38,
  kDepthToSpaceOptions = 94,
  kDensifyOptions = 99,
};

enum TensorType : int8_t { kFloat32 = 0, kFloat16 = 1, kInt32 = 2, kInt64 = 4 };

const char* BuiltinName(int32_t code) {
  switch (code) {
    case kAdd:
      return "ADD";
    case kConcatenation:
      return "CONCATENATION";
    case kConv2D:
      return "CONV_2D";
    case kDepthwiseConv2D:
      return "DEPTHWISE_CONV_2D";
    case kDepthToSpace:
      return "DEPTH_TO_SPACE";
    case kDequantize:
      return "DEQUANTIZE";
    case kFullyConnected:
      return "FULLY_CONNECTED";
    case kLogistic:
      return "LOGISTIC";
    case kMaxPool2D:
      return "MAX_POOL_2D";
    case kReshape:
      return "RESHAPE";
    case kResizeBilinear:
      return "RESIZE_BILINEAR";
    case kPad:
      return "PAD";
    case kMean:
      return "MEAN";
    case kStridedSlice:
      return "STRIDED_SLICE";
    case kPrelu:
      return "PRELU";
    case kDensify:
      return "DENSIFY";
    default:
      return nullptr;
  }
}

size_t TypeSize(int8_t type) {
  switch (type) {
    case kFloat32:
      return 4;
    case kFloat16:
      return 2;
    case kInt32:
      return 4;
    case kInt64:
      return 8;
    default:
      return 0;
  }
}

float HalfToFloat(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000) << 16;
  const uint32_t exponent = (h >> 10) & 0x1f;
  const uint32_t mantissa = h & 0x3ff;
  if (exponent == 0) {  // Zero or subnormal: mantissa * 2^-24.
    const float magnitude = std::ldexp(static_cast<float>(mantissa), -24);
    return sign ? -magnitude : magnitude;
  }
  const uint32_t bits = exponent == 0x1f ? sign | 0x7f800000u | (mantissa << 13)
                                         : sign | ((exponent + 112) << 23) | (mantissa << 13);
  return std::bit_cast<float>(bits);
}

struct SparseDimension {
  bool sparse = false;
  int dense_size = 0;
  std::vector<int> segments;
  std::vector<int> indices;
};

struct FileTensor {
  std::string name;
  std::vector<int> shape;
  int8_t type = kFloat32;
  std::span<const uint8_t> data;  // Empty when the tensor has no constant data.
  bool sparse = false;
  std::vector<int> traversal_order;
  std::vector<SparseDimension> sparse_dims;
};

struct FileOp {
  int32_t code = 0;
  std::vector<int> inputs;
  std::vector<int> outputs;
  uint8_t options_type = kNoOptions;
  std::optional<FlatTable> options;
};

std::string TensorLabel(const std::vector<FileTensor>& tensors, int t) {
  return "tensor " + std::to_string(t) + " ('" + tensors[t].name + "')";
}

StatusOr<std::vector<int>> ReadIntVector(const FlatTable& table, int id, const std::string& what) {
  VNECT_ASSIGN_OR_RETURN(FlatVector v, table.Vector(id, 4, what));
  std::vector<int> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = v.Get<int32_t>(i);
  return out;
}

// A SparseIndexVector union (Int32Vector, Uint16Vector or Uint8Vector) as ints.
StatusOr<std::vector<int>> ReadSparseIndexVector(const FlatTable& dim, int type_id, int value_id,
                                                 const std::string& what) {
  VNECT_ASSIGN_OR_RETURN(uint8_t type, dim.Scalar<uint8_t>(type_id, 0, what + " type"));
  VNECT_ASSIGN_OR_RETURN(FlatTable table, dim.Table(value_id, what));
  size_t elem_size = 0;
  switch (type) {
    case 1:
      elem_size = 4;
      break;
    case 2:
      elem_size = 2;
      break;
    case 3:
      elem_size = 1;
      break;
    default:
      return DataLossError(what + ": unknown index vector type " + std::to_string(type));
  }
  VNECT_ASSIGN_OR_RETURN(FlatVector v, table.Vector(0, elem_size, what + " values"));
  std::vector<int> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    out[i] = elem_size == 4   ? v.Get<int32_t>(i)
             : elem_size == 2 ? static_cast<int>(v.Get<uint16_t>(i))
                              : static_cast<int>(v.Get<uint8_t>(i));
  }
  return out;
}

Status ReadSparsity(const FlatTable& sparsity, const std::string& what, FileTensor* tensor) {
  tensor->sparse = true;
  VNECT_ASSIGN_OR_RETURN(
      tensor->traversal_order,
      ReadIntVector(sparsity, sparsity_field::kTraversalOrder, what + " traversal_order"));
  VNECT_ASSIGN_OR_RETURN(FlatVector block_map,
                         sparsity.Vector(sparsity_field::kBlockMap, 4, what + " block_map"));
  if (block_map.size() != 0) {
    return UnimplementedError(what + ": block-sparse weights are not supported");
  }
  VNECT_ASSIGN_OR_RETURN(size_t num_dims,
                         sparsity.TableVectorSize(sparsity_field::kDimMetadata, what));
  for (size_t d = 0; d < num_dims; ++d) {
    const std::string dim_what = what + " dim_metadata " + std::to_string(d);
    VNECT_ASSIGN_OR_RETURN(FlatTable dim,
                           sparsity.TableVectorAt(sparsity_field::kDimMetadata, d, dim_what));
    SparseDimension out;
    VNECT_ASSIGN_OR_RETURN(int8_t format, dim.Scalar<int8_t>(dim_field::kFormat, 0, dim_what));
    VNECT_ASSIGN_OR_RETURN(out.dense_size, dim.Scalar<int32_t>(dim_field::kDenseSize, 0, dim_what));
    if (format == 1) {
      out.sparse = true;
      VNECT_ASSIGN_OR_RETURN(
          out.segments, ReadSparseIndexVector(dim, dim_field::kSegmentsType, dim_field::kSegments,
                                              dim_what + " segments"));
      VNECT_ASSIGN_OR_RETURN(
          out.indices, ReadSparseIndexVector(dim, dim_field::kIndicesType, dim_field::kIndices,
                                             dim_what + " indices"));
    } else if (format != 0) {
      return DataLossError(dim_what + ": unknown format " + std::to_string(format));
    }
    tensor->sparse_dims.push_back(std::move(out));
  }
  return OkStatus();
}

// Decodes a dense constant of type float32 or float16 to fp32.
StatusOr<std::vector<float>> DecodeDense(const FileTensor& tensor, const std::string& what) {
  VNECT_ASSIGN_OR_RETURN(size_t elements, CheckedNumElements(tensor.shape));
  const size_t elem_size = TypeSize(tensor.type);
  if (tensor.type != kFloat32 && tensor.type != kFloat16) {
    return UnimplementedError(what + ": constant of type " + std::to_string(tensor.type) +
                              " where float32 or float16 is needed");
  }
  if (tensor.data.size() != elements * elem_size) {
    return DataLossError(what + ": buffer holds " + std::to_string(tensor.data.size()) +
                         " bytes, its shape " + ShapeString(tensor.shape) + " needs " +
                         std::to_string(elements * elem_size));
  }
  std::vector<float> values(elements);
  for (size_t i = 0; i < elements; ++i) {
    if (tensor.type == kFloat32) {
      std::memcpy(&values[i], tensor.data.data() + 4 * i, 4);
    } else {
      uint16_t h;
      std::memcpy(&h, tensor.data.data() + 2 * i, 2);
      values[i] = HalfToFloat(h);
    }
  }
  return values;
}

// Expands a CSR-sparse constant (TFLite's sparsity format without blocks) to a dense fp32 array.
// The structure is checked level by level before any value is placed, so every index is in range.
StatusOr<std::vector<float>> Densify(const FileTensor& tensor, const std::string& what) {
  VNECT_ASSIGN_OR_RETURN(size_t elements, CheckedNumElements(tensor.shape));
  const size_t rank = tensor.shape.size();
  if (tensor.traversal_order.size() != rank || tensor.sparse_dims.size() != rank) {
    return DataLossError(what + ": sparsity describes " +
                         std::to_string(tensor.traversal_order.size()) + " dimensions for shape " +
                         ShapeString(tensor.shape));
  }
  std::vector<bool> seen(rank, false);
  for (int d : tensor.traversal_order) {
    if (d < 0 || d >= static_cast<int>(rank) || seen[d]) {
      return DataLossError(what + ": traversal_order is not a permutation");
    }
    seen[d] = true;
  }
  // positions[l] = number of entries at traversal level l (level 0 has one, the root).
  std::vector<size_t> positions(rank + 1, 1);
  for (size_t l = 0; l < rank; ++l) {
    const SparseDimension& dim = tensor.sparse_dims[l];
    const int extent = tensor.shape[tensor.traversal_order[l]];
    if (!dim.sparse) {
      if (dim.dense_size != extent) {
        return DataLossError(what + ": dense level " + std::to_string(l) + " has size " +
                             std::to_string(dim.dense_size) + ", its dimension " +
                             std::to_string(extent));
      }
      positions[l + 1] = positions[l] * extent;
      continue;
    }
    if (dim.segments.size() != positions[l] + 1 || dim.segments[0] != 0) {
      return DataLossError(what + ": sparse level " + std::to_string(l) + " has " +
                           std::to_string(dim.segments.size()) + " segment bounds, expected " +
                           std::to_string(positions[l] + 1) + " starting at 0");
    }
    for (size_t p = 0; p < positions[l]; ++p) {
      if (dim.segments[p + 1] < dim.segments[p]) {
        return DataLossError(what + ": segments of level " + std::to_string(l) + " decrease");
      }
      if (dim.segments[p + 1] - dim.segments[p] > extent) {
        return DataLossError(what + ": a segment of level " + std::to_string(l) +
                             " is longer than its dimension");
      }
    }
    positions[l + 1] = static_cast<size_t>(dim.segments.back());
    if (dim.indices.size() != positions[l + 1]) {
      return DataLossError(what + ": level " + std::to_string(l) + " has " +
                           std::to_string(dim.indices.size()) + " indices for " +
                           std::to_string(positions[l + 1]) + " entries");
    }
    for (int index : dim.indices) {
      if (index < 0 || index >= extent) {
        return DataLossError(what + ": sparse index " + std::to_string(index) +
                             " outside its dimension of " + std::to_string(extent));
      }
    }
  }
  FileTensor values_tensor = tensor;
  values_tensor.shape = {static_cast<int>(positions[rank])};
  if (positions[rank] > elements) return DataLossError(what + ": more values than elements");
  VNECT_ASSIGN_OR_RETURN(std::vector<float> values,
                         positions[rank] == 0 ? StatusOr<std::vector<float>>(std::vector<float>())
                                              : DecodeDense(values_tensor, what));
  std::vector<size_t> strides(rank, 1);
  for (size_t d = rank; d-- > 1;) strides[d - 1] = strides[d] * tensor.shape[d];
  std::vector<float> dense(elements, 0.0f);
  // Depth-first walk over the levels; `offset` is the dense offset built so far.
  struct Frame {
    size_t level, position, offset;
  };
  std::vector<Frame> stack = {{0, 0, 0}};
  while (!stack.empty()) {
    const Frame f = stack.back();
    stack.pop_back();
    if (f.level == rank) {
      dense[f.offset] = values[f.position];
      continue;
    }
    const SparseDimension& dim = tensor.sparse_dims[f.level];
    const size_t stride = strides[tensor.traversal_order[f.level]];
    if (!dim.sparse) {
      for (int i = 0; i < dim.dense_size; ++i) {
        stack.push_back({f.level + 1, f.position * dim.dense_size + i, f.offset + i * stride});
      }
    } else {
      for (int j = dim.segments[f.position]; j < dim.segments[f.position + 1]; ++j) {
        stack.push_back({f.level + 1, static_cast<size_t>(j), f.offset + dim.indices[j] * stride});
      }
    }
  }
  return dense;
}

Activation ToActivation(int8_t value, const std::string& what, Status* status) {
  switch (value) {
    case 0:
      return Activation::kNone;
    case 1:
      return Activation::kRelu;
    case 2:
      return Activation::kReluN1To1;
    case 3:
      return Activation::kRelu6;
    default:
      *status = UnimplementedError(what + ": fused activation " + std::to_string(value) +
                                   " is not supported");
      return Activation::kNone;
  }
}

Status ReadPadding(const FlatTable& options, const std::string& what, Op* op) {
  VNECT_ASSIGN_OR_RETURN(int8_t padding, options.Scalar<int8_t>(0, 0, what + " padding"));
  if (padding != 0 && padding != 1) {
    return DataLossError(what + ": unknown padding " + std::to_string(padding));
  }
  op->padding = padding == 0 ? Padding::kSame : Padding::kValid;
  return OkStatus();
}

// Reads an int32/int64 constant (a PAD's paddings, a RESIZE's size) as ints.
StatusOr<std::vector<int64_t>> ReadIntConstant(const FileTensor& tensor, const std::string& what) {
  if (tensor.type != kInt32 && tensor.type != kInt64) {
    return DataLossError(what + ": '" + tensor.name + "' must be an int32 or int64 constant");
  }
  VNECT_ASSIGN_OR_RETURN(size_t elements, CheckedNumElements(tensor.shape));
  const size_t elem_size = TypeSize(tensor.type);
  if (tensor.data.size() != elements * elem_size) {
    return DataLossError(what + ": '" + tensor.name + "' has " +
                         std::to_string(tensor.data.size()) + " bytes for shape " +
                         ShapeString(tensor.shape));
  }
  std::vector<int64_t> values(elements);
  for (size_t i = 0; i < elements; ++i) {
    if (elem_size == 4) {
      int32_t v;
      std::memcpy(&v, tensor.data.data() + 4 * i, 4);
      values[i] = v;
    } else {
      std::memcpy(&values[i], tensor.data.data() + 8 * i, 8);
    }
  }
  return values;
}

class Parser {
 public:
  explicit Parser(std::span<const uint8_t> bytes) : bytes_(bytes) {}
  StatusOr<TfliteModel> Parse();

 private:
  Status ReadBuffers(const FlatTable& model);
  Status ReadTensors(const FlatTable& subgraph);
  Status ReadOps(const FlatTable& model, const FlatTable& subgraph);
  StatusOr<std::vector<int>> ReadIndices(const FlatTable& table, int id, const std::string& what,
                                         bool allow_absent) const;
  Status Lower(const FileOp& file_op, size_t index);
  // Adds up what DEQUANTIZE and DENSIFY will decode, before anything is decoded: a CSR tensor of a
  // few bytes can claim a huge dense shape. Weights stored dense are bounded by the file size.
  Status CheckDecodedSize() const;
  Status LowerOptions(const FileOp& file_op, const std::string& what, Op* op);
  Status LowerMean(const FileOp& file_op, const std::string& what, Op* op);
  Status LowerStridedSlice(const FileOp& file_op, const std::string& what, Op* op);

  std::span<const uint8_t> bytes_;
  std::vector<std::span<const uint8_t>> buffers_;
  std::vector<FileTensor> tensors_;
  std::vector<FileOp> ops_;
  TfliteModel model_;
};

Status Parser::CheckDecodedSize() const {
  size_t total = 0;
  for (size_t i = 0; i < ops_.size(); ++i) {
    const FileOp& op = ops_[i];
    if ((op.code != kDequantize && op.code != kDensify) || op.outputs.size() != 1) continue;
    const std::string what = "operator " + std::to_string(i) + " (" + BuiltinName(op.code) + ")";
    StatusOr<size_t> elements = CheckedNumElements(tensors_[op.outputs[0]].shape);
    if (!elements.ok()) return elements.status().WithContext(what + " output");
    total += *elements;
    if (total > kMaxGraphElements) {
      return DataLossError(what + ": the weights decode to more than " +
                           std::to_string(kMaxGraphElements) + " floats");
    }
  }
  return OkStatus();
}

Status Parser::ReadBuffers(const FlatTable& model) {
  VNECT_ASSIGN_OR_RETURN(size_t count, model.TableVectorSize(model_field::kBuffers, "buffers"));
  buffers_.resize(count);
  for (size_t b = 0; b < count; ++b) {
    const std::string what = "buffer " + std::to_string(b);
    VNECT_ASSIGN_OR_RETURN(FlatTable buffer, model.TableVectorAt(model_field::kBuffers, b, what));
    VNECT_ASSIGN_OR_RETURN(FlatVector data, buffer.Vector(buffer_field::kData, 1, what));
    VNECT_ASSIGN_OR_RETURN(uint64_t offset,
                           buffer.Scalar<uint64_t>(buffer_field::kOffset, 0, what));
    VNECT_ASSIGN_OR_RETURN(uint64_t size, buffer.Scalar<uint64_t>(buffer_field::kSize, 0, what));
    if (offset > 1) {  // Data stored after the FlatBuffer (models over 2 GB).
      if (offset > bytes_.size() || size > bytes_.size() - offset) {
        return DataLossError(what + ": external data [" + std::to_string(offset) + ", +" +
                             std::to_string(size) + ") lies outside the file");
      }
      buffers_[b] = bytes_.subspan(offset, size);
    } else {
      buffers_[b] = std::span<const uint8_t>(data.data(), data.size());
    }
  }
  return OkStatus();
}

StatusOr<std::vector<int>> Parser::ReadIndices(const FlatTable& table, int id,
                                               const std::string& what, bool allow_absent) const {
  VNECT_ASSIGN_OR_RETURN(std::vector<int> indices, ReadIntVector(table, id, what));
  for (int t : indices) {
    if ((t == -1 && allow_absent) || (t >= 0 && t < static_cast<int>(tensors_.size()))) continue;
    return DataLossError(what + ": tensor index " + std::to_string(t) + " is out of range (" +
                         std::to_string(tensors_.size()) + " tensors)");
  }
  return indices;
}

Status Parser::ReadTensors(const FlatTable& subgraph) {
  VNECT_ASSIGN_OR_RETURN(size_t count,
                         subgraph.TableVectorSize(subgraph_field::kTensors, "tensors"));
  tensors_.resize(count);
  for (size_t t = 0; t < count; ++t) {
    std::string what = "tensor " + std::to_string(t);
    VNECT_ASSIGN_OR_RETURN(FlatTable table,
                           subgraph.TableVectorAt(subgraph_field::kTensors, t, what));
    FileTensor& tensor = tensors_[t];
    VNECT_ASSIGN_OR_RETURN(tensor.name, table.String(tensor_field::kName, what + " name"));
    what += " ('" + tensor.name + "')";
    VNECT_ASSIGN_OR_RETURN(tensor.shape,
                           ReadIntVector(table, tensor_field::kShape, what + " shape"));
    VNECT_ASSIGN_OR_RETURN(tensor.type, table.Scalar<int8_t>(tensor_field::kType, kFloat32, what));
    VNECT_ASSIGN_OR_RETURN(uint32_t buffer, table.Scalar<uint32_t>(tensor_field::kBuffer, 0, what));
    if (buffer >= buffers_.size()) {
      return DataLossError(what + ": buffer index " + std::to_string(buffer) + " out of range (" +
                           std::to_string(buffers_.size()) + " buffers)");
    }
    tensor.data = buffers_[buffer];
    if (table.Has(tensor_field::kSparsity)) {
      VNECT_ASSIGN_OR_RETURN(FlatTable sparsity,
                             table.Table(tensor_field::kSparsity, what + " sparsity"));
      VNECT_RETURN_IF_ERROR(ReadSparsity(sparsity, what + " sparsity", &tensor));
    }
    Tensor& out = model_.graph.tensors.emplace_back();
    out.name = tensor.name;
    out.shape = tensor.shape;
  }
  return OkStatus();
}

Status Parser::ReadOps(const FlatTable& model, const FlatTable& subgraph) {
  VNECT_ASSIGN_OR_RETURN(size_t num_codes,
                         model.TableVectorSize(model_field::kOperatorCodes, "operator_codes"));
  std::vector<int32_t> codes(num_codes);
  for (size_t c = 0; c < num_codes; ++c) {
    const std::string what = "operator code " + std::to_string(c);
    VNECT_ASSIGN_OR_RETURN(FlatTable table,
                           model.TableVectorAt(model_field::kOperatorCodes, c, what));
    VNECT_ASSIGN_OR_RETURN(int8_t deprecated,
                           table.Scalar<int8_t>(opcode_field::kDeprecatedBuiltinCode, 0, what));
    VNECT_ASSIGN_OR_RETURN(int32_t code,
                           table.Scalar<int32_t>(opcode_field::kBuiltinCode, 0, what));
    // Files from before the 32-bit field store the code only in the deprecated byte.
    codes[c] = std::max<int32_t>(deprecated, code);
    if (codes[c] == 32) {  // CUSTOM
      VNECT_ASSIGN_OR_RETURN(std::string custom, table.String(opcode_field::kCustomCode, what));
      return UnimplementedError("custom op '" + custom + "' is not supported");
    }
  }
  VNECT_ASSIGN_OR_RETURN(size_t count,
                         subgraph.TableVectorSize(subgraph_field::kOperators, "operators"));
  ops_.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const std::string what = "operator " + std::to_string(i);
    VNECT_ASSIGN_OR_RETURN(FlatTable table,
                           subgraph.TableVectorAt(subgraph_field::kOperators, i, what));
    FileOp& op = ops_[i];
    VNECT_ASSIGN_OR_RETURN(uint32_t opcode_index,
                           table.Scalar<uint32_t>(operator_field::kOpcodeIndex, 0, what));
    if (opcode_index >= codes.size()) {
      return DataLossError(what + ": opcode index " + std::to_string(opcode_index) +
                           " out of range (" + std::to_string(codes.size()) + " codes)");
    }
    op.code = codes[opcode_index];
    const char* name = BuiltinName(op.code);
    if (name == nullptr) {
      return UnimplementedError(what + ": TFLite builtin op " + std::to_string(op.code) +
                                " is not supported by this engine");
    }
    ++model_.op_counts[name];
    VNECT_ASSIGN_OR_RETURN(op.inputs,
                           ReadIndices(table, operator_field::kInputs, what + " inputs", true));
    VNECT_ASSIGN_OR_RETURN(op.outputs,
                           ReadIndices(table, operator_field::kOutputs, what + " outputs", false));
    VNECT_ASSIGN_OR_RETURN(op.options_type,
                           table.Scalar<uint8_t>(operator_field::kOptionsType, 0, what));
    if (table.Has(operator_field::kOptions)) {
      VNECT_ASSIGN_OR_RETURN(FlatTable options,
                             table.Table(operator_field::kOptions, what + " options"));
      op.options = options;
    }
  }
  return OkStatus();
}

Status Parser::LowerOptions(const FileOp& file_op, const std::string& what, Op* op) {
  const uint8_t expected = [&] {
    switch (file_op.code) {
      case kConv2D:
        return kConv2DOptions;
      case kDepthwiseConv2D:
        return kDepthwiseConv2DOptions;
      case kMaxPool2D:
        return kPool2DOptions;
      case kConcatenation:
        return kConcatenationOptions;
      case kAdd:
        return kAddOptions;
      case kResizeBilinear:
        return kResizeBilinearOptions;
      case kReshape:
        return kReshapeOptions;
      case kPad:
        return kPadOptions;
      case kDepthToSpace:
        return kDepthToSpaceOptions;
      case kDequantize:
        return kDequantizeOptions;
      case kDensify:
        return kDensifyOptions;
      case kFullyConnected:
        return kFullyConnectedOptions;
      case kMean:
        return kReducerOptions;
      case kStridedSlice:
        return kStridedSliceOptions;
      default:
        return kNoOptions;
    }
  }();
  if (file_op.options.has_value() && file_op.options_type != expected) {
    return DataLossError(what + ": options of type " + std::to_string(file_op.options_type) +
                         ", expected " + std::to_string(expected));
  }
  if (!file_op.options.has_value()) {
    // Absent options mean schema defaults; ops whose defaults are invalid (stride 0) fail
    // validation later with a message naming the field.
    if (file_op.code == kConv2D || file_op.code == kDepthwiseConv2D || file_op.code == kMaxPool2D) {
      return DataLossError(what + ": options are missing");
    }
    return OkStatus();
  }
  const FlatTable& o = *file_op.options;
  Status status;
  switch (file_op.code) {
    case kConv2D: {
      VNECT_RETURN_IF_ERROR(ReadPadding(o, what, op));
      VNECT_ASSIGN_OR_RETURN(op->stride_w, o.Scalar<int32_t>(1, 0, what));
      VNECT_ASSIGN_OR_RETURN(op->stride_h, o.Scalar<int32_t>(2, 0, what));
      VNECT_ASSIGN_OR_RETURN(int8_t act, o.Scalar<int8_t>(3, 0, what));
      op->activation = ToActivation(act, what, &status);
      VNECT_ASSIGN_OR_RETURN(op->dilation_w, o.Scalar<int32_t>(4, 1, what));
      VNECT_ASSIGN_OR_RETURN(op->dilation_h, o.Scalar<int32_t>(5, 1, what));
      break;
    }
    case kDepthwiseConv2D: {
      VNECT_RETURN_IF_ERROR(ReadPadding(o, what, op));
      VNECT_ASSIGN_OR_RETURN(op->stride_w, o.Scalar<int32_t>(1, 0, what));
      VNECT_ASSIGN_OR_RETURN(op->stride_h, o.Scalar<int32_t>(2, 0, what));
      VNECT_ASSIGN_OR_RETURN(op->depth_multiplier, o.Scalar<int32_t>(3, 0, what));
      VNECT_ASSIGN_OR_RETURN(int8_t act, o.Scalar<int8_t>(4, 0, what));
      op->activation = ToActivation(act, what, &status);
      VNECT_ASSIGN_OR_RETURN(op->dilation_w, o.Scalar<int32_t>(5, 1, what));
      VNECT_ASSIGN_OR_RETURN(op->dilation_h, o.Scalar<int32_t>(6, 1, what));
      break;
    }
    case kMaxPool2D: {
      VNECT_RETURN_IF_ERROR(ReadPadding(o, what, op));
      VNECT_ASSIGN_OR_RETURN(op->stride_w, o.Scalar<int32_t>(1, 0, what));
      VNECT_ASSIGN_OR_RETURN(op->stride_h, o.Scalar<int32_t>(2, 0, what));
      VNECT_ASSIGN_OR_RETURN(op->filter_w, o.Scalar<int32_t>(3, 0, what));
      VNECT_ASSIGN_OR_RETURN(op->filter_h, o.Scalar<int32_t>(4, 0, what));
      VNECT_ASSIGN_OR_RETURN(int8_t act, o.Scalar<int8_t>(5, 0, what));
      op->activation = ToActivation(act, what, &status);
      break;
    }
    case kAdd: {
      VNECT_ASSIGN_OR_RETURN(int8_t act, o.Scalar<int8_t>(0, 0, what));
      op->activation = ToActivation(act, what, &status);
      break;
    }
    case kConcatenation: {
      VNECT_ASSIGN_OR_RETURN(op->axis, o.Scalar<int32_t>(0, 0, what));
      VNECT_ASSIGN_OR_RETURN(int8_t act, o.Scalar<int8_t>(1, 0, what));
      op->activation = ToActivation(act, what, &status);
      break;
    }
    case kResizeBilinear: {
      VNECT_ASSIGN_OR_RETURN(uint8_t align, o.Scalar<uint8_t>(2, 0, what));
      VNECT_ASSIGN_OR_RETURN(uint8_t half, o.Scalar<uint8_t>(3, 0, what));
      op->align_corners = align != 0;
      op->half_pixel_centers = half != 0;
      break;
    }
    case kDepthToSpace: {
      VNECT_ASSIGN_OR_RETURN(op->block_size, o.Scalar<int32_t>(0, 0, what));
      break;
    }
    case kFullyConnected: {
      VNECT_ASSIGN_OR_RETURN(int8_t act, o.Scalar<int8_t>(0, 0, what));
      op->activation = ToActivation(act, what, &status);
      VNECT_ASSIGN_OR_RETURN(int8_t weights_format, o.Scalar<int8_t>(1, 0, what));
      if (weights_format != 0) {
        return UnimplementedError(what + ": weights format " + std::to_string(weights_format) +
                                  " (only the default is supported)");
      }
      break;
    }
    default:
      break;
  }
  return status;
}

// MEAN over the spatial dimensions of an NHWC tensor (a global average pool) is all the engine
// runs; other reductions are refused.
Status Parser::LowerMean(const FileOp& file_op, const std::string& what, Op* op) {
  if (file_op.inputs.size() != 2 || file_op.inputs[0] < 0 || file_op.inputs[1] < 0) {
    return DataLossError(what + ": expected 2 inputs");
  }
  const int in = file_op.inputs[0];
  VNECT_ASSIGN_OR_RETURN(std::vector<int64_t> axes,
                         ReadIntConstant(tensors_[file_op.inputs[1]], what + " axes"));
  const int64_t rank = static_cast<int64_t>(tensors_[in].shape.size());
  for (int64_t& axis : axes) {
    if (axis < -rank || axis >= rank) {
      return DataLossError(what + ": axis " + std::to_string(axis) + " out of range");
    }
    if (axis < 0) axis += rank;
  }
  std::sort(axes.begin(), axes.end());
  if (rank != 4 || axes != std::vector<int64_t>{1, 2}) {
    return UnimplementedError(what + ": only the mean over the spatial dimensions of an NHWC "
                                     "tensor is supported");
  }
  op->type = OpType::kMean;
  op->inputs = {in};
  return OkStatus();
}

// STRIDED_SLICE with constant begin/end/strides, positive strides and at most begin/end masks.
Status Parser::LowerStridedSlice(const FileOp& file_op, const std::string& what, Op* op) {
  if (file_op.inputs.size() != 4) return DataLossError(what + ": expected 4 inputs");
  for (int t : file_op.inputs) {
    if (t < 0) return DataLossError(what + ": an input is missing");
  }
  const int in = file_op.inputs[0];
  const std::vector<int>& shape = tensors_[in].shape;
  std::vector<int64_t> begin, end, strides;
  VNECT_ASSIGN_OR_RETURN(begin, ReadIntConstant(tensors_[file_op.inputs[1]], what + " begin"));
  VNECT_ASSIGN_OR_RETURN(end, ReadIntConstant(tensors_[file_op.inputs[2]], what + " end"));
  VNECT_ASSIGN_OR_RETURN(strides, ReadIntConstant(tensors_[file_op.inputs[3]], what + " strides"));
  if (begin.size() != shape.size() || end.size() != shape.size() ||
      strides.size() != shape.size()) {
    return DataLossError(what + ": begin, end and strides need one value per dimension of " +
                         ShapeString(shape));
  }
  int32_t masks[5] = {0, 0, 0, 0, 0};  // begin, end, ellipsis, new axis, shrink axis.
  if (file_op.options.has_value()) {
    for (int id = 0; id < 5; ++id) {
      VNECT_ASSIGN_OR_RETURN(masks[id], file_op.options->Scalar<int32_t>(id, 0, what));
    }
    VNECT_ASSIGN_OR_RETURN(uint8_t offset, file_op.options->Scalar<uint8_t>(5, 0, what));
    if (offset != 0) return UnimplementedError(what + ": offset slices are not supported");
  }
  if (masks[2] != 0 || masks[3] != 0 || masks[4] != 0) {
    return UnimplementedError(what + ": ellipsis, new-axis and shrink-axis masks are not supported");
  }
  std::vector<int> expected(shape.size());
  for (size_t d = 0; d < shape.size(); ++d) {
    const int64_t size = shape[d];
    if (strides[d] < 1 || strides[d] > (1 << 12)) {
      return UnimplementedError(what + ": stride " + std::to_string(strides[d]) +
                                " (only positive strides are supported)");
    }
    // TF's rules: a negative index counts from the end; both ends are clamped to the dimension.
    auto normalise = [size](int64_t index) {
      return std::clamp(index < 0 ? index + size : index, int64_t{0}, size);
    };
    const int64_t b = (masks[0] >> d) & 1 ? 0 : normalise(begin[d]);
    const int64_t e = (masks[1] >> d) & 1 ? size : normalise(end[d]);
    if (e <= b || b >= size) {
      return UnimplementedError(what + ": empty slice of dimension " + std::to_string(d));
    }
    expected[d] = static_cast<int>((e - b + strides[d] - 1) / strides[d]);
    op->slice_begin.push_back(static_cast<int>(b));
    op->slice_stride.push_back(static_cast<int>(strides[d]));
  }
  if (tensors_[file_op.outputs[0]].shape != expected) {
    return DataLossError(what + ": output shape " + ShapeString(tensors_[file_op.outputs[0]].shape) +
                         " differs from the slice's " + ShapeString(expected));
  }
  op->type = OpType::kStridedSlice;
  op->inputs = {in};
  return OkStatus();
}

Status Parser::Lower(const FileOp& file_op, size_t index) {
  const std::string what =
      "operator " + std::to_string(index) + " (" + BuiltinName(file_op.code) + ")";
  Graph& graph = model_.graph;
  if (file_op.outputs.size() != 1) {
    return DataLossError(what + ": has " + std::to_string(file_op.outputs.size()) +
                         " outputs, expected 1");
  }
  const int out = file_op.outputs[0];
  Op op;
  VNECT_RETURN_IF_ERROR(LowerOptions(file_op, what, &op));
  auto input = [&](size_t i) -> StatusOr<int> {
    if (i >= file_op.inputs.size() || file_op.inputs[i] < 0) {
      return DataLossError(what + ": input " + std::to_string(i) + " is missing");
    }
    return file_op.inputs[i];
  };
  if (file_op.code == kDequantize || file_op.code == kDensify) {
    VNECT_ASSIGN_OR_RETURN(int in, input(0));
    const std::string label = what + " input " + TensorLabel(tensors_, in);
    if (tensors_[out].shape != tensors_[in].shape) {
      return DataLossError(what + ": output shape " + ShapeString(tensors_[out].shape) +
                           " differs from input shape " + ShapeString(tensors_[in].shape));
    }
    if (graph.tensors[out].is_constant) {
      return DataLossError(what + ": output " + TensorLabel(tensors_, out) + " is already defined");
    }
    std::vector<float> values;
    if (graph.tensors[in].is_constant) {
      if (file_op.code == kDensify) return DataLossError(label + " is already dense");
      values = graph.tensors[in].data;
    } else if (file_op.code == kDensify) {
      if (!tensors_[in].sparse) return DataLossError(label + " is not sparse");
      VNECT_ASSIGN_OR_RETURN(values, Densify(tensors_[in], label));
    } else {
      // The engine is float-only: DEQUANTIZE of a computed tensor would mean a quantized model.
      if (tensors_[in].data.empty()) {
        return UnimplementedError(label +
                                  " is not a constant (quantized models are not supported)");
      }
      VNECT_ASSIGN_OR_RETURN(values, DecodeDense(tensors_[in], label));
    }
    graph.tensors[out].data = std::move(values);
    graph.tensors[out].is_constant = true;
    return OkStatus();
  }

  op.outputs = {out};
  switch (file_op.code) {
    case kConv2D:
      op.type = OpType::kConv2D;
      op.inputs = file_op.inputs;
      break;
    case kDepthwiseConv2D:
      op.type = OpType::kDepthwiseConv2D;
      op.inputs = file_op.inputs;
      break;
    case kAdd:
      op.type = OpType::kAdd;
      op.inputs = file_op.inputs;
      break;
    case kMaxPool2D:
      op.type = OpType::kMaxPool2D;
      op.inputs = file_op.inputs;
      break;
    case kLogistic:
      op.type = OpType::kLogistic;
      op.inputs = file_op.inputs;
      break;
    case kDepthToSpace:
      op.type = OpType::kDepthToSpace;
      op.inputs = file_op.inputs;
      break;
    case kConcatenation: {
      op.type = OpType::kConcatenation;
      op.inputs = file_op.inputs;
      VNECT_ASSIGN_OR_RETURN(int in, input(0));
      const int rank = static_cast<int>(tensors_[in].shape.size());
      if (op.axis < 0) op.axis += rank;
      break;
    }
    case kReshape: {
      op.type = OpType::kReshape;
      VNECT_ASSIGN_OR_RETURN(int in, input(0));
      op.inputs = {in};  // The target shape is the output tensor's (static shapes only).
      break;
    }
    case kPad: {
      op.type = OpType::kPad;
      VNECT_ASSIGN_OR_RETURN(int in, input(0));
      VNECT_ASSIGN_OR_RETURN(int paddings_index, input(1));
      if (file_op.inputs.size() != 2) return DataLossError(what + ": expected 2 inputs");
      VNECT_ASSIGN_OR_RETURN(std::vector<int64_t> paddings,
                             ReadIntConstant(tensors_[paddings_index], what + " paddings"));
      const size_t rank = tensors_[in].shape.size();
      if (tensors_[paddings_index].shape != std::vector<int>{static_cast<int>(rank), 2}) {
        return DataLossError(what + ": paddings have shape " +
                             ShapeString(tensors_[paddings_index].shape) + ", expected [" +
                             std::to_string(rank) + ",2]");
      }
      for (size_t d = 0; d < rank; ++d) {
        for (int64_t p : {paddings[2 * d], paddings[2 * d + 1]}) {
          if (p < 0 || p > (1 << 12)) {
            return DataLossError(what + ": padding " + std::to_string(p) + " out of range");
          }
        }
        op.pad_before.push_back(static_cast<int>(paddings[2 * d]));
        op.pad_after.push_back(static_cast<int>(paddings[2 * d + 1]));
      }
      op.inputs = {in};
      break;
    }
    case kResizeBilinear: {
      op.type = OpType::kResizeBilinear;
      VNECT_ASSIGN_OR_RETURN(int in, input(0));
      VNECT_ASSIGN_OR_RETURN(int size_index, input(1));
      VNECT_ASSIGN_OR_RETURN(std::vector<int64_t> size,
                             ReadIntConstant(tensors_[size_index], what + " size"));
      const std::vector<int>& out_shape = tensors_[out].shape;
      if (size.size() != 2 || out_shape.size() != 4 || size[0] != out_shape[1] ||
          size[1] != out_shape[2]) {
        return DataLossError(what + ": size tensor does not match output shape " +
                             ShapeString(out_shape));
      }
      op.inputs = {in};
      break;
    }
    case kFullyConnected:
      op.type = OpType::kFullyConnected;
      op.inputs = file_op.inputs;
      break;
    case kPrelu:
      op.type = OpType::kPrelu;
      op.inputs = file_op.inputs;
      break;
    case kMean:
      VNECT_RETURN_IF_ERROR(LowerMean(file_op, what, &op));
      break;
    case kStridedSlice:
      VNECT_RETURN_IF_ERROR(LowerStridedSlice(file_op, what, &op));
      break;
    default:
      return UnimplementedError(what + " is not supported");
  }
  for (int t : op.inputs) {
    if (t >= 0 && !graph.tensors[t].is_constant && tensors_[t].type != kFloat32) {
      return UnimplementedError(what + ": input " + TensorLabel(tensors_, t) +
                                " is not float32 (only float models are supported)");
    }
    if (t >= 0 && !graph.tensors[t].is_constant && !tensors_[t].data.empty()) {
      // A weight stored directly as fp32 (no DEQUANTIZE in front of it).
      VNECT_ASSIGN_OR_RETURN(graph.tensors[t].data,
                             DecodeDense(tensors_[t], what + " input " + TensorLabel(tensors_, t)));
      graph.tensors[t].is_constant = true;
    }
  }
  if (tensors_[out].type != kFloat32) {
    return UnimplementedError(what + ": output " + TensorLabel(tensors_, out) + " is not float32");
  }
  graph.ops.push_back(std::move(op));
  return OkStatus();
}

StatusOr<TfliteModel> Parser::Parse() {
  VNECT_ASSIGN_OR_RETURN(FlatTable model, FlatTable::Root(bytes_));
  if (std::memcmp(bytes_.data() + 4, "TFL3", 4) != 0) {
    return DataLossError("not a TFLite model (file identifier is not 'TFL3')");
  }
  VNECT_ASSIGN_OR_RETURN(uint32_t version,
                         model.Scalar<uint32_t>(model_field::kVersion, 0, "version"));
  if (version != 3) {
    return UnimplementedError("TFLite schema version " + std::to_string(version) +
                              " (only version 3 is supported)");
  }
  VNECT_ASSIGN_OR_RETURN(model_.description,
                         model.String(model_field::kDescription, "description"));
  VNECT_RETURN_IF_ERROR(ReadBuffers(model));
  VNECT_ASSIGN_OR_RETURN(size_t num_subgraphs,
                         model.TableVectorSize(model_field::kSubgraphs, "subgraphs"));
  if (num_subgraphs == 0) return DataLossError("the model has no subgraph");
  VNECT_ASSIGN_OR_RETURN(FlatTable subgraph,
                         model.TableVectorAt(model_field::kSubgraphs, 0, "subgraph 0"));
  VNECT_RETURN_IF_ERROR(ReadTensors(subgraph));
  VNECT_ASSIGN_OR_RETURN(model_.graph.inputs,
                         ReadIndices(subgraph, subgraph_field::kInputs, "subgraph inputs", false));
  VNECT_ASSIGN_OR_RETURN(model_.graph.outputs, ReadIndices(subgraph, subgraph_field::kOutputs,
                                                           "subgraph outputs", false));
  for (int t : model_.graph.inputs) {
    if (tensors_[t].type != kFloat32) {
      return UnimplementedError("model input " + TensorLabel(tensors_, t) + " is not float32");
    }
  }
  VNECT_RETURN_IF_ERROR(ReadOps(model, subgraph));
  VNECT_RETURN_IF_ERROR(CheckDecodedSize());
  for (size_t i = 0; i < ops_.size(); ++i) VNECT_RETURN_IF_ERROR(Lower(ops_[i], i));
  VNECT_RETURN_IF_ERROR(ValidateGraph(model_.graph));
  std::vector<bool> counted(model_.graph.tensors.size(), false);
  for (const Op& op : model_.graph.ops) {
    for (int t : op.inputs) {
      if (t >= 0 && model_.graph.tensors[t].is_constant && !counted[t]) {
        counted[t] = true;
        model_.parameter_count += static_cast<int64_t>(model_.graph.tensors[t].data.size());
      }
    }
  }
  return std::move(model_);
}

}  // namespace

StatusOr<TfliteModel> ParseTfliteModel(std::span<const uint8_t> bytes) {
  return Parser(bytes).Parse();
}

StatusOr<TfliteModel> ReadTfliteModel(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return NotFoundError("cannot open model '" + path +
                         "'; fetch the models with `bash scripts/fetch_models.sh`");
  }
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  file.seekg(0, std::ios::beg);
  if (size < 0) return DataLossError("cannot read model '" + path + "'");
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  if (!file.read(reinterpret_cast<char*>(bytes.data()), size)) {
    return DataLossError("error reading model '" + path + "'");
  }
  StatusOr<TfliteModel> model = ParseTfliteModel(bytes);
  if (!model.ok()) return model.status().WithContext("model '" + path + "'");
  return model;
}

}  // namespace vnect::infer
