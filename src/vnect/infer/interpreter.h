#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vnect/core/status.h"

namespace vnect::infer {

// Name, shape (NHWC for images) and element count of one float32 tensor of a model.
struct TensorInfo {
  std::string name;
  std::vector<int> shape;
  size_t num_elements() const;
};

struct InterpreterOptions {
  int num_threads = 1;         // Worker threads for the XNNPACK backend, >= 1.
  bool use_reference = false;  // Run the plain reference ops instead of XNNPACK (slow; for tests).
  // Names of the model outputs to compute; empty: all of them. Ops that only the other outputs
  // need are not run (e.g. a segmentation head nobody reads); outputs() then lists just these,
  // in the model's order, with values identical to a run of the whole model. A name the model
  // does not have makes Create() fail with kNotFound listing the names there are.
  std::vector<std::string> outputs;
  Status Validate() const;
};

// Runs one TFLite model: load, write inputs, Invoke(), read outputs. Thread-compatible: one
// Interpreter per thread. All tensors are float32; fp16 and sparse weights are decoded at load.
class Interpreter {
 public:
  // Reads, validates and prepares `model_path`. A missing file is kNotFound, a corrupt or hostile
  // file kDataLoss naming what is wrong, an unsupported op kUnimplemented.
  static StatusOr<std::unique_ptr<Interpreter>> Create(const std::string& model_path,
                                                       const InterpreterOptions& options);
  virtual ~Interpreter() = default;

  virtual const std::vector<TensorInfo>& inputs() const = 0;
  virtual const std::vector<TensorInfo>& outputs() const = 0;

  // Buffers of inputs()[i].num_elements() floats, valid for the Interpreter's lifetime.
  virtual float* input_data(int index) = 0;
  virtual const float* output_data(int index) const = 0;

  // Copies `values` into input `index`: kInvalidArgument (naming the tensor and both sizes) unless
  // there are exactly inputs()[index].num_elements() of them, or the index is out of range.
  Status SetInput(int index, std::span<const float> values);

  // Index of the output called `name`, or kNotFound listing the names there are.
  StatusOr<int> FindOutput(const std::string& name) const;

  virtual Status Invoke() = 0;
};

}  // namespace vnect::infer
