#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/core/hands.h"
#include "vnect/core/status.h"
#include "vnect/infer/interpreter.h"
#include "vnect/regressor/blazepose/landmark_decoding.h"
#include "vnect/regressor/hands/hand_regions.h"

namespace vnect::hands {

using blazepose::Landmark;

// Model files in the model folder (scripts/fetch_models.sh takes hand_recrop and the full hand
// landmark network out of @mediapipe/holistic, the lite one out of @mediapipe/hands).
inline constexpr char kRecropModelFile[] = "hand_recrop.tflite";

// Which hand landmark network runs: Holistic's (full), or MediaPipe Hands' model_complexity 0
// (lite: the same inputs and outputs at about half the cost, landmarks a little off full's;
// docs/hands.md says how far).
enum class HandLandmarkModel { kLite, kFull };

const char* HandLandmarkModelName(HandLandmarkModel model);  // "lite", "full".
std::optional<HandLandmarkModel> HandLandmarkModelFromName(const std::string& name);
const char* HandLandmarkModelFile(HandLandmarkModel model);  // "hand_landmark_<name>.tflite".

struct HandModelOptions {
  std::string model_dir;           // Folder with the hand models.
  HandLandmarkModel landmark_model = HandLandmarkModel::kFull;  // MediaPipe Holistic's.
  int num_threads = 1;             // Inference threads per network, >= 1.
  bool use_reference_ops = false;  // The engine's plain reference ops (slow; for tests).
};

// What the hand landmark network gives for one region.
struct HandLandmarks {
  float presence = 0.0f;    // The network's hand flag, in [0, 1].
  float handedness = 0.0f;  // Its right-hand probability for a mirrored image (not used to file
                            // hands: the body decides which side a hand is).
  // 21 landmarks: x, y normalised by the image, z relative to the wrist on the scale of x.
  std::array<Landmark, kNumHandLandmarks> landmarks{};
  // 21 world landmarks, metres, origin near the hand's centre, rotated into the image's axes.
  std::array<Landmark, kNumHandLandmarks> world_landmarks{};
};

// MediaPipe Holistic's two hand networks on the project's engine: hand_recrop (256 × 256 crop →
// two keypoints that place the hand's region) and the hand landmark network (224 × 224 crop → 21
// landmarks, world landmarks, presence, handedness). Crops replicate the border and map pixels to
// [0, 1], as MediaPipe's ImageToTensor. Thread-compatible.
class HandLandmarker {
 public:
  // Loads both networks: a missing file is kNotFound, a corrupt one kDataLoss, each naming the
  // file and how to fetch it.
  static StatusOr<std::unique_ptr<HandLandmarker>> Create(const HandModelOptions& options);

  // hand_recrop on `roi`: its two keypoints, normalised by the image.
  StatusOr<std::array<Point2f, 2>> Recrop(const cv::Mat& bgr, const NormalizedRect& roi);

  // The hand landmark network on `roi`.
  StatusOr<HandLandmarks> Landmarks(const cv::Mat& bgr, const NormalizedRect& roi);

 private:
  HandLandmarker(std::unique_ptr<infer::Interpreter> recrop,
                 std::unique_ptr<infer::Interpreter> landmarker);
  Status ResolveOutputs(const char* landmark_file);

  std::unique_ptr<infer::Interpreter> recrop_;
  std::unique_ptr<infer::Interpreter> landmarker_;
  int recrop_keypoints_ = 0;
  int landmarks_ = 0, presence_ = 0, handedness_ = 0, world_ = 0;
};

}  // namespace vnect::hands
