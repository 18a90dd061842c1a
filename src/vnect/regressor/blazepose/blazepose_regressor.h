#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vnect/infer/interpreter.h"
#include "vnect/regressor/blazepose/aux_landmark_smoother.h"
#include "vnect/regressor/blazepose/landmark_decoding.h"
#include "vnect/regressor/blazepose/person_tracks.h"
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
  // Several people: a newcomer must be clearly a person, a detector score of at least
  // min_newcomer_score or a pose flag of at least min_newcomer_presence, so that clutter (a
  // truck's engine bay: detector 0.62, pose flag 0.85) does not become a track that stays. The
  // people of the shared photos have 0.87–0.98 and 0.96–1.0, or a weak detection (0.54, 0.68)
  // with a sure pose flag (1.0, 0.996). Both in (0, 1).
  float min_newcomer_score = 0.7f;
  float min_newcomer_presence = 0.95f;
  float roi_scale = 1.25f;           // Region side = 2·|kp1 − kp0|·this (both region sources).
  bool smooth_region = true;         // Smooth the auxiliary landmarks as MediaPipe always does.
  bool use_reference_ops = false;    // Run the engine's plain reference ops (slow; for tests).
  // Several people (person_tracks.h): how many at most, and when the detector looks for
  // newcomers. max_people 1 is MediaPipe's single-person pipeline exactly.
  PersonTrackOptions people;
  // Copies of the landmark network, one per worker of the ParallelRunner that ProcessWith is
  // given (people are followed side by side, each pass on a worker's own copy), >= 1.
  int landmark_workers = 1;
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

// One person a frame gave, with the id PersonTracks gives them.
struct BlazePosePerson {
  int id = 0;
  bool new_person = false;  // The id names someone it did not name before (PersonEstimate).
  BlazePoseResult result;   // detected is true.
};

// MediaPipe's BlazePose GHUM pipeline on the project's inference engine (docs/blazepose.md):
// pose detector on a letterboxed whole image → rotated square region → landmark network →
// 33 landmarks with heatmap refinement, world landmarks; in tracking mode the next frame's region
// comes from the auxiliary landmarks. With options.people.max_people > 1 it follows several
// people (docs/architecture.md, "People and tracks"): the detector keeps every person its
// non-maximum suppression separates, each person is followed from their own landmarks (one
// landmark pass a person, with their own region smoother), the detector runs again only to find
// newcomers, and PersonTracks keeps the ids. Thread-compatible.
class BlazePoseRegressor : public PoseRegressor {
 public:
  // Loads both networks. A missing model file is kNotFound with a message saying to run
  // `bash scripts/fetch_models.sh`.
  static StatusOr<std::unique_ptr<BlazePoseRegressor>> Create(const BlazePoseOptions& options);

  // Everyone found, ascending ids, with the full results; each person's landmark pass runs on a
  // worker of `runner` (at most landmark_workers of them).
  StatusOr<std::vector<BlazePosePerson>> ProcessPeople(const cv::Mat& bgr_image,
                                                       int64_t timestamp_us,
                                                       ParallelRunner& runner);
  // The single-person view: the first person ProcessPeople found, or a result with detected
  // false (from_detector set when the detector ran).
  StatusOr<BlazePoseResult> ProcessFrame(const cv::Mat& bgr_image, int64_t timestamp_us);

  // PoseRegressor: everyone ProcessPeople found, with the 33 landmarks and the 21 joints mapped
  // from them (joint_mapping.h).
  StatusOr<std::vector<PersonEstimate>> Process(const cv::Mat& bgr_image,
                                                int64_t timestamp_us) override;
  StatusOr<std::vector<PersonEstimate>> ProcessWith(const cv::Mat& bgr_image,
                                                    int64_t timestamp_us,
                                                    ParallelRunner& runner) override;
  void Reset() override;
  std::string name() const override;

 private:
  // A person followed into the next frame: where to look, and their region's smoother.
  struct FollowedPerson {
    NormalizedRect roi;
    AuxLandmarkSmoother smoother;
  };

  // The two stages: every detection NMS keeps (image-normalised, best first; several people:
  // in every search region, search_regions.h); the landmarks in `roi` with one copy of the
  // landmark network.
  StatusOr<std::vector<PoseDetection>> Detect(const cv::Mat& bgr_image);
  // The detections in an axis-aligned region (pixels), normalised to that region.
  StatusOr<std::vector<PoseDetection>> DetectIn(const cv::Mat& bgr_image, RotatedRect region);
  StatusOr<BlazePoseResult> LandmarksInRoi(infer::Interpreter& landmarker,
                                           const cv::Mat& bgr_image, const NormalizedRect& roi);
  // One landmark pass per region, side by side on `runner`'s workers.
  StatusOr<std::vector<BlazePoseResult>> LandmarksInRois(const cv::Mat& bgr_image,
                                                         const std::vector<NormalizedRect>& rois,
                                                         ParallelRunner& runner);
  // The detector's newcomers (up to max_people in all), added to `people` and followed; with
  // several people, a detection whose pass lands on someone already followed gets a second pass
  // with everyone found painted out (person_mask.h).
  Status FindNewcomers(const cv::Mat& bgr_image, int64_t timestamp_us, ParallelRunner& runner,
                       std::vector<BlazePosePerson>& people);
  // A landmark pass in each candidate detection's region of `bgr_image` (`masked`: with everyone
  // followed painted out); who is clearly a person and not yet followed is added to `people`.
  // Returns the candidates whose pass found someone already followed.
  StatusOr<std::vector<PoseDetection>> AdmitNewcomers(const cv::Mat& bgr_image,
                                                      const std::vector<PoseDetection>& candidates,
                                                      bool masked, int64_t timestamp_us,
                                                      ParallelRunner& runner,
                                                      std::vector<BlazePosePerson>& people);
  // Places each person's next region from their smoothed auxiliary landmarks; a degenerate one
  // ends their track (the next search finds them again).
  void PlaceNextRegions(int width, int height, int64_t timestamp_us,
                        std::vector<BlazePosePerson>& people);

  BlazePoseRegressor(const BlazePoseOptions& options,
                     std::unique_ptr<infer::Interpreter> detector,
                     std::vector<std::unique_ptr<infer::Interpreter>> landmarkers);
  Status ResolveOutputs();

  BlazePoseOptions options_;
  std::unique_ptr<infer::Interpreter> detector_;
  std::vector<std::unique_ptr<infer::Interpreter>> landmarkers_;  // One per worker.
  std::vector<Anchor> anchors_;
  int det_boxes_ = 0, det_scores_ = 0;                       // Detector output indices.
  int lm_landmarks_ = 0, lm_flag_ = 0, lm_heatmap_ = 0, lm_world_ = 0;  // Landmark outputs.
  PersonTracks tracks_;
  std::map<int, FollowedPerson> followed_;  // By id: PersonTracks' live ids.
  bool detector_ran_ = false;  // In the last frame.
};

}  // namespace vnect::blazepose
