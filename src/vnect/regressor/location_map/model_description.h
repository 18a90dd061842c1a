#pragma once

#include <string>
#include <vector>

#include "vnect/core/joints.h"
#include "vnect/core/status.h"

namespace vnect::location_map {

enum class ModelFormat { kCaffe, kOnnx, kTflite };
enum class ChannelOrder { kBgr, kRgb };

// Where the heatmaps H and location maps X, Y, Z come out of the network: either one blob with
// 4·J channels in the blocks H, X, Y, Z (the authors' release: `res5c_branch2c`, 84 channels), or
// four blobs of J channels each.
struct OutputBlobs {
  std::string combined;               // Non-empty: the one 4·J-channel blob.
  std::string heatmaps, x, y, z;      // Used when `combined` is empty.
};

// A location-map network (paper §4.1, Fig. 3) as described by a JSON file beside its weights; the
// format is documented in docs/location_map.md. Paths are resolved relative to the JSON file.
struct ModelDescription {
  std::string description_path;   // The JSON file this came from (for messages).
  std::string name;               // Free text, e.g. "vnect-release".
  ModelFormat format = ModelFormat::kCaffe;
  std::string network_path;       // Caffe: the prototxt. Empty for ONNX and TFLite.
  std::string weights_path;       // Caffe: caffemodel; ONNX: .onnx; TFLite: .tflite.
  std::string input_blob;         // Name of the image input; empty: the network's first input.
  int input_width = 368;          // Pixels (paper §4.1: crops resized to 368×368).
  int input_height = 368;
  ChannelOrder channel_order = ChannelOrder::kBgr;
  double pixel_scale = 1.0 / 255.0;  // Network input = pixel · scale + offset (release: /255 − 0.4).
  double pixel_offset = -0.4;
  double pad_pixel = 128.0;       // Pixel value (0..255, all channels) outside the frame.
  OutputBlobs outputs;
  int stride = 8;                 // Input pixels per map cell (release: 368 → 46).
  // Map cell (u, v) looks at input pixel ((u + 0.5)·stride + offset, ...), continuous coordinates.
  double map_offset_px = 0.0;
  double location_unit_mm = 100.0;  // Millimetres per location-map unit (release: decimetres).
  std::vector<Joint> joints;      // Network joint index → the project's joint (release: all 21).
  Joint root_joint = kPelvis;     // 3D is made relative to this joint; must be in `joints`.

  int num_joints() const { return static_cast<int>(joints.size()); }
  Status Validate() const;
};

// Reads and validates a description. Missing file: kNotFound; malformed JSON or a bad field:
// kInvalidArgument naming the file and the field; a weights or network file that does not exist:
// kNotFound naming it.
StatusOr<ModelDescription> LoadModelDescription(const std::string& path);

const char* ModelFormatName(ModelFormat format);

}  // namespace vnect::location_map
