#include "vnect/regressor/blazepose/blazepose_regressor.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>

#include "vnect/regressor/blazepose/image_to_tensor.h"
#include "vnect/regressor/blazepose/joint_mapping.h"
#include "vnect/regressor/blazepose/region_of_interest.h"

namespace vnect::blazepose {
namespace {

constexpr int kDetectorInputSize = 224;
constexpr int kLandmarkInputSize = 256;
constexpr int kHeatmapSize = 64;  // The landmark models' heatmap is 64 × 64 × 39.
// MediaPipe refines with a 7 × 7 window and a minimum heatmap confidence of 0.5
// (tensors_to_pose_landmarks_and_segmentation.pbtxt).
constexpr int kHeatmapKernelSize = 7;
constexpr float kHeatmapMinConfidence = 0.5f;

std::string ShapeString(const std::vector<int>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? "," : "") + std::to_string(shape[i]);
  return s + "]";
}

// The model outputs the regressor reads, by tensor name.
constexpr char kDetectorBoxes[] = "Identity";
constexpr char kDetectorScores[] = "Identity_1";
constexpr char kLandmarks[] = "Identity";
constexpr char kPoseFlag[] = "Identity_1";
constexpr char kHeatmap[] = "Identity_3";
constexpr char kWorldLandmarks[] = "Identity_4";
// Only these are computed: the landmark models' segmentation mask (Identity_2, a full-resolution
// head that is over half of lite's time) is not read, so the engine skips it.
const std::vector<std::string> kDetectorOutputs = {kDetectorBoxes, kDetectorScores};
const std::vector<std::string> kLandmarkOutputs = {kLandmarks, kPoseFlag, kHeatmap, kWorldLandmarks};

StatusOr<std::unique_ptr<infer::Interpreter>> LoadModel(const std::string& path,
                                                        const std::vector<std::string>& outputs,
                                                        const BlazePoseOptions& options) {
  if (!std::filesystem::exists(path)) {
    return NotFoundError("BlazePose model '" + path +
                         "' not found; run `bash scripts/fetch_models.sh` (or scripts/setup.sh) "
                         "to fetch the models, or point the model directory at them");
  }
  infer::InterpreterOptions interpreter_options;
  interpreter_options.num_threads = options.num_threads;
  interpreter_options.use_reference = options.use_reference_ops;
  interpreter_options.outputs = outputs;
  auto interpreter = infer::Interpreter::Create(path, interpreter_options);
  if (!interpreter.ok()) return interpreter.status().WithContext("loading '" + path + "'");
  return std::move(interpreter).value();
}

Status CheckInput(const infer::Interpreter& model, int size, const std::string& what) {
  const std::vector<int> expected = {1, size, size, 3};
  if (model.inputs().size() != 1 || model.inputs()[0].shape != expected) {
    return DataLossError(what + " has input " +
                         (model.inputs().empty() ? "none" : ShapeString(model.inputs()[0].shape)) +
                         ", expected " + ShapeString(expected) + "; is it the right model file?");
  }
  return OkStatus();
}

StatusOr<int> OutputWithSize(const infer::Interpreter& model, const std::string& name,
                             size_t num_elements, const std::string& what) {
  VNECT_ASSIGN_OR_RETURN(int index, model.FindOutput(name));
  if (model.outputs()[index].num_elements() != num_elements) {
    return DataLossError(what + " output '" + name + "' has shape " +
                         ShapeString(model.outputs()[index].shape) + ", expected " +
                         std::to_string(num_elements) + " elements");
  }
  return index;
}

Status CheckImage(const cv::Mat& image) {
  if (image.empty()) return InvalidArgumentError("empty image");
  if (image.type() != CV_8UC3) {
    return InvalidArgumentError("image must be 8-bit BGR with 3 channels, got type " +
                                std::to_string(image.type()));
  }
  return OkStatus();
}

BoundingBox RoiBounds(const NormalizedRect& roi, int width, int height) {
  const RotatedRect r = ToPixels(roi, width, height);
  const float c = std::abs(std::cos(r.rotation)), s = std::abs(std::sin(r.rotation));
  const double half_w = 0.5 * (r.width * c + r.height * s);
  const double half_h = 0.5 * (r.width * s + r.height * c);
  return {r.center_x - half_w, r.center_y - half_h, r.center_x + half_w, r.center_y + half_h};
}

// The 33 landmarks as the regressor interface carries them: image pixels, world metres → mm.
std::vector<NetworkLandmark> NetworkLandmarks(const std::vector<Landmark>& image_px,
                                              const std::vector<Landmark>& world_m) {
  std::vector<NetworkLandmark> landmarks(image_px.size());
  for (size_t i = 0; i < image_px.size(); ++i) {
    landmarks[i].px = Eigen::Vector2d(image_px[i].x, image_px[i].y);
    landmarks[i].position_mm = 1000.0 * Eigen::Vector3d(world_m[i].x, world_m[i].y, world_m[i].z);
    landmarks[i].visibility = image_px[i].visibility;
    landmarks[i].presence = image_px[i].presence;
  }
  return landmarks;
}

}  // namespace

const char* LandmarkModelName(LandmarkModel model) {
  switch (model) {
    case LandmarkModel::kLite: return "lite";
    case LandmarkModel::kFull: return "full";
    case LandmarkModel::kHeavy: return "heavy";
  }
  return "?";
}

std::optional<LandmarkModel> LandmarkModelFromName(const std::string& name) {
  for (LandmarkModel m : {LandmarkModel::kLite, LandmarkModel::kFull, LandmarkModel::kHeavy}) {
    if (name == LandmarkModelName(m)) return m;
  }
  return std::nullopt;
}

Status BlazePoseOptions::Validate() const {
  if (model_dir.empty()) return InvalidArgumentError("BlazePose model_dir is empty");
  if (num_threads < 1) return InvalidArgumentError("num_threads must be >= 1");
  auto in_unit = [](float v) { return v > 0.0f && v < 1.0f; };
  if (!in_unit(min_detection_score)) {
    return InvalidArgumentError("min_detection_score must be in (0, 1)");
  }
  if (!in_unit(min_pose_presence)) return InvalidArgumentError("min_pose_presence must be in (0, 1)");
  if (!(nms_iou_threshold > 0.0f && nms_iou_threshold <= 1.0f)) {
    return InvalidArgumentError("nms_iou_threshold must be in (0, 1]");
  }
  if (!(roi_scale > 0.0f)) return InvalidArgumentError("roi_scale must be > 0");
  return OkStatus();
}

StatusOr<std::unique_ptr<BlazePoseRegressor>> BlazePoseRegressor::Create(
    const BlazePoseOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  const std::filesystem::path dir(options.model_dir);
  VNECT_ASSIGN_OR_RETURN(
      auto detector,
      LoadModel((dir / "pose_detection.tflite").string(), kDetectorOutputs, options));
  VNECT_ASSIGN_OR_RETURN(
      auto landmarker,
      LoadModel((dir / (std::string("pose_landmark_") + LandmarkModelName(options.model) +
                        ".tflite")).string(),
                kLandmarkOutputs, options));
  std::unique_ptr<BlazePoseRegressor> regressor(
      new BlazePoseRegressor(options, std::move(detector), std::move(landmarker)));
  VNECT_RETURN_IF_ERROR(regressor->ResolveOutputs());
  return regressor;
}

BlazePoseRegressor::BlazePoseRegressor(const BlazePoseOptions& options,
                                       std::unique_ptr<infer::Interpreter> detector,
                                       std::unique_ptr<infer::Interpreter> landmarker)
    : options_(options),
      detector_(std::move(detector)),
      landmarker_(std::move(landmarker)),
      anchors_(GenerateSsdAnchors(SsdAnchorOptions{})) {}

Status BlazePoseRegressor::ResolveOutputs() {
  VNECT_RETURN_IF_ERROR(CheckInput(*detector_, kDetectorInputSize, "pose_detection.tflite"));
  VNECT_RETURN_IF_ERROR(CheckInput(*landmarker_, kLandmarkInputSize, "the landmark model"));
  const size_t n = anchors_.size();
  VNECT_ASSIGN_OR_RETURN(det_boxes_, OutputWithSize(*detector_, kDetectorBoxes, n * 12, "detector"));
  VNECT_ASSIGN_OR_RETURN(det_scores_, OutputWithSize(*detector_, kDetectorScores, n, "detector"));
  VNECT_ASSIGN_OR_RETURN(lm_landmarks_, OutputWithSize(*landmarker_, kLandmarks,
                                                       kNumModelLandmarks * 5, "landmark model"));
  VNECT_ASSIGN_OR_RETURN(lm_flag_, OutputWithSize(*landmarker_, kPoseFlag, 1, "landmark model"));
  VNECT_ASSIGN_OR_RETURN(lm_heatmap_, OutputWithSize(*landmarker_, kHeatmap,
                                                     kHeatmapSize * kHeatmapSize * kNumModelLandmarks, "landmark model"));
  VNECT_ASSIGN_OR_RETURN(lm_world_, OutputWithSize(*landmarker_, kWorldLandmarks,
                                                   kNumModelLandmarks * 3, "landmark model"));
  return OkStatus();
}

StatusOr<std::optional<PoseDetection>> BlazePoseRegressor::Detect(const cv::Mat& bgr_image) {
  VNECT_RETURN_IF_ERROR(CheckImage(bgr_image));
  // The whole image, letterboxed to a square with a zero border that maps to −1.
  RotatedRect roi{0.5f * bgr_image.cols, 0.5f * bgr_image.rows,
                  static_cast<float>(bgr_image.cols), static_cast<float>(bgr_image.rows), 0.0f};
  const LetterboxPadding padding = PadRoiToAspect(kDetectorInputSize, kDetectorInputSize, &roi);
  TensorTransformOptions transform;
  transform.output_width = transform.output_height = kDetectorInputSize;
  transform.range_min = -1.0f;
  transform.range_max = 1.0f;
  transform.border = BorderMode::kZero;
  ImageToTensor(bgr_image, roi, transform, detector_->input_data(0));
  VNECT_RETURN_IF_ERROR(detector_->Invoke());

  const size_t n = anchors_.size();
  DetectionDecodingOptions decoding;
  decoding.input_size = kDetectorInputSize;
  decoding.min_score = options_.min_detection_score;
  std::vector<PoseDetection> detections = DecodeDetections(
      std::span<const float>(detector_->output_data(det_boxes_), n * 12),
      std::span<const float>(detector_->output_data(det_scores_), n), anchors_, decoding);
  detections = WeightedNonMaxSuppression(std::move(detections), options_.nms_iou_threshold);
  if (detections.empty()) return std::optional<PoseDetection>();
  return std::optional<PoseDetection>(RemoveDetectionLetterbox(detections.front(), padding));
}

StatusOr<BlazePoseResult> BlazePoseRegressor::LandmarksInRoi(const cv::Mat& bgr_image,
                                                             const NormalizedRect& roi) {
  VNECT_RETURN_IF_ERROR(CheckImage(bgr_image));
  const int width = bgr_image.cols, height = bgr_image.rows;
  RotatedRect roi_px = ToPixels(roi, width, height);
  const LetterboxPadding padding = PadRoiToAspect(kLandmarkInputSize, kLandmarkInputSize, &roi_px);
  TensorTransformOptions transform;
  transform.output_width = transform.output_height = kLandmarkInputSize;
  transform.border = BorderMode::kReplicate;
  ImageToTensor(bgr_image, roi_px, transform, landmarker_->input_data(0));
  VNECT_RETURN_IF_ERROR(landmarker_->Invoke());

  BlazePoseResult result;
  result.roi = roi;
  result.pose_presence = landmarker_->output_data(lm_flag_)[0];
  if (result.pose_presence < options_.min_pose_presence) return result;
  result.detected = true;

  std::vector<Landmark> landmarks = DecodeLandmarks(
      std::span<const float>(landmarker_->output_data(lm_landmarks_), kNumModelLandmarks * 5),
      kLandmarkInputSize);
  const std::vector<Landmark> raw_landmarks = landmarks;  // Visibility source for world points.
  RefineLandmarksFromHeatmap(
      std::span<const float>(landmarker_->output_data(lm_heatmap_), kHeatmapSize * kHeatmapSize * kNumModelLandmarks),
      kHeatmapSize, kHeatmapSize, kHeatmapKernelSize, kHeatmapMinConfidence, &landmarks);
  RemoveLandmarkLetterbox(padding, &landmarks);
  ProjectLandmarksToImage(roi, &landmarks);
  std::vector<Landmark> world = DecodeWorldLandmarks(
      std::span<const float>(landmarker_->output_data(lm_world_), kNumModelLandmarks * 3), roi,
      raw_landmarks);

  result.auxiliary_px = {
      Point2f{landmarks[kAuxCenterLandmark].x * width, landmarks[kAuxCenterLandmark].y * height},
      Point2f{landmarks[kAuxScaleLandmark].x * width, landmarks[kAuxScaleLandmark].y * height}};

  landmarks.resize(kNumBodyLandmarks);
  world.resize(kNumBodyLandmarks);
  for (Landmark& landmark : landmarks) {
    landmark.x *= width;
    landmark.y *= height;
  }
  result.landmarks = std::move(landmarks);
  result.world_landmarks = std::move(world);
  return result;
}

StatusOr<BlazePoseResult> BlazePoseRegressor::ProcessFrame(const cv::Mat& bgr_image,
                                                           int64_t timestamp_us) {
  VNECT_RETURN_IF_ERROR(CheckImage(bgr_image));
  const int width = bgr_image.cols, height = bgr_image.rows;
  std::optional<NormalizedRect> roi = options_.tracking ? tracked_roi_ : std::nullopt;
  std::optional<PoseDetection> detection;
  if (!roi) {
    VNECT_ASSIGN_OR_RETURN(detection, Detect(bgr_image));
    if (!detection) {
      Reset();
      BlazePoseResult none;
      none.from_detector = true;
      return none;
    }
    roi = RoiFromAlignmentPoints(detection->keypoints[0], detection->keypoints[1], width, height,
                                 options_.roi_scale);
  }
  VNECT_ASSIGN_OR_RETURN(BlazePoseResult result, LandmarksInRoi(bgr_image, *roi));
  result.from_detector = detection.has_value();
  result.detection = detection;
  if (!result.detected) {
    // Lost: like MediaPipe, report nobody now and search the whole image on the next frame.
    Reset();
    return result;
  }
  std::array<Point2f, 2> aux = result.auxiliary_px;
  if (options_.smooth_region) aux = smoother_.Apply(aux, timestamp_us);
  result.next_roi = RoiFromAlignmentPoints({aux[0].x / width, aux[0].y / height},
                                           {aux[1].x / width, aux[1].y / height}, width, height,
                                           options_.roi_scale);
  const NormalizedRect& next = *result.next_roi;
  if (std::isfinite(next.x_center) && std::isfinite(next.y_center) && std::isfinite(next.rotation) &&
      next.width > 0.0f && next.height > 0.0f && std::isfinite(next.width)) {
    tracked_roi_ = next;
  } else {
    Reset();  // A degenerate region: search the whole image on the next frame.
  }
  return result;
}

StatusOr<std::vector<PersonEstimate>> BlazePoseRegressor::Process(const cv::Mat& bgr_image,
                                                                  int64_t timestamp_us) {
  VNECT_ASSIGN_OR_RETURN(BlazePoseResult result, ProcessFrame(bgr_image, timestamp_us));
  std::vector<PersonEstimate> people;
  if (!result.detected) return people;
  PersonEstimate& person = people.emplace_back();
  person.from_detector = result.from_detector;
  person.box = RoiBounds(result.roi, bgr_image.cols, bgr_image.rows);
  person.landmarks = NetworkLandmarks(result.landmarks, result.world_landmarks);
  LandmarksToJoints(result.landmarks, result.world_landmarks, &person.keypoints_2d,
                    &person.joints_3d_mm);
  return people;
}

void BlazePoseRegressor::Reset() {
  tracked_roi_.reset();
  smoother_.Reset();
}

std::string BlazePoseRegressor::name() const {
  return std::string("blazepose-") + LandmarkModelName(options_.model);
}

}  // namespace vnect::blazepose
