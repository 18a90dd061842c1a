#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vnect::infer::testing {

// Writes small TFLite files with libflatbuffers' builder, so tests (and the fuzzer's seed corpus)
// can state a model field by field and then break one field at a time. Codes and field ids are
// TFLite's (schema.fbs); nothing here is checked: writing invalid models is the point.
struct TestTensor {
  std::string name;
  std::vector<int> shape;
  int8_t type = 0;      // TensorType: 0 FLOAT32, 1 FLOAT16, 2 INT32.
  uint32_t buffer = 0;  // Index into TestModel::buffers; 0 is the empty buffer.
  // CSR sparsity (all levels dense except the last), written when `sparse` is set.
  bool sparse = false;
  std::vector<int> traversal_order;
  std::vector<int> dense_sizes;  // One per level; the last level's is ignored (CSR).
  std::vector<int> segments;     // CSR segments of the last level.
  std::vector<int> indices;      // CSR indices of the last level.
};

// A builtin option field: schema field id, byte width (1 or 4) and value.
struct TestOption {
  int id;
  int width;
  int32_t value;
};

struct TestOp {
  int32_t builtin_code;
  std::vector<int> inputs;
  std::vector<int> outputs;
  uint8_t options_type = 0;  // BuiltinOptions union tag; 0 writes no options table.
  std::vector<TestOption> options;
};

struct TestModel {
  uint32_t version = 3;
  std::vector<std::vector<uint8_t>> buffers = {{}};
  std::vector<TestTensor> tensors;
  std::vector<TestOp> ops;
  std::vector<int> inputs;
  std::vector<int> outputs;

  // Appends a buffer holding `values`' bytes and returns its index.
  template <typename T>
  uint32_t AddBuffer(const std::vector<T>& values) {
    const auto* bytes = reinterpret_cast<const uint8_t*>(values.data());
    buffers.emplace_back(bytes, bytes + values.size() * sizeof(T));
    return static_cast<uint32_t>(buffers.size() - 1);
  }
  int AddTensor(TestTensor tensor) {
    tensors.push_back(std::move(tensor));
    return static_cast<int>(tensors.size() - 1);
  }

  std::vector<uint8_t> Build() const;
};

// A 12-op model that uses every op, option, weight encoding (fp16 behind DEQUANTIZE, CSR sparse
// behind DENSIFY, plain fp32) and int parameter tensor the reader supports; input [1,4,4,2],
// outputs [1,128] and [1,2,2,4].
TestModel EveryOpModel();

}  // namespace vnect::infer::testing
