// `vnect detect --image IMG [--model lite|full|heavy|vnect:DESC.json] [--json out.json]
// [--draw out.png] [--max-people N] [--hands]`: runs the BlazePose GHUM regressor on one photo
// (detector every time, as MediaPipe's static mode) and writes the 21 joints and the 33 landmarks
// (docs/blazepose.md has the JSON format), of up to N people (docs/data_formats.md), with --hands
// also each person's hands (docs/hands.md); with a location-map network (docs/location_map.md,
// one person) the 21 joints and the box.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "command_registry.h"
#include "hand_model_option.h"
#include "vnect/io/hands_json.h"
#include "vnect/pipeline/regressor_factory.h"
#include "vnect/regressor/blazepose/blazepose_drawing.h"
#include "vnect/regressor/blazepose/blazepose_regressor.h"
#include "vnect/regressor/blazepose/joint_mapping.h"
#include "vnect/regressor/hands/hand_tracker.h"
#include "vnect/video/overlay.h"

namespace vnect::app {
namespace {

StatusOr<cv::Mat> ReadImage(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    return NotFoundError("image '" + path + "' does not exist or is not a file");
  }
  if (std::filesystem::file_size(path, error) == 0) {
    return InvalidArgumentError("image '" + path + "' is an empty file");
  }
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty()) {
    return InvalidArgumentError("'" + path + "' is not an image OpenCV can decode (JPEG, PNG, ...)");
  }
  return image;
}

// The fields every network gives: image_size, detected, keypoints_2d, joints_3d; `person` is
// nullptr when nobody was found.
nlohmann::json JointsJson(const cv::Mat& image, const PersonEstimate* person) {
  nlohmann::json j;
  j["image_size"] = {image.cols, image.rows};
  j["detected"] = person != nullptr;
  nlohmann::json keypoints = nlohmann::json::array(), joints = nlohmann::json::array();
  if (person != nullptr) {
    for (int i = 0; i < kNumJoints; ++i) {
      const Keypoint2D& k = person->keypoints_2d[i];
      keypoints.push_back({k.px.x(), k.px.y(), k.confidence});
      const Eigen::Vector3d& p = person->joints_3d_mm[i];
      joints.push_back({p.x(), p.y(), p.z()});
    }
  }
  j["keypoints_2d"] = keypoints;
  j["joints_3d"] = joints;
  return j;
}

Status WriteJson(const nlohmann::json& j, const std::string& json_path) {
  std::ofstream file(json_path);
  file << j.dump(1) << "\n";
  if (!file) return UnavailableError("cannot write '" + json_path + "'");
  return OkStatus();
}

Status WriteDrawing(const cv::Mat& drawing, const std::string& draw_path) {
  bool written = false;
  try {  // OpenCV reports an unknown extension by throwing.
    written = cv::imwrite(draw_path, drawing);
  } catch (const cv::Exception& e) {
    return InvalidArgumentError("cannot write drawing '" + draw_path + "': " + e.what());
  }
  if (!written) return UnavailableError("cannot write drawing '" + draw_path + "'");
  return OkStatus();
}

// The 21 joints of one BlazePose result.
PersonEstimate JointsOf(const blazepose::BlazePoseResult& result) {
  PersonEstimate person;
  blazepose::LandmarksToJoints(result.landmarks, result.world_landmarks, &person.keypoints_2d,
                               &person.joints_3d_mm);
  return person;
}

nlohmann::json ResultJson(const cv::Mat& image, const blazepose::BlazePoseResult& result,
                          const PersonEstimate* person) {
  nlohmann::json j = JointsJson(image, person);
  nlohmann::json landmarks = nlohmann::json::array(), world = nlohmann::json::array();
  if (result.detected) {
    for (const blazepose::Landmark& l : result.landmarks) {
      landmarks.push_back({l.x, l.y, l.z, l.visibility, l.presence});
    }
    for (const blazepose::Landmark& l : result.world_landmarks) world.push_back({l.x, l.y, l.z});
  }
  j["landmarks"] = landmarks;
  j["world_landmarks"] = world;
  return j;
}

// MediaPipe Holistic's hand path on the person's body landmarks (static mode: no tracking).
StatusOr<Hands> FindHands(const cv::Mat& image, const blazepose::BlazePoseOptions& options,
                          hands::HandLandmarkModel hand_model,
                          const blazepose::BlazePoseResult& result) {
  hands::HandModelOptions models;
  models.model_dir = options.model_dir;
  models.landmark_model = hand_model;
  models.num_threads = options.num_threads;
  hands::HandTrackerOptions tracking;
  tracking.tracking = false;
  VNECT_ASSIGN_OR_RETURN(auto tracker, hands::HandTracker::Create(models, tracking));
  if (!result.detected) return Hands();
  // What the hand path reads of the body: the landmarks' pixels and visibilities.
  std::vector<NetworkLandmark> body(result.landmarks.size());
  for (size_t i = 0; i < body.size(); ++i) {
    body[i].px = Eigen::Vector2d(result.landmarks[i].x, result.landmarks[i].y);
    body[i].visibility = result.landmarks[i].visibility;
  }
  return tracker->Process(image, /*track_id=*/0, body);
}

const char* HandState(const std::optional<HandObservation>& hand) {
  return !hand ? "not looked for" : hand->tracked ? "found" : "not found";
}

// Several people (--max-people > 1): {"image_size", "people": [{"id", …the single-person
// fields but "image_size" and "detected"…}]}; the drawing has everyone, each with their id.
Status RunPeople(const std::string& image_path, const cv::Mat& image,
                 const std::vector<blazepose::BlazePosePerson>& people,
                 const blazepose::BlazePoseOptions& options,
                 std::optional<hands::HandLandmarkModel> hand_model, const std::string& json_path,
                 const std::string& draw_path) {
  nlohmann::json j;
  j["image_size"] = {image.cols, image.rows};
  j["people"] = nlohmann::json::array();
  cv::Mat drawing = image;
  for (const blazepose::BlazePosePerson& person : people) {
    const PersonEstimate joints = JointsOf(person.result);
    nlohmann::json fields = ResultJson(image, person.result, &joints);
    fields.erase("image_size");
    fields.erase("detected");
    fields["id"] = person.id;
    fields["detector_score"] = person.result.detection ? person.result.detection->score : 0.0f;
    fields["pose_presence"] = person.result.pose_presence;
    if (hand_model) {
      VNECT_ASSIGN_OR_RETURN(const Hands hands,
                             FindHands(image, options, *hand_model, person.result));
      fields["hands"] = jsonl::HandsToJson(hands);
    }
    j["people"].push_back(std::move(fields));
    if (draw_path.empty()) continue;
    drawing = blazepose::DrawBlazePose(drawing, person.result, joints.keypoints_2d);
    const auto bounds = std::minmax_element(
        person.result.landmarks.begin(), person.result.landmarks.end(),
        [](const blazepose::Landmark& a, const blazepose::Landmark& b) { return a.y < b.y; });
    const float left = std::min_element(person.result.landmarks.begin(),
                                        person.result.landmarks.end(),
                                        [](const auto& a, const auto& b) { return a.x < b.x; })->x;
    const cv::Point origin(static_cast<int>(std::max(0.0f, left)),
                           static_cast<int>(std::max(16.0f, bounds.first->y - 8)));
    const double scale = std::max(0.5, image.rows / 800.0);
    cv::putText(drawing, "id " + std::to_string(person.id), origin, cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::putText(drawing, "id " + std::to_string(person.id), origin, cv::FONT_HERSHEY_SIMPLEX, scale,
                PersonColour(person.id), 2, cv::LINE_AA);
  }
  if (!json_path.empty()) VNECT_RETURN_IF_ERROR(WriteJson(j, json_path));
  if (!draw_path.empty()) VNECT_RETURN_IF_ERROR(WriteDrawing(drawing, draw_path));
  std::printf("%s: %zu %s found, %dx%d\n", image_path.c_str(), people.size(),
              people.size() == 1 ? "person" : "people", image.cols, image.rows);
  return OkStatus();
}

// `hand_model`: the hand landmark network of --hands; none: no hands looked for.
Status Run(const std::string& image_path, const blazepose::BlazePoseOptions& options,
           std::optional<hands::HandLandmarkModel> hand_model, const std::string& json_path,
           const std::string& draw_path) {
  VNECT_ASSIGN_OR_RETURN(const cv::Mat image, ReadImage(image_path));
  VNECT_ASSIGN_OR_RETURN(auto regressor, blazepose::BlazePoseRegressor::Create(options));
  SequentialRunner sequential;
  VNECT_ASSIGN_OR_RETURN(const std::vector<blazepose::BlazePosePerson> people,
                         regressor->ProcessPeople(image, /*timestamp_us=*/0, sequential));
  if (options.people.max_people > 1) {
    return RunPeople(image_path, image, people, options, hand_model, json_path, draw_path);
  }
  const blazepose::BlazePoseResult result =
      people.empty() ? blazepose::BlazePoseResult{} : people.front().result;
  const PersonEstimate person = result.detected ? JointsOf(result) : PersonEstimate{};
  const PersonEstimate* found = result.detected ? &person : nullptr;
  // Loaded before anything is written, so that a missing hand model leaves no output behind.
  std::optional<Hands> hands;
  if (hand_model) {
    VNECT_ASSIGN_OR_RETURN(hands, FindHands(image, options, *hand_model, result));
  }
  if (!json_path.empty()) {
    nlohmann::json j = ResultJson(image, result, found);
    if (hands) j["hands"] = jsonl::HandsToJson(*hands);
    VNECT_RETURN_IF_ERROR(WriteJson(j, json_path));
  }
  if (!draw_path.empty()) {
    VNECT_RETURN_IF_ERROR(
        WriteDrawing(blazepose::DrawBlazePose(image, result, person.keypoints_2d), draw_path));
  }
  if (result.detected) {
    std::printf("%s: person found (detector score %.3f, pose presence %.3f), %dx%d\n",
                image_path.c_str(), result.detection ? result.detection->score : 0.0f,
                result.pose_presence, image.cols, image.rows);
  } else {
    std::printf("%s: no person found\n", image_path.c_str());
  }
  if (hands) {
    std::printf("hands: left %s, right %s\n", HandState(hands->left), HandState(hands->right));
  }
  return OkStatus();
}

// A location-map network (`--model vnect:DESC.json`): the 21 joints and the region it looked at,
// drawn like `vnect run`'s overlay (2D skeleton and a small view of the root-relative 3D).
Status RunLocationMap(const std::string& image_path, const std::string& spec,
                      const RegressorFactoryOptions& factory_options, const std::string& json_path,
                      const std::string& draw_path) {
  VNECT_ASSIGN_OR_RETURN(const cv::Mat image, ReadImage(image_path));
  VNECT_ASSIGN_OR_RETURN(auto regressor, CreatePoseRegressor(spec, factory_options));
  VNECT_ASSIGN_OR_RETURN(const std::vector<PersonEstimate> people,
                         regressor->Process(image, /*timestamp_us=*/0));
  const PersonEstimate* person = people.empty() ? nullptr : &people.front();
  if (!json_path.empty()) {
    nlohmann::json j = JointsJson(image, person);
    if (person != nullptr) {
      j["box"] = {person->box.x_min, person->box.y_min, person->box.x_max, person->box.y_max};
    }
    VNECT_RETURN_IF_ERROR(WriteJson(j, json_path));
  }
  if (!draw_path.empty()) {
    SkeletonPose pose;
    if (person != nullptr) {
      pose.state = TrackingState::kDetected;
      pose.keypoints_2d = person->keypoints_2d;
      pose.box = person->box;
      pose.joints_3d_mm = person->joints_3d_mm;
    }
    VNECT_RETURN_IF_ERROR(
        WriteDrawing(DrawOverlay(image, pose, nullptr, OverlayOptions{}), draw_path));
  }
  std::printf("%s: %s (%s), %dx%d\n", image_path.c_str(),
              person != nullptr ? "person found" : "no person found", regressor->name().c_str(),
              image.cols, image.rows);
  return OkStatus();
}

int RunDetect(int argc, char** argv) {
  CLI::App app("Find people in a photo with BlazePose GHUM: 21 joints (2D px + 3D mm) and "
               "MediaPipe's 33 landmarks.");
  std::string image_path, model_name = "full", json_path, draw_path;
  blazepose::BlazePoseOptions options;
  options.model_dir = DefaultModelDir();
  options.tracking = false;
  app.add_option("--image", image_path, "photo to read (anything OpenCV decodes)")->required();
  app.add_option("--model", model_name,
                 "BlazePose landmark network (lite, full, heavy) or vnect:DESC.json (a location-map "
                 "network's description)")
      ->capture_default_str();
  app.add_option("--json", json_path, "write the result here as JSON");
  app.add_option("--draw", draw_path, "write the photo with the landmarks drawn here (.png, .jpg)");
  app.add_option("--model-dir", options.model_dir,
                 "folder with the .tflite models (scripts/fetch_models.sh; default $VNECT_MODEL_DIR "
                 "or the checkout's models/)")
      ->capture_default_str();
  app.add_option("--threads", options.num_threads, "inference threads")->capture_default_str();
  bool with_hands = false;
  auto* hands_flag =
      app.add_flag("--hands", with_hands,
                   "also find both hands (MediaPipe Holistic's hand path; BlazePose models only)");
  std::string hand_model;
  AddHandModelOption(app, hands_flag, &hand_model);
  app.add_option("--max-people", options.people.max_people,
                 "find up to N people (BlazePose); above 1 the JSON lists them as \"people\" "
                 "with their ids")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  Status status;
  if (auto spec = ParseRegressorSpec(model_name); !spec.ok()) {
    status = spec.status();
  } else if (Status people = CheckMaxPeople(*spec, options.people.max_people); !people.ok()) {
    status = people;
  } else if (model_name.rfind("vnect:", 0) == 0) {
    const RegressorFactoryOptions factory_options{.model_dir = options.model_dir,
                                                  .num_threads = options.num_threads,
                                                  .hands = with_hands};
    status = RunLocationMap(image_path, model_name, factory_options, json_path, draw_path);
  } else {
    options.model = *blazepose::LandmarkModelFromName(model_name);
    status = Run(image_path, options,
                 with_hands ? hands::HandLandmarkModelFromName(hand_model) : std::nullopt,
                 json_path, draw_path);
  }
  if (!status.ok()) {
    std::fprintf(stderr, "vnect detect: %s\n", status.ToString().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("detect", "find people's joints (and BlazePose's landmarks) in a photo",
                       RunDetect);

}  // namespace vnect::app
