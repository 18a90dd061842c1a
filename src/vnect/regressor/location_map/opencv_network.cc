#include "vnect/regressor/location_map/opencv_network.h"

#include <cstring>
#include <string>
#include <vector>

#include <opencv2/dnn.hpp>

namespace vnect::location_map {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

class OpenCvNetwork : public LocationMapNetwork {
 public:
  OpenCvNetwork(cv::dnn::Net net, const ModelDescription& d) : net_(std::move(net)), d_(d) {
    if (!d.outputs.combined.empty()) {
      blob_names_ = {d.outputs.combined};
    } else {
      blob_names_ = {d.outputs.heatmaps, d.outputs.x, d.outputs.y, d.outputs.z};
    }
  }

  Status Run(const cv::Mat& input, LocationMaps* maps) override {
    CHECK_EQ(input.type(), CV_32FC3);
    cv::dnn::blobFromImage(input, blob_, 1.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
    // OpenCV reports shape and layer errors only by exception; they end here as a Status.
    try {
      net_.setInput(blob_, d_.input_blob);
      net_.forward(outputs_, blob_names_);
    } catch (const cv::Exception& e) {
      return InternalError(d_.description_path + ": the network failed to run: " + e.what());
    }
    const int joints = d_.num_joints();
    const int per_blob = blob_names_.size() == 1 ? 4 * joints : joints;
    for (size_t b = 0; b < outputs_.size(); ++b) {
      const cv::Mat& out = outputs_[b];
      if (out.dims != 4 || out.size[0] != 1 || out.size[1] != per_blob) {
        std::string shape;
        for (int i = 0; i < out.dims; ++i) shape += (i ? "×" : "") + std::to_string(out.size[i]);
        return InvalidArgumentError(d_.description_path + ": output blob '" + blob_names_[b] +
                                    "' has shape " + shape + ", expected 1×" +
                                    std::to_string(per_blob) + "×H×W (" +
                                    std::to_string(joints) + " joints" +
                                    (per_blob == joints ? "" : " × H, X, Y, Z") + ")");
      }
    }
    const int h = outputs_[0].size[2], w = outputs_[0].size[3];
    maps->Allocate(joints, h, w);
    for (size_t b = 0; b < outputs_.size(); ++b) {
      const cv::Mat& out = outputs_[b];
      if (out.size[2] != h || out.size[3] != w) {
        return InvalidArgumentError(d_.description_path + ": output blobs differ in map size");
      }
      const float* data = out.ptr<float>();
      for (int c = 0; c < per_blob; ++c) {
        std::memcpy(maps->planes[b * per_blob + c].ptr<float>(), data + size_t(c) * h * w,
                    sizeof(float) * h * w);
      }
    }
    return OkStatus();
  }

  Status CheckOutputsExist() const {
    const std::vector<std::string> layers = net_.getLayerNames();
    for (const std::string& name : blob_names_) {
      if (net_.getLayerId(name) < 0) {
        return NotFoundError(d_.description_path + ": the network has no output blob '" + name +
                             "'; its unconnected outputs are: " +
                             Join(net_.getUnconnectedOutLayersNames()));
      }
    }
    return OkStatus();
  }

 private:
  cv::dnn::Net net_;
  ModelDescription d_;
  std::vector<std::string> blob_names_;
  cv::Mat blob_;
  std::vector<cv::Mat> outputs_;
};

}  // namespace

StatusOr<std::unique_ptr<LocationMapNetwork>> LoadOpenCvNetwork(const ModelDescription& d) {
  cv::dnn::Net net;
  // OpenCV's importers throw on a file they cannot parse or weights that do not fit the network.
  try {
    if (d.format == ModelFormat::kCaffe) {
      net = cv::dnn::readNetFromCaffe(d.network_path, d.weights_path);
    } else if (d.format == ModelFormat::kOnnx) {
      net = cv::dnn::readNetFromONNX(d.weights_path);
    } else {
      return InvalidArgumentError(d.description_path + ": OpenCV's dnn reads caffe and onnx only");
    }
  } catch (const cv::Exception& e) {
    const std::string files = d.format == ModelFormat::kCaffe
                                  ? "'" + d.network_path + "' with '" + d.weights_path + "'"
                                  : "'" + d.weights_path + "'";
    return DataLossError(d.description_path + ": OpenCV cannot load " + files +
                         " (corrupt, or weights that do not match the network): " + e.what());
  }
  if (net.empty()) return DataLossError(d.description_path + ": the network is empty");
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  auto network = std::make_unique<OpenCvNetwork>(std::move(net), d);
  VNECT_RETURN_IF_ERROR(network->CheckOutputsExist());
  return std::unique_ptr<LocationMapNetwork>(std::move(network));
}

}  // namespace vnect::location_map
