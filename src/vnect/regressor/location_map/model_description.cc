#include "vnect/regressor/location_map/model_description.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace vnect::location_map {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Reads optional typed fields of a JSON object, remembering the first error with the field's path.
class FieldReader {
 public:
  FieldReader(const json& object, std::string file, std::string prefix)
      : object_(object), file_(std::move(file)), prefix_(std::move(prefix)) {}

  void String(const char* key, std::string* out, bool required = false) {
    const json* v = Find(key, required);
    if (v == nullptr) return;
    if (!v->is_string()) return Fail(key, "expected a string");
    *out = v->get<std::string>();
  }
  void Number(const char* key, double* out) {
    const json* v = Find(key, false);
    if (v == nullptr) return;
    if (!v->is_number()) return Fail(key, "expected a number");
    *out = v->get<double>();
  }
  void PositiveInt(const char* key, int* out) {
    const json* v = Find(key, false);
    if (v == nullptr) return;
    if (!v->is_number_integer() || v->get<int64_t>() <= 0 || v->get<int64_t>() > 1 << 16) {
      return Fail(key, "expected a positive integer");
    }
    *out = v->get<int>();
  }
  const json* Object(const char* key, bool required) {
    const json* v = Find(key, required);
    if (v != nullptr && !v->is_object()) {
      Fail(key, "expected an object");
      return nullptr;
    }
    return v;
  }
  const json* Find(const char* key, bool required) {
    if (!status_.ok()) return nullptr;
    auto it = object_.find(key);
    if (it == object_.end()) {
      if (required) Fail(key, "missing (required)");
      return nullptr;
    }
    return &*it;
  }
  void Fail(const std::string& key, const std::string& what) {
    if (status_.ok()) {
      status_ = InvalidArgumentError(file_ + ": field '" + prefix_ + key + "': " + what);
    }
  }
  const Status& status() const { return status_; }

 private:
  const json& object_;
  std::string file_, prefix_;
  Status status_;
};

Status ResolveFile(const fs::path& dir, const std::string& description, const char* field,
                   std::string* path) {
  fs::path p(*path);
  if (p.is_relative()) p = dir / p;
  *path = p.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    return NotFoundError(description + ": field '" + field + "': no such file '" + *path + "'");
  }
  return OkStatus();
}

}  // namespace

const char* ModelFormatName(ModelFormat format) {
  switch (format) {
    case ModelFormat::kCaffe: return "caffe";
    case ModelFormat::kOnnx: return "onnx";
    case ModelFormat::kTflite: return "tflite";
  }
  return "?";
}

Status ModelDescription::Validate() const {
  const std::string where = description_path + ": ";
  if (input_width <= 0 || input_height <= 0) return InvalidArgumentError(where + "bad input size");
  if (stride <= 0) return InvalidArgumentError(where + "field 'stride' must be > 0");
  if (!(location_unit_mm > 0)) {
    return InvalidArgumentError(where + "field 'location_unit_mm' must be > 0");
  }
  if (!(pixel_scale != 0)) return InvalidArgumentError(where + "field 'input.scale' must not be 0");
  if (joints.empty()) return InvalidArgumentError(where + "field 'joints' is empty");
  bool has_root = false;
  for (size_t i = 0; i < joints.size(); ++i) {
    has_root |= joints[i] == root_joint;
    for (size_t k = 0; k < i; ++k) {
      if (joints[k] == joints[i]) {
        return InvalidArgumentError(where + "field 'joints': '" +
                                    std::string(kJointName[joints[i]]) + "' is listed twice");
      }
    }
  }
  if (!has_root) {
    return InvalidArgumentError(where + "field 'root_joint': '" +
                                std::string(kJointName[root_joint]) + "' is not in 'joints'");
  }
  const bool separate = !outputs.heatmaps.empty() && !outputs.x.empty() && !outputs.y.empty() &&
                        !outputs.z.empty();
  if (outputs.combined.empty() == !separate) {
    return InvalidArgumentError(where + "field 'outputs': give either 'blob' (one 4·J-channel "
                                "blob) or all of 'heatmaps', 'x', 'y', 'z'");
  }
  return OkStatus();
}

StatusOr<ModelDescription> LoadModelDescription(const std::string& path) {
  std::ifstream in(path);
  if (!in) return NotFoundError("cannot open model description '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  // nlohmann's parser reports syntax errors only by exception; catch it here, at the boundary.
  json root;
  try {
    root = json::parse(text.str());
  } catch (const json::parse_error& e) {
    return InvalidArgumentError(path + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) return InvalidArgumentError(path + ": expected a JSON object");

  ModelDescription d;
  d.description_path = path;
  FieldReader top(root, path, "");
  std::string format, channel_order = "bgr", root_joint = "pelvis";
  top.String("name", &d.name);
  top.String("format", &format, /*required=*/true);
  top.String("network", &d.network_path);
  top.String("weights", &d.weights_path, /*required=*/true);
  top.PositiveInt("stride", &d.stride);
  top.Number("map_offset_px", &d.map_offset_px);
  top.Number("location_unit_mm", &d.location_unit_mm);
  top.String("root_joint", &root_joint);
  const json* input = top.Object("input", /*required=*/true);
  const json* outputs = top.Object("outputs", /*required=*/true);
  const json* joints = top.Find("joints", /*required=*/true);
  VNECT_RETURN_IF_ERROR(top.status());

  FieldReader in_reader(*input, path, "input.");
  in_reader.String("blob", &d.input_blob);
  in_reader.PositiveInt("width", &d.input_width);
  in_reader.PositiveInt("height", &d.input_height);
  in_reader.String("channel_order", &channel_order);
  in_reader.Number("scale", &d.pixel_scale);
  in_reader.Number("offset", &d.pixel_offset);
  in_reader.Number("pad_pixel", &d.pad_pixel);
  VNECT_RETURN_IF_ERROR(in_reader.status());

  FieldReader out_reader(*outputs, path, "outputs.");
  out_reader.String("blob", &d.outputs.combined);
  out_reader.String("heatmaps", &d.outputs.heatmaps);
  out_reader.String("x", &d.outputs.x);
  out_reader.String("y", &d.outputs.y);
  out_reader.String("z", &d.outputs.z);
  std::string layout = "hxyz";
  out_reader.String("layout", &layout);
  VNECT_RETURN_IF_ERROR(out_reader.status());
  if (layout != "hxyz") {
    return InvalidArgumentError(path + ": field 'outputs.layout': only \"hxyz\" (blocks of J "
                                "channels: heatmaps, X, Y, Z) is supported, got \"" + layout + "\"");
  }

  if (format == "caffe") {
    d.format = ModelFormat::kCaffe;
  } else if (format == "onnx") {
    d.format = ModelFormat::kOnnx;
  } else if (format == "tflite") {
    d.format = ModelFormat::kTflite;
  } else {
    return InvalidArgumentError(path + ": field 'format': expected \"caffe\", \"onnx\" or "
                                "\"tflite\", got \"" + format + "\"");
  }
  if (channel_order == "bgr") {
    d.channel_order = ChannelOrder::kBgr;
  } else if (channel_order == "rgb") {
    d.channel_order = ChannelOrder::kRgb;
  } else {
    return InvalidArgumentError(path + ": field 'input.channel_order': expected \"bgr\" or "
                                "\"rgb\", got \"" + channel_order + "\"");
  }
  if (!joints->is_array()) return InvalidArgumentError(path + ": field 'joints': expected a list");
  for (size_t i = 0; i < joints->size(); ++i) {
    const json& name = (*joints)[i];
    const std::optional<Joint> joint =
        name.is_string() ? JointFromName(name.get<std::string>()) : std::nullopt;
    if (!joint) {
      return InvalidArgumentError(path + ": field 'joints[" + std::to_string(i) +
                                  "]': not one of the 21 joint names (docs/location_map.md)");
    }
    d.joints.push_back(*joint);
  }
  const std::optional<Joint> root_id = JointFromName(root_joint);
  if (!root_id) {
    return InvalidArgumentError(path + ": field 'root_joint': unknown joint '" + root_joint + "'");
  }
  d.root_joint = *root_id;

  const fs::path dir = fs::path(path).parent_path();
  if (d.format == ModelFormat::kCaffe) {
    if (d.network_path.empty()) {
      return InvalidArgumentError(path + ": field 'network': a Caffe model needs its prototxt");
    }
    VNECT_RETURN_IF_ERROR(ResolveFile(dir, path, "network", &d.network_path));
  } else if (!d.network_path.empty()) {
    return InvalidArgumentError(path + ": field 'network': only Caffe models have a separate "
                                "network file; put the model in 'weights'");
  }
  VNECT_RETURN_IF_ERROR(ResolveFile(dir, path, "weights", &d.weights_path));
  VNECT_RETURN_IF_ERROR(d.Validate());
  return d;
}

}  // namespace vnect::location_map
