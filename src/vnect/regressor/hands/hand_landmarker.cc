#include "vnect/regressor/hands/hand_landmarker.h"

#include <algorithm>
#include <filesystem>
#include <span>

#include "vnect/regressor/blazepose/image_to_tensor.h"

namespace vnect::hands {
namespace {

using blazepose::ImageToTensor;
using blazepose::LetterboxPadding;
using blazepose::PadRoiToAspect;
using blazepose::RotatedRect;
using blazepose::TensorTransformOptions;

constexpr int kRecropInputSize = 256;
constexpr int kHandInputSize = 224;
// MediaPipe's hand landmark graph divides z by 0.4 on top of the crop width
// (TensorsToLandmarksCalculator's normalize_z in hand_landmark_cpu.pbtxt).
constexpr float kHandNormalizeZ = 0.4f;

constexpr char kRecropOutput[] = "output_crop";
constexpr char kLandmarksOutput[] = "Identity";
constexpr char kPresenceOutput[] = "Identity_1";
constexpr char kHandednessOutput[] = "Identity_2";
constexpr char kWorldOutput[] = "Identity_3";

StatusOr<std::unique_ptr<infer::Interpreter>> LoadHandModel(const HandModelOptions& options,
                                                            const char* file, int input_size) {
  const std::string path = (std::filesystem::path(options.model_dir) / file).string();
  if (!std::filesystem::exists(path)) {
    return NotFoundError("hand model '" + path +
                         "' not found (--hands needs it); run `bash scripts/fetch_models.sh` to "
                         "fetch the models, or point the model directory at them");
  }
  infer::InterpreterOptions interpreter_options;
  interpreter_options.num_threads = options.num_threads;
  interpreter_options.use_reference = options.use_reference_ops;
  auto interpreter = infer::Interpreter::Create(path, interpreter_options);
  if (!interpreter.ok()) {
    return interpreter.status().WithContext("loading hand model '" + path +
                                            "' (`bash scripts/fetch_models.sh` fetches it again)");
  }
  const std::vector<int> expected = {1, input_size, input_size, 3};
  if ((*interpreter)->inputs().size() != 1 || (*interpreter)->inputs()[0].shape != expected) {
    return DataLossError("hand model '" + path + "' does not take one [1," +
                         std::to_string(input_size) + "," + std::to_string(input_size) +
                         ",3] image; is it the right file?");
  }
  return std::move(interpreter).value();
}

StatusOr<int> OutputOfSize(const infer::Interpreter& model, const char* name, size_t size,
                           const char* file) {
  StatusOr<int> index = model.FindOutput(name);
  if (!index.ok()) return index.status().WithContext(std::string("hand model ") + file);
  if (model.outputs()[*index].num_elements() != size) {
    return DataLossError(std::string("hand model ") + file + ": output '" + name + "' has " +
                         std::to_string(model.outputs()[*index].num_elements()) +
                         " values, expected " + std::to_string(size));
  }
  return *index;
}

// The crop of `roi` as MediaPipe's ImageToTensor makes it for the hand networks; returns the
// letterbox padding it added (none for the square regions of hand_regions.h).
LetterboxPadding Crop(const cv::Mat& bgr, const NormalizedRect& roi, int size, float* tensor) {
  RotatedRect roi_px = blazepose::ToPixels(roi, bgr.cols, bgr.rows);
  const LetterboxPadding padding = PadRoiToAspect(size, size, &roi_px);
  TensorTransformOptions transform;
  transform.output_width = transform.output_height = size;
  ImageToTensor(bgr, roi_px, transform, tensor);
  return padding;
}

Status CheckImage(const cv::Mat& image) {
  if (image.empty()) return InvalidArgumentError("empty image");
  if (image.type() != CV_8UC3) return InvalidArgumentError("expected an 8-bit, 3-channel BGR image");
  return OkStatus();
}

}  // namespace

const char* HandLandmarkModelName(HandLandmarkModel model) {
  return model == HandLandmarkModel::kLite ? "lite" : "full";
}

std::optional<HandLandmarkModel> HandLandmarkModelFromName(const std::string& name) {
  for (HandLandmarkModel m : {HandLandmarkModel::kLite, HandLandmarkModel::kFull}) {
    if (name == HandLandmarkModelName(m)) return m;
  }
  return std::nullopt;
}

const char* HandLandmarkModelFile(HandLandmarkModel model) {
  return model == HandLandmarkModel::kLite ? "hand_landmark_lite.tflite"
                                           : "hand_landmark_full.tflite";
}

StatusOr<std::unique_ptr<HandLandmarker>> HandLandmarker::Create(const HandModelOptions& options) {
  if (options.num_threads < 1) return InvalidArgumentError("hand models need >= 1 thread");
  VNECT_ASSIGN_OR_RETURN(auto recrop, LoadHandModel(options, kRecropModelFile, kRecropInputSize));
  const char* landmark_file = HandLandmarkModelFile(options.landmark_model);
  VNECT_ASSIGN_OR_RETURN(auto landmarker, LoadHandModel(options, landmark_file, kHandInputSize));
  std::unique_ptr<HandLandmarker> models(
      new HandLandmarker(std::move(recrop), std::move(landmarker)));
  VNECT_RETURN_IF_ERROR(models->ResolveOutputs(landmark_file));
  return models;
}

HandLandmarker::HandLandmarker(std::unique_ptr<infer::Interpreter> recrop,
                               std::unique_ptr<infer::Interpreter> landmarker)
    : recrop_(std::move(recrop)), landmarker_(std::move(landmarker)) {}

Status HandLandmarker::ResolveOutputs(const char* landmark_file) {
  VNECT_ASSIGN_OR_RETURN(recrop_keypoints_,
                         OutputOfSize(*recrop_, kRecropOutput, 4, kRecropModelFile));
  VNECT_ASSIGN_OR_RETURN(landmarks_, OutputOfSize(*landmarker_, kLandmarksOutput,
                                                  kNumHandLandmarks * 3, landmark_file));
  VNECT_ASSIGN_OR_RETURN(presence_, OutputOfSize(*landmarker_, kPresenceOutput, 1, landmark_file));
  VNECT_ASSIGN_OR_RETURN(handedness_,
                         OutputOfSize(*landmarker_, kHandednessOutput, 1, landmark_file));
  VNECT_ASSIGN_OR_RETURN(world_, OutputOfSize(*landmarker_, kWorldOutput, kNumHandLandmarks * 3,
                                              landmark_file));
  return OkStatus();
}

StatusOr<std::array<Point2f, 2>> HandLandmarker::Recrop(const cv::Mat& bgr,
                                                        const NormalizedRect& roi) {
  VNECT_RETURN_IF_ERROR(CheckImage(bgr));
  const LetterboxPadding padding = Crop(bgr, roi, kRecropInputSize, recrop_->input_data(0));
  VNECT_RETURN_IF_ERROR(recrop_->Invoke());
  const float* raw = recrop_->output_data(recrop_keypoints_);
  std::vector<Landmark> keypoints(2);
  for (int k = 0; k < 2; ++k) {
    keypoints[k].x = raw[2 * k] / kRecropInputSize;
    keypoints[k].y = raw[2 * k + 1] / kRecropInputSize;
  }
  blazepose::RemoveLandmarkLetterbox(padding, &keypoints);
  blazepose::ProjectLandmarksToImage(roi, &keypoints);
  return std::array<Point2f, 2>{Point2f{keypoints[0].x, keypoints[0].y},
                                Point2f{keypoints[1].x, keypoints[1].y}};
}

StatusOr<HandLandmarks> HandLandmarker::Landmarks(const cv::Mat& bgr, const NormalizedRect& roi) {
  VNECT_RETURN_IF_ERROR(CheckImage(bgr));
  const LetterboxPadding padding = Crop(bgr, roi, kHandInputSize, landmarker_->input_data(0));
  VNECT_RETURN_IF_ERROR(landmarker_->Invoke());
  HandLandmarks hand;
  hand.presence = landmarker_->output_data(presence_)[0];
  hand.handedness = landmarker_->output_data(handedness_)[0];
  const float* raw = landmarker_->output_data(landmarks_);
  std::vector<Landmark> landmarks(kNumHandLandmarks);
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    landmarks[i].x = raw[3 * i] / kHandInputSize;
    landmarks[i].y = raw[3 * i + 1] / kHandInputSize;
    landmarks[i].z = raw[3 * i + 2] / kHandInputSize / kHandNormalizeZ;
  }
  blazepose::RemoveLandmarkLetterbox(padding, &landmarks);
  blazepose::ProjectLandmarksToImage(roi, &landmarks);
  const std::vector<Landmark> world = blazepose::DecodeWorldLandmarks(
      std::span<const float>(landmarker_->output_data(world_), kNumHandLandmarks * 3), roi,
      landmarks);
  std::copy(landmarks.begin(), landmarks.end(), hand.landmarks.begin());
  std::copy(world.begin(), world.end(), hand.world_landmarks.begin());
  return hand;
}

}  // namespace vnect::hands
