#include "vnect/regressor/blazepose/blazepose_regressor.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>

#include "vnect/regressor/blazepose/image_to_tensor.h"
#include "vnect/regressor/blazepose/joint_mapping.h"
#include "vnect/regressor/blazepose/person_mask.h"
#include "vnect/regressor/blazepose/region_of_interest.h"
#include "vnect/regressor/blazepose/search_regions.h"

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

// The body circle a landmark pass and a detection share (person_tracks.h), in pixels.
PersonSighting SightingOf(const BlazePoseResult& result) {
  PersonSighting s;
  const Point2f& center = result.auxiliary_px[0];
  const Point2f& scale = result.auxiliary_px[1];
  s.center = Eigen::Vector2d(center.x, center.y);
  s.size = 2.0 * std::hypot(scale.x - center.x, scale.y - center.y);
  for (const Landmark& l : result.landmarks) s.landmarks.emplace_back(l.x, l.y);
  return s;
}

PersonSighting SightingOf(const PoseDetection& detection, int width, int height) {
  PersonSighting s;
  const Point2f& center = detection.keypoints[0];
  const Point2f& scale = detection.keypoints[1];
  s.center = Eigen::Vector2d(center.x * width, center.y * height);
  s.size = 2.0 * std::hypot((scale.x - center.x) * width, (scale.y - center.y) * height);
  return s;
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
  if (!in_unit(min_newcomer_score) || !in_unit(min_newcomer_presence)) {
    return InvalidArgumentError("min_newcomer_score and min_newcomer_presence must be in (0, 1)");
  }
  if (!(nms_iou_threshold > 0.0f && nms_iou_threshold <= 1.0f)) {
    return InvalidArgumentError("nms_iou_threshold must be in (0, 1]");
  }
  if (!(roi_scale > 0.0f)) return InvalidArgumentError("roi_scale must be > 0");
  if (landmark_workers < 1) return InvalidArgumentError("landmark_workers must be >= 1");
  return people.Validate();
}

StatusOr<std::unique_ptr<BlazePoseRegressor>> BlazePoseRegressor::Create(
    const BlazePoseOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  const std::filesystem::path dir(options.model_dir);
  VNECT_ASSIGN_OR_RETURN(
      auto detector,
      LoadModel((dir / "pose_detection.tflite").string(), kDetectorOutputs, options));
  const std::string landmark_path =
      (dir / (std::string("pose_landmark_") + LandmarkModelName(options.model) + ".tflite"))
          .string();
  std::vector<std::unique_ptr<infer::Interpreter>> landmarkers;
  for (int i = 0; i < options.landmark_workers; ++i) {
    VNECT_ASSIGN_OR_RETURN(landmarkers.emplace_back(),
                           LoadModel(landmark_path, kLandmarkOutputs, options));
  }
  std::unique_ptr<BlazePoseRegressor> regressor(
      new BlazePoseRegressor(options, std::move(detector), std::move(landmarkers)));
  VNECT_RETURN_IF_ERROR(regressor->ResolveOutputs());
  return regressor;
}

BlazePoseRegressor::BlazePoseRegressor(const BlazePoseOptions& options,
                                       std::unique_ptr<infer::Interpreter> detector,
                                       std::vector<std::unique_ptr<infer::Interpreter>> landmarkers)
    : options_(options),
      detector_(std::move(detector)),
      landmarkers_(std::move(landmarkers)),
      anchors_(GenerateSsdAnchors(SsdAnchorOptions{})),
      tracks_(options.people) {}

Status BlazePoseRegressor::ResolveOutputs() {
  VNECT_RETURN_IF_ERROR(CheckInput(*detector_, kDetectorInputSize, "pose_detection.tflite"));
  const infer::Interpreter& landmarker = *landmarkers_.front();  // Every copy is one model.
  VNECT_RETURN_IF_ERROR(CheckInput(landmarker, kLandmarkInputSize, "the landmark model"));
  const size_t n = anchors_.size();
  VNECT_ASSIGN_OR_RETURN(det_boxes_, OutputWithSize(*detector_, kDetectorBoxes, n * 12, "detector"));
  VNECT_ASSIGN_OR_RETURN(det_scores_, OutputWithSize(*detector_, kDetectorScores, n, "detector"));
  VNECT_ASSIGN_OR_RETURN(lm_landmarks_, OutputWithSize(landmarker, kLandmarks,
                                                       kNumModelLandmarks * 5, "landmark model"));
  VNECT_ASSIGN_OR_RETURN(lm_flag_, OutputWithSize(landmarker, kPoseFlag, 1, "landmark model"));
  VNECT_ASSIGN_OR_RETURN(lm_heatmap_, OutputWithSize(landmarker, kHeatmap,
                                                     kHeatmapSize * kHeatmapSize * kNumModelLandmarks, "landmark model"));
  VNECT_ASSIGN_OR_RETURN(lm_world_, OutputWithSize(landmarker, kWorldLandmarks,
                                                   kNumModelLandmarks * 3, "landmark model"));
  return OkStatus();
}

StatusOr<std::vector<PoseDetection>> BlazePoseRegressor::Detect(const cv::Mat& bgr_image) {
  const int width = bgr_image.cols, height = bgr_image.rows;
  const std::vector<RotatedRect> regions = SearchRegions(width, height);
  // One person: MediaPipe's search of the whole image alone.
  if (options_.people.max_people == 1) return DetectIn(bgr_image, regions.front());
  std::vector<PoseDetection> all;
  for (const RotatedRect& region : regions) {
    VNECT_ASSIGN_OR_RETURN(const std::vector<PoseDetection> found, DetectIn(bgr_image, region));
    for (const PoseDetection& d : found) all.push_back(DetectionInImage(d, region, width, height));
  }
  return WeightedNonMaxSuppression(std::move(all), options_.nms_iou_threshold);
}

StatusOr<std::vector<PoseDetection>> BlazePoseRegressor::DetectIn(const cv::Mat& bgr_image,
                                                                  RotatedRect roi) {
  // The region, letterboxed to a square with a zero border that maps to −1.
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
  for (PoseDetection& detection : detections) {
    detection = RemoveDetectionLetterbox(detection, padding);
  }
  return detections;
}

StatusOr<BlazePoseResult> BlazePoseRegressor::LandmarksInRoi(infer::Interpreter& landmarker,
                                                             const cv::Mat& bgr_image,
                                                             const NormalizedRect& roi) {
  const int width = bgr_image.cols, height = bgr_image.rows;
  RotatedRect roi_px = ToPixels(roi, width, height);
  const LetterboxPadding padding = PadRoiToAspect(kLandmarkInputSize, kLandmarkInputSize, &roi_px);
  TensorTransformOptions transform;
  transform.output_width = transform.output_height = kLandmarkInputSize;
  transform.border = BorderMode::kReplicate;
  ImageToTensor(bgr_image, roi_px, transform, landmarker.input_data(0));
  VNECT_RETURN_IF_ERROR(landmarker.Invoke());

  BlazePoseResult result;
  result.roi = roi;
  result.pose_presence = landmarker.output_data(lm_flag_)[0];
  if (result.pose_presence < options_.min_pose_presence) return result;
  result.detected = true;

  std::vector<Landmark> landmarks = DecodeLandmarks(
      std::span<const float>(landmarker.output_data(lm_landmarks_), kNumModelLandmarks * 5),
      kLandmarkInputSize);
  const std::vector<Landmark> raw_landmarks = landmarks;  // Visibility source for world points.
  RefineLandmarksFromHeatmap(
      std::span<const float>(landmarker.output_data(lm_heatmap_), kHeatmapSize * kHeatmapSize * kNumModelLandmarks),
      kHeatmapSize, kHeatmapSize, kHeatmapKernelSize, kHeatmapMinConfidence, &landmarks);
  RemoveLandmarkLetterbox(padding, &landmarks);
  ProjectLandmarksToImage(roi, &landmarks);
  std::vector<Landmark> world = DecodeWorldLandmarks(
      std::span<const float>(landmarker.output_data(lm_world_), kNumModelLandmarks * 3), roi,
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

StatusOr<std::vector<BlazePoseResult>> BlazePoseRegressor::LandmarksInRois(
    const cv::Mat& bgr_image, const std::vector<NormalizedRect>& rois, ParallelRunner& runner) {
  if (runner.workers() > static_cast<int>(landmarkers_.size())) {
    return InternalError("the BlazePose regressor has " + std::to_string(landmarkers_.size()) +
                         " landmark networks for " + std::to_string(runner.workers()) +
                         " workers");
  }
  std::vector<StatusOr<BlazePoseResult>> passes(rois.size(), InternalError("not run"));
  runner.Run(static_cast<int>(rois.size()), [&](int i, int worker) {
    passes[i] = LandmarksInRoi(*landmarkers_[worker], bgr_image, rois[i]);
  });
  std::vector<BlazePoseResult> results;
  for (StatusOr<BlazePoseResult>& pass : passes) {
    VNECT_RETURN_IF_ERROR(pass.status());
    results.push_back(std::move(pass).value());
  }
  return results;
}

StatusOr<std::vector<BlazePosePerson>> BlazePoseRegressor::ProcessPeople(const cv::Mat& bgr_image,
                                                                         int64_t timestamp_us,
                                                                         ParallelRunner& runner) {
  VNECT_RETURN_IF_ERROR(CheckImage(bgr_image));
  if (!options_.tracking) Reset();  // Photos: everyone from the detector, every time.
  // Everyone followed into this frame: a landmark pass each in the region their landmarks placed.
  const std::vector<int> ids = tracks_.live_ids();
  std::vector<NormalizedRect> rois;
  for (int id : ids) rois.push_back(followed_.at(id).roi);
  VNECT_ASSIGN_OR_RETURN(std::vector<BlazePoseResult> passes,
                         LandmarksInRois(bgr_image, rois, runner));
  std::map<int, PersonSighting> seen;
  std::vector<BlazePosePerson> people;
  for (size_t i = 0; i < ids.size(); ++i) {
    // Not found: like MediaPipe, nobody is reported in their region now, and they are searched
    // for from the next frame on.
    if (!passes[i].detected) continue;
    seen[ids[i]] = SightingOf(passes[i]);
    people.push_back(BlazePosePerson{.id = ids[i], .result = std::move(passes[i])});
  }
  for (int id : tracks_.Follow(timestamp_us, seen)) {
    followed_.erase(id);
    std::erase_if(people, [id](const BlazePosePerson& p) { return p.id == id; });
  }
  detector_ran_ = tracks_.DetectorDue();
  if (detector_ran_) VNECT_RETURN_IF_ERROR(FindNewcomers(bgr_image, timestamp_us, runner, people));
  PlaceNextRegions(bgr_image.cols, bgr_image.rows, timestamp_us, people);
  std::sort(people.begin(), people.end(),
            [](const BlazePosePerson& a, const BlazePosePerson& b) { return a.id < b.id; });
  return people;
}

Status BlazePoseRegressor::FindNewcomers(const cv::Mat& bgr_image, int64_t timestamp_us,
                                         ParallelRunner& runner,
                                         std::vector<BlazePosePerson>& people) {
  const int width = bgr_image.cols, height = bgr_image.rows;
  VNECT_ASSIGN_OR_RETURN(const std::vector<PoseDetection> detections, Detect(bgr_image));
  tracks_.DetectorRan();
  const bool several = options_.people.max_people > 1;
  // The best detections of people not yet followed, as many as there is room for.
  std::vector<PoseDetection> candidates;
  for (const PoseDetection& detection : detections) {
    if (people.size() + candidates.size() >= static_cast<size_t>(options_.people.max_people)) break;
    if (tracks_.Tracks(SightingOf(detection, width, height))) continue;
    candidates.push_back(detection);
  }
  VNECT_ASSIGN_OR_RETURN(const std::vector<PoseDetection> hidden,
                         AdmitNewcomers(bgr_image, candidates, /*masked=*/false, timestamp_us,
                                        runner, people));
  if (!several || hidden.empty() ||
      people.size() >= static_cast<size_t>(options_.people.max_people)) {
    return OkStatus();
  }
  // A detection whose pass found someone already followed: the person it saw may be behind them
  // (the landmark network follows the nearer of two overlapping people). Once more in the same
  // region, with everyone found painted out (person_mask.h).
  std::vector<const BlazePoseResult*> bodies;
  for (const BlazePosePerson& person : people) bodies.push_back(&person.result);
  const cv::Mat masked = MaskPeople(bgr_image, bodies);
  return AdmitNewcomers(masked, hidden, /*masked=*/true, timestamp_us, runner, people).status();
}

StatusOr<std::vector<PoseDetection>> BlazePoseRegressor::AdmitNewcomers(
    const cv::Mat& bgr_image, const std::vector<PoseDetection>& candidates, bool masked,
    int64_t timestamp_us, ParallelRunner& runner, std::vector<BlazePosePerson>& people) {
  const int width = bgr_image.cols, height = bgr_image.rows;
  const bool several = options_.people.max_people > 1;
  std::vector<NormalizedRect> rois;
  for (const PoseDetection& detection : candidates) {
    rois.push_back(RoiFromAlignmentPoints(detection.keypoints[0], detection.keypoints[1], width,
                                          height, options_.roi_scale));
  }
  VNECT_ASSIGN_OR_RETURN(std::vector<BlazePoseResult> passes,
                         LandmarksInRois(bgr_image, rois, runner));
  std::vector<PoseDetection> on_someone_followed;
  for (size_t i = 0; i < candidates.size(); ++i) {
    BlazePoseResult& result = passes[i];
    if (!result.detected) continue;
    if (several && candidates[i].score < options_.min_newcomer_score &&
        result.pose_presence < options_.min_newcomer_presence) {
      continue;
    }
    const PersonSighting sighting = SightingOf(result);
    // Two detections of one person, or one behind another; with everyone painted out, only a
    // pass that found someone's landmarks again.
    if (masked ? tracks_.LandsOnSomeoneFollowed(sighting) : tracks_.Tracks(sighting)) {
      on_someone_followed.push_back(candidates[i]);
      continue;
    }
    const std::optional<PersonTracks::Admission> admitted = tracks_.Add(timestamp_us, sighting);
    if (!admitted) break;
    result.from_detector = true;
    result.detection = candidates[i];
    followed_[admitted->id] = FollowedPerson{};
    people.push_back(BlazePosePerson{
        .id = admitted->id, .new_person = admitted->new_person, .result = std::move(result)});
  }
  return on_someone_followed;
}

void BlazePoseRegressor::PlaceNextRegions(int width, int height, int64_t timestamp_us,
                                          std::vector<BlazePosePerson>& people) {
  for (BlazePosePerson& person : people) {
    BlazePoseResult& result = person.result;
    FollowedPerson& followed = followed_.at(person.id);
    std::array<Point2f, 2> aux = result.auxiliary_px;
    if (options_.smooth_region) aux = followed.smoother.Apply(aux, timestamp_us);
    result.next_roi = RoiFromAlignmentPoints({aux[0].x / width, aux[0].y / height},
                                             {aux[1].x / width, aux[1].y / height}, width, height,
                                             options_.roi_scale);
    const NormalizedRect& next = *result.next_roi;
    if (std::isfinite(next.x_center) && std::isfinite(next.y_center) &&
        std::isfinite(next.rotation) && next.width > 0.0f && next.height > 0.0f &&
        std::isfinite(next.width)) {
      followed.roi = next;
    } else {
      tracks_.Lose(person.id);  // A degenerate region: search the whole image next.
      followed_.erase(person.id);
    }
  }
}

StatusOr<BlazePoseResult> BlazePoseRegressor::ProcessFrame(const cv::Mat& bgr_image,
                                                           int64_t timestamp_us) {
  SequentialRunner sequential;
  VNECT_ASSIGN_OR_RETURN(std::vector<BlazePosePerson> people,
                         ProcessPeople(bgr_image, timestamp_us, sequential));
  if (!people.empty()) return std::move(people.front().result);
  BlazePoseResult none;
  none.from_detector = detector_ran_;
  return none;
}

StatusOr<std::vector<PersonEstimate>> BlazePoseRegressor::Process(const cv::Mat& bgr_image,
                                                                  int64_t timestamp_us) {
  SequentialRunner sequential;
  return ProcessWith(bgr_image, timestamp_us, sequential);
}

StatusOr<std::vector<PersonEstimate>> BlazePoseRegressor::ProcessWith(const cv::Mat& bgr_image,
                                                                      int64_t timestamp_us,
                                                                      ParallelRunner& runner) {
  VNECT_ASSIGN_OR_RETURN(std::vector<BlazePosePerson> found,
                         ProcessPeople(bgr_image, timestamp_us, runner));
  std::vector<PersonEstimate> people;
  for (const BlazePosePerson& person : found) {
    const BlazePoseResult& result = person.result;
    PersonEstimate& estimate = people.emplace_back();
    estimate.track_id = person.id;
    estimate.new_person = person.new_person;
    estimate.from_detector = result.from_detector;
    estimate.box = RoiBounds(result.roi, bgr_image.cols, bgr_image.rows);
    estimate.landmarks = NetworkLandmarks(result.landmarks, result.world_landmarks);
    LandmarksToJoints(result.landmarks, result.world_landmarks, &estimate.keypoints_2d,
                      &estimate.joints_3d_mm);
  }
  return people;
}

void BlazePoseRegressor::Reset() {
  tracks_.Reset();
  followed_.clear();
}

std::string BlazePoseRegressor::name() const {
  return std::string("blazepose-") + LandmarkModelName(options_.model);
}

}  // namespace vnect::blazepose
