#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vnect/infer/interpreter.h"
#include "vnect/regressor/blazepose/aux_landmark_smoother.h"
#include "vnect/regressor/blazepose/landmark_decoding.h"
#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"
#include "vnect/regressor/blazepose/ssd_anchors.h"
#include "vnect/regressor/pose_regressor.h"

namespace vnect::blazepose {

// Which BlazePose GHUM landmark network runs (MediaPipe's model_complexity 0, 1, 2).
enum class LandmarkModel { kLite, kFull, kHeavy };

const char* LandmarkModelName(LandmarkModel model);  // "lite", "full", "heavy".
std::optional<LandmarkModel> LandmarkModelFromName(const std::string& name);

struct BlazePoseOptions {
  LandmarkModel model = LandmarkModel::kFull;  // Landmark network (MediaPipe's default is full).
  std::string model_dir;       // Folder with pose_detection.tflite and pose_landmark_*.tflite
                               // (scripts/fetch_models.sh); the caller passes VNECT_MODEL_DIR or
                               // its own.
  int num_threads = 1;         // Inference threads per network, >= 1.
  bool tracking = true;        // Video: place the next frame's region from this frame's
                               // landmarks; false runs the detector on every frame (photos).
  float min_detection_score = 0.5f;  // Detector score threshold (MediaPipe's
                                     // min_detection_confidence), in (0, 1).
  float min_pose_presence = 0.5f;    // Pose-flag threshold below which the person is lost and the
                                     // next frame runs the detector (min_tracking_confidence).
  float nms_iou_threshold = 0.3f;    // Weighted NMS merges boxes overlapping more than this.
  float roi_scale = 1.25f;           // Region side = 2·|kp1 − kp0|·this (both region sources).
  bool smooth_region = true;         // Smooth the auxiliary landmarks as MediaPipe always does.
  bool use_reference_ops = false;    // Run the engine's plain reference ops (slow; for tests).
  Status Validate() const;
};

// Everything one frame gave, in MediaPipe's terms.
struct BlazePoseResult {
  bool detected = false;       // False: no person; only from_detector and pose_presence are set.
  bool from_detector = false;  // The region came from the detector this frame.
  std::optional<PoseDetection> detection;  // The detection used (image-normalised), if any.
  NormalizedRect roi;          // The region the landmark model ran on.
  float pose_presence = 0.0f;  // The landmark model's pose flag (0 if it did not run).
  // 33 landmarks: x, y in image pixels; z MediaPipe's relative depth (scale of x / image width).
  std::vector<Landmark> landmarks;
  std::vector<Landmark> world_landmarks;  // 33, metres, origin between the hips, y down.
  std::array<Point2f, 2> auxiliary_px{};  // Landmarks 33 and 34 in pixels, before smoothing.
  std::optional<NormalizedRect> next_roi;  // Region for the next frame (tracking mode).
};

// MediaPipe's BlazePose GHUM pipeline on the project's inference engine (docs/blazepose.md):
// pose detector on a letterboxed whole image → rotated square region → landmark network →
// 33 landmarks with heatmap refinement, world landmarks; in tracking mode the next frame's region
// comes from the auxiliary landmarks. Thread-compatible.
class BlazePoseRegressor : public PoseRegressor {
 public:
  // Loads both networks. A missing model file is kNotFound with a message saying to run
  // `bash scripts/fetch_models.sh`.
  static StatusOr<std::unique_ptr<BlazePoseRegressor>> Create(const BlazePoseOptions& options);

  // The full result, landmarks included.
  StatusOr<BlazePoseResult> ProcessFrame(const cv::Mat& bgr_image, int64_t timestamp_us);

  // PoseRegressor: the one person ProcessFrame found (none or one; track id 0), with the 33
  // landmarks and the 21 joints mapped from them (joint_mapping.h).
  StatusOr<std::vector<PersonEstimate>> Process(const cv::Mat& bgr_image,
                                                int64_t timestamp_us) override;
  void Reset() override;
  std::string name() const override;

 private:
  // The two stages: the best detection (image-normalised) or none; the landmarks in `roi`.
  StatusOr<std::optional<PoseDetection>> Detect(const cv::Mat& bgr_image);
  StatusOr<BlazePoseResult> LandmarksInRoi(const cv::Mat& bgr_image, const NormalizedRect& roi);

  BlazePoseRegressor(const BlazePoseOptions& options,
                     std::unique_ptr<infer::Interpreter> detector,
                     std::unique_ptr<infer::Interpreter> landmarker);
  Status ResolveOutputs();

  BlazePoseOptions options_;
  std::unique_ptr<infer::Interpreter> detector_;
  std::unique_ptr<infer::Interpreter> landmarker_;
  std::vector<Anchor> anchors_;
  int det_boxes_ = 0, det_scores_ = 0;                       // Detector output indices.
  int lm_landmarks_ = 0, lm_flag_ = 0, lm_heatmap_ = 0, lm_world_ = 0;  // Landmark outputs.
  AuxLandmarkSmoother smoother_;
  std::optional<NormalizedRect> tracked_roi_;
};

}  // namespace vnect::blazepose
