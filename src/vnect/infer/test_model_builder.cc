#include "vnect/infer/test_model_builder.h"

#include <flatbuffers/flatbuffers.h>

namespace vnect::infer::testing {
namespace {

using flatbuffers::FlatBufferBuilder;
using flatbuffers::Offset;

flatbuffers::voffset_t Field(int id) { return static_cast<flatbuffers::voffset_t>(4 + 2 * id); }

Offset<void> IndexVectorTable(FlatBufferBuilder& fbb, const std::vector<int>& values) {
  auto vec = fbb.CreateVector(std::vector<int32_t>(values.begin(), values.end()));
  const auto start = fbb.StartTable();
  fbb.AddOffset(Field(0), vec);
  return Offset<void>(fbb.EndTable(start));
}

Offset<void> Sparsity(FlatBufferBuilder& fbb, const TestTensor& t) {
  std::vector<Offset<void>> dims;
  for (size_t l = 0; l < t.dense_sizes.size(); ++l) {
    const bool last = l + 1 == t.dense_sizes.size();
    Offset<void> segments, indices;
    if (last) {
      segments = IndexVectorTable(fbb, t.segments);
      indices = IndexVectorTable(fbb, t.indices);
    }
    const auto start = fbb.StartTable();
    fbb.AddElement<int8_t>(Field(0), last ? 1 : 0, 0);
    fbb.AddElement<int32_t>(Field(1), last ? 0 : t.dense_sizes[l], 0);
    if (last) {
      fbb.AddElement<uint8_t>(Field(2), 1, 0);  // Int32Vector.
      fbb.AddOffset(Field(3), segments);
      fbb.AddElement<uint8_t>(Field(4), 1, 0);
      fbb.AddOffset(Field(5), indices);
    }
    dims.push_back(Offset<void>(fbb.EndTable(start)));
  }
  auto order =
      fbb.CreateVector(std::vector<int32_t>(t.traversal_order.begin(), t.traversal_order.end()));
  auto dim_vector = fbb.CreateVector(dims);
  const auto start = fbb.StartTable();
  fbb.AddOffset(Field(0), order);
  fbb.AddOffset(Field(2), dim_vector);
  return Offset<void>(fbb.EndTable(start));
}

}  // namespace

std::vector<uint8_t> TestModel::Build() const {
  FlatBufferBuilder fbb;
  std::vector<Offset<void>> buffer_tables;
  for (const std::vector<uint8_t>& data : buffers) {
    Offset<flatbuffers::Vector<uint8_t>> bytes;
    if (!data.empty()) bytes = fbb.CreateVector(data);
    const auto start = fbb.StartTable();
    if (!data.empty()) fbb.AddOffset(Field(0), bytes);
    buffer_tables.push_back(Offset<void>(fbb.EndTable(start)));
  }
  std::vector<Offset<void>> tensor_tables;
  for (const TestTensor& t : tensors) {
    auto shape = fbb.CreateVector(std::vector<int32_t>(t.shape.begin(), t.shape.end()));
    auto name = fbb.CreateString(t.name);
    Offset<void> sparsity;
    if (t.sparse) sparsity = Sparsity(fbb, t);
    const auto start = fbb.StartTable();
    fbb.AddOffset(Field(0), shape);
    fbb.AddElement<int8_t>(Field(1), t.type, 0);
    fbb.AddElement<uint32_t>(Field(2), t.buffer, 0);
    fbb.AddOffset(Field(3), name);
    if (t.sparse) fbb.AddOffset(Field(6), sparsity);
    tensor_tables.push_back(Offset<void>(fbb.EndTable(start)));
  }
  // One operator code per op keeps the builder simple; the reader does not care.
  std::vector<Offset<void>> code_tables;
  std::vector<Offset<void>> op_tables;
  for (size_t i = 0; i < ops.size(); ++i) {
    const TestOp& op = ops[i];
    {
      const auto start = fbb.StartTable();
      fbb.AddElement<int8_t>(Field(0), static_cast<int8_t>(std::min(op.builtin_code, 127)), 0);
      fbb.AddElement<int32_t>(Field(3), op.builtin_code, 0);
      code_tables.push_back(Offset<void>(fbb.EndTable(start)));
    }
    Offset<void> options;
    if (op.options_type != 0) {
      const auto start = fbb.StartTable();
      for (const TestOption& o : op.options) {
        if (o.width == 1) {
          fbb.AddElement<int8_t>(Field(o.id), static_cast<int8_t>(o.value));
        } else {
          fbb.AddElement<int32_t>(Field(o.id), o.value);
        }
      }
      options = Offset<void>(fbb.EndTable(start));
    }
    auto inputs_vec = fbb.CreateVector(std::vector<int32_t>(op.inputs.begin(), op.inputs.end()));
    auto outputs_vec = fbb.CreateVector(std::vector<int32_t>(op.outputs.begin(), op.outputs.end()));
    const auto start = fbb.StartTable();
    fbb.AddElement<uint32_t>(Field(0), static_cast<uint32_t>(i), 0);
    fbb.AddOffset(Field(1), inputs_vec);
    fbb.AddOffset(Field(2), outputs_vec);
    if (op.options_type != 0) {
      fbb.AddElement<uint8_t>(Field(3), op.options_type, 0);
      fbb.AddOffset(Field(4), options);
    }
    op_tables.push_back(Offset<void>(fbb.EndTable(start)));
  }
  auto tensors_vec = fbb.CreateVector(tensor_tables);
  auto inputs_vec = fbb.CreateVector(std::vector<int32_t>(inputs.begin(), inputs.end()));
  auto outputs_vec = fbb.CreateVector(std::vector<int32_t>(outputs.begin(), outputs.end()));
  auto ops_vec = fbb.CreateVector(op_tables);
  const auto subgraph_start = fbb.StartTable();
  fbb.AddOffset(Field(0), tensors_vec);
  fbb.AddOffset(Field(1), inputs_vec);
  fbb.AddOffset(Field(2), outputs_vec);
  fbb.AddOffset(Field(3), ops_vec);
  const Offset<void> subgraph(fbb.EndTable(subgraph_start));
  auto subgraphs_vec = fbb.CreateVector(std::vector<Offset<void>>{subgraph});
  auto codes_vec = fbb.CreateVector(code_tables);
  auto buffers_vec = fbb.CreateVector(buffer_tables);
  auto description = fbb.CreateString("vnect test model");
  const auto model_start = fbb.StartTable();
  fbb.AddElement<uint32_t>(Field(0), version, 0);
  fbb.AddOffset(Field(1), codes_vec);
  fbb.AddOffset(Field(2), subgraphs_vec);
  fbb.AddOffset(Field(3), description);
  fbb.AddOffset(Field(4), buffers_vec);
  fbb.Finish(Offset<void>(fbb.EndTable(model_start)), "TFL3");
  return std::vector<uint8_t>(fbb.GetBufferPointer(), fbb.GetBufferPointer() + fbb.GetSize());
}

TestModel EveryOpModel() {
  TestModel m;
  // Deterministic weights, small enough that fp16 holds them closely.
  auto ramp = [](size_t n, float scale) {
    std::vector<float> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = scale * (static_cast<float>(i % 7) - 3.0f);
    return v;
  };
  std::vector<uint16_t> fp16_weights(4 * 3 * 3 * 2);
  for (size_t i = 0; i < fp16_weights.size(); ++i) {
    // Halves of (i % 5 - 2) / 8: exact in fp16 (sign, exponent 12..14, zero mantissa or 0).
    const int k = static_cast<int>(i % 5) - 2;
    const uint16_t magnitude = k == 0 ? 0 : (std::abs(k) == 1 ? 0x3000 : 0x3400);
    fp16_weights[i] = static_cast<uint16_t>(magnitude | (k < 0 ? 0x8000 : 0));
  }
  const int x = m.AddTensor({"input", {1, 4, 4, 2}});
  const int w16 = m.AddTensor({"conv_w_fp16", {4, 3, 3, 2}, 1, m.AddBuffer(fp16_weights)});
  const int w = m.AddTensor({"conv_w", {4, 3, 3, 2}});
  const int bias = m.AddTensor({"conv_b", {4}, 0, m.AddBuffer(ramp(4, 0.1f))});
  const int conv = m.AddTensor({"conv", {1, 2, 2, 4}});
  // Depthwise weights [1,3,3,4]: levels dense 1, 3, 3 then CSR over the 4 channels; each of the
  // 9 rows keeps channels {i % 4} and {(i + 2) % 4}.
  TestTensor sparse{"dw_w_sparse", {1, 3, 3, 4}};
  sparse.sparse = true;
  sparse.traversal_order = {0, 1, 2, 3};
  sparse.dense_sizes = {1, 3, 3, 4};
  sparse.segments = {0};
  for (int row = 0; row < 9; ++row) {
    sparse.indices.push_back(std::min(row % 4, (row + 2) % 4));
    sparse.indices.push_back(std::max(row % 4, (row + 2) % 4));
    sparse.segments.push_back(2 * (row + 1));
  }
  sparse.buffer = m.AddBuffer(ramp(18, 0.25f));
  const int dw_sparse = m.AddTensor(sparse);
  const int dw_w = m.AddTensor({"dw_w", {1, 3, 3, 4}});
  const int dw = m.AddTensor({"dw", {1, 2, 2, 4}});
  const int sum = m.AddTensor({"sum", {1, 2, 2, 4}});
  const int paddings = m.AddTensor(
      {"paddings", {4, 2}, 2, m.AddBuffer(std::vector<int32_t>{0, 0, 1, 1, 1, 1, 0, 0})});
  const int padded = m.AddTensor({"padded", {1, 4, 4, 4}});
  const int pooled = m.AddTensor({"pooled", {1, 2, 2, 4}});
  const int size = m.AddTensor({"size", {2}, 2, m.AddBuffer(std::vector<int32_t>{4, 4})});
  const int resized = m.AddTensor({"resized", {1, 4, 4, 4}});
  const int d2s = m.AddTensor({"d2s", {1, 8, 8, 1}});
  const int cat = m.AddTensor({"cat", {1, 8, 8, 2}});
  const int shape = m.AddTensor({"shape", {2}, 2, m.AddBuffer(std::vector<int32_t>{1, 128})});
  const int flat = m.AddTensor({"flat", {1, 128}});
  const int out = m.AddTensor({"output", {1, 128}});
  m.inputs = {x};
  m.outputs = {out, conv};
  constexpr int8_t kSame = 0, kValid = 1, kRelu = 1, kRelu6 = 3;
  m.ops = {
      {6, {w16}, {w}, 38, {}},  // DEQUANTIZE
      {3, {x, w, bias}, {conv}, 1, {{0, 1, kSame}, {1, 4, 2}, {2, 4, 2}, {3, 1, kRelu6}}},
      {124, {dw_sparse}, {dw_w}, 99, {}},  // DENSIFY
      {4, {conv, dw_w, -1}, {dw}, 2, {{0, 1, kSame}, {1, 4, 1}, {2, 4, 1}, {3, 4, 1}}},
      {0, {dw, conv}, {sum}, 11, {{0, 1, kRelu}}},  // ADD
      {34, {sum, paddings}, {padded}, 22, {}},      // PAD
      {17, {padded}, {pooled}, 5, {{0, 1, kValid}, {1, 4, 2}, {2, 4, 2}, {3, 4, 2}, {4, 4, 2}}},
      {23, {pooled, size}, {resized}, 15, {{3, 1, 1}}},  // RESIZE, half-pixel
      {5, {resized}, {d2s}, 94, {{0, 4, 2}}},            // DEPTH_TO_SPACE
      {2, {d2s, d2s}, {cat}, 10, {{0, 4, -1}}},          // CONCATENATION
      {22, {cat, shape}, {flat}, 17, {}},                // RESHAPE
      {14, {flat}, {out}, 0, {}},                        // LOGISTIC
  };
  return m;
}

}  // namespace vnect::infer::testing
