#include "vnect/regressor/location_map/tflite_network.h"

#include <cstring>
#include <string>
#include <vector>

#include "vnect/infer/interpreter.h"

namespace vnect::location_map {
namespace {

std::string ShapeString(const std::vector<int>& shape) {
  std::string s;
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? "×" : "") + std::to_string(shape[i]);
  return s;
}

// NHWC float32 outputs copied into planes. TFLite models have a fixed input size.
class TfliteNetwork : public LocationMapNetwork {
 public:
  TfliteNetwork(std::unique_ptr<infer::Interpreter> interpreter, const ModelDescription& d,
                int input_index, std::vector<int> output_indices)
      : interpreter_(std::move(interpreter)),
        d_(d),
        input_index_(input_index),
        output_indices_(std::move(output_indices)) {}

  bool accepts_any_input_size() const override { return false; }

  Status Run(const cv::Mat& input, LocationMaps* maps) override {
    CHECK_EQ(input.type(), CV_32FC3);
    CHECK(input.isContinuous());
    if (input.cols != d_.input_width || input.rows != d_.input_height) {
      return InvalidArgumentError(d_.description_path + ": a TFLite model takes " +
                                  std::to_string(d_.input_width) + "×" +
                                  std::to_string(d_.input_height) + " inputs only");
    }
    std::memcpy(interpreter_->input_data(input_index_), input.ptr<float>(),
                sizeof(float) * input.total() * 3);
    VNECT_RETURN_IF_ERROR(interpreter_->Invoke());
    const int joints = d_.num_joints();
    const int per_blob = output_indices_.size() == 1 ? 4 * joints : joints;
    const std::vector<int>& first = interpreter_->outputs()[output_indices_[0]].shape;
    maps->Allocate(joints, first[1], first[2]);
    for (size_t b = 0; b < output_indices_.size(); ++b) {
      const float* data = interpreter_->output_data(output_indices_[b]);
      const int h = first[1], w = first[2];
      for (int c = 0; c < per_blob; ++c) {
        cv::Mat& plane = maps->planes[b * per_blob + c];
        for (int y = 0; y < h; ++y) {
          float* row = plane.ptr<float>(y);
          for (int x = 0; x < w; ++x) row[x] = data[(size_t(y) * w + x) * per_blob + c];
        }
      }
    }
    return OkStatus();
  }

 private:
  std::unique_ptr<infer::Interpreter> interpreter_;
  ModelDescription d_;
  int input_index_;
  std::vector<int> output_indices_;
};

}  // namespace

StatusOr<std::unique_ptr<LocationMapNetwork>> LoadTfliteNetwork(const ModelDescription& d) {
  infer::InterpreterOptions options;
  options.num_threads = 2;
  StatusOr<std::unique_ptr<infer::Interpreter>> interpreter =
      infer::Interpreter::Create(d.weights_path, options);
  if (!interpreter.ok()) return interpreter.status().WithContext(d.description_path);
  const infer::Interpreter& net = **interpreter;
  int input_index = 0;
  if (!d.input_blob.empty()) {
    input_index = -1;
    for (size_t i = 0; i < net.inputs().size(); ++i) {
      if (net.inputs()[i].name == d.input_blob) input_index = int(i);
    }
    if (input_index < 0) {
      return NotFoundError(d.description_path + ": the model has no input '" + d.input_blob + "'");
    }
  }
  if (net.inputs().empty()) return DataLossError(d.description_path + ": the model has no input");
  const std::vector<int>& in_shape = net.inputs()[input_index].shape;
  if (in_shape != std::vector<int>{1, d.input_height, d.input_width, 3}) {
    return InvalidArgumentError(d.description_path + ": the model's input is " +
                                ShapeString(in_shape) + ", the description says 1×" +
                                std::to_string(d.input_height) + "×" +
                                std::to_string(d.input_width) + "×3 (NHWC)");
  }
  const std::vector<std::string> names =
      d.outputs.combined.empty()
          ? std::vector<std::string>{d.outputs.heatmaps, d.outputs.x, d.outputs.y, d.outputs.z}
          : std::vector<std::string>{d.outputs.combined};
  const int channels = names.size() == 1 ? 4 * d.num_joints() : d.num_joints();
  std::vector<int> output_indices;
  std::vector<int> map_shape;
  for (const std::string& name : names) {
    StatusOr<int> index = net.FindOutput(name);
    if (!index.ok()) return index.status().WithContext(d.description_path);
    const std::vector<int>& shape = net.outputs()[*index].shape;
    if (shape.size() != 4 || shape[0] != 1 || shape[3] != channels) {
      return InvalidArgumentError(d.description_path + ": output blob '" + name + "' has shape " +
                                  ShapeString(shape) + ", expected 1×H×W×" +
                                  std::to_string(channels) + " (NHWC)");
    }
    if (!map_shape.empty() && (shape[1] != map_shape[1] || shape[2] != map_shape[2])) {
      return InvalidArgumentError(d.description_path + ": output blobs differ in map size");
    }
    map_shape = shape;
    output_indices.push_back(*index);
  }
  return std::unique_ptr<LocationMapNetwork>(
      new TfliteNetwork(std::move(interpreter).value(), d, input_index, std::move(output_indices)));
}

}  // namespace vnect::location_map
