#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>

#include "vnect/core/status.h"
#include "vnect/infer/graph.h"

namespace vnect::infer {

// A TFLite model read into the float graph, plus what `vnect info` reports about the file.
struct TfliteModel {
  Graph graph;
  std::map<std::string, int>
      op_counts;                // Ops in the file by TFLite name, DEQUANTIZE etc. included.
  int64_t parameter_count = 0;  // Elements of the constant float tensors the ops use.
  std::string description;      // The file's description string.
};

// Parses a TFLite FlatBuffer (schema version 3, first subgraph) into a validated Graph: fp16
// constants are decoded to fp32 and DEQUANTIZE folded, sparse (CSR) constants densified and DENSIFY
// folded. Every offset, size, index, type and shape is checked: a truncated, corrupt or hostile
// buffer is kDataLoss naming what is wrong; an op or type this engine lacks is kUnimplemented.
StatusOr<TfliteModel> ParseTfliteModel(std::span<const uint8_t> bytes);

// Reads `path` and parses it. A missing file is kNotFound and says how to fetch the models.
StatusOr<TfliteModel> ReadTfliteModel(const std::string& path);

}  // namespace vnect::infer
