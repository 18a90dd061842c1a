// `vnect fit`: the kinematic back end (paper §4.2) on a file of per-frame observations.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "command_registry.h"
#include "height_from_floor_option.h"
#include "vnect/fitting/raw_baseline.h"
#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/geometry/camera_floor.h"
#include "vnect/io/animation_file.h"
#include "vnect/io/atomic_output_file.h"
#include "vnect/io/bvh_writer.h"
#include "vnect/io/observation_jsonl.h"
#include "vnect/io/pose_jsonl.h"
#include "vnect/output/floor_summary.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect::app {
namespace {

int Fail(const Status& status) {
  std::fprintf(stderr, "vnect fit: %s\n", status.ToString().c_str());
  return 1;
}

StatusOr<Eigen::Vector2i> ParseImageSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w <= 0 || h <= 0) {
    return InvalidArgumentError("--image-size must look like 1280x720, got '" + text + "'");
  }
  return Eigen::Vector2i(w, h);
}

// The BVH frame interval: the median timestamp step (robust to missing frames).
double MedianFrameTimeS(const std::vector<Observation>& observations) {
  std::vector<int64_t> steps;
  for (size_t i = 1; i < observations.size(); ++i) {
    steps.push_back(observations[i].timestamp_us - observations[i - 1].timestamp_us);
  }
  if (steps.empty()) return 1.0 / 30.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2] * 1e-6;
}

int RunFit(int argc, char** argv) {
  CLI::App app(
      "Fit the kinematic skeleton to per-frame 2D/3D joint observations (paper §4.2: 1-Euro "
      "filters, retargeting, Levenberg–Marquardt fit of joint angles and root) and write one "
      "pose line per input frame.");
  std::string observations_path, camera_path, image_size_text, out_path, bvh_path;
  double fov_deg = PinholeCamera::kDefaultVerticalFovDeg;
  double person_height_mm = Skeleton::kDefaultPersonHeightMm;
  int calibration_frames = 100;
  bool raw = false;
  bool no_grounding = false;
  std::string lower_body = fitting::LowerBodyPoseName(fitting::PosePriorOptions().lower_body);
  app.add_option("--observations", observations_path, "observation JSON Lines file")->required();
  auto* camera_option =
      app.add_option("--camera", camera_path,
                     "OpenCV calibration YAML (camera_matrix, image size; optional floor)");
  auto* fov_option = app.add_option("--fov-deg", fov_deg, "vertical field of view when there is no "
                                                          "calibration (degrees)");
  auto* size_option = app.add_option("--image-size", image_size_text,
                                     "image size WxH for --fov-deg (default: the observations')");
  camera_option->excludes(fov_option)->excludes(size_option);
  auto* height_option = app.add_option(
      "--person-height-mm", person_height_mm,
      "the person's height in mm; when given, the calibrated skeleton is scaled to it, otherwise "
      "it keeps the observations' metric scale");
  app.add_option("--calibration-frames", calibration_frames,
                 "first frames whose 3D joints calibrate the bone lengths; 0 = default proportions")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--lower-body", lower_body,
                 "pose that holds legs the network does not see: stand, sit, or free (fit the "
                 "network's guess)")
      ->capture_default_str();
  app.add_option("--out", out_path, "output pose JSON Lines file")->required();
  app.add_option("--bvh", bvh_path, "also write the skeleton animation as BVH (centimetres)");
  std::string gltf_path, vrma_path;
  app.add_option("--gltf", gltf_path, "also write the motion as binary glTF with a skinned mannequin");
  app.add_option("--vrma", vrma_path, "also write the motion as VRM Animation (any VRM 1.0 avatar)");
  app.add_flag("--raw", raw,
               "write the raw per-frame baseline instead: observed 3D joints at the least-squares "
               "root, no filtering or fitting");
  std::string bvh_frame = "world";
  app.add_option("--bvh-frame", bvh_frame,
                 "world: the BVH stands on the estimated floor (Y up); camera: in the camera's frame")
      ->check(CLI::IsMember({"world", "camera"}));
  std::optional<double> camera_height_mm, camera_pitch_deg;
  auto* height_of_camera = app.add_option(
      "--camera-height-mm", camera_height_mm,
      "the camera's height above the floor, mm (with --camera-pitch-deg: a known floor)");
  app.add_option("--camera-pitch-deg", camera_pitch_deg, "the camera's downward pitch, degrees")
      ->needs(height_of_camera);
  height_of_camera->needs("--camera-pitch-deg");
  bool height_from_floor = false;
  AddHeightFromFloorFlag(app, &height_from_floor);
  app.add_flag("--no-grounding", no_grounding,
               "no floor, foot contacts or foot locking: the filtered fit as it is");
  CLI11_PARSE(app, argc, argv);
  const StatusOr<fitting::LowerBodyPose> lower_body_pose = fitting::ParseLowerBodyPose(lower_body);
  if (!lower_body_pose.ok()) return Fail(lower_body_pose.status());
  for (const auto& [flag, path] : {std::pair{"--bvh", bvh_path}, std::pair{"--gltf", gltf_path},
                                   std::pair{"--vrma", vrma_path}}) {
    if (raw && !path.empty()) {
      return Fail(InvalidArgumentError(std::string(flag) +
                                       " needs a fitted skeleton; it cannot be used with --raw"));
    }
  }

  // Everything is read and checked before any output is created.
  const StatusOr<std::optional<GroundPlane>> given_floor =
      GivenToePlane(camera_path, camera_height_mm, camera_pitch_deg);
  if (!given_floor.ok()) return Fail(given_floor.status());
  StatusOr<std::vector<Observation>> observations = ReadObservations(observations_path);
  if (!observations.ok()) return Fail(observations.status());
  if (observations->empty()) {
    return Fail(InvalidArgumentError(observations_path + ": no observations"));
  }

  std::optional<PinholeCamera> camera;
  if (!camera_path.empty()) {
    auto from_file = PinholeCamera::FromOpenCvYaml(camera_path);
    if (!from_file.ok()) return Fail(from_file.status());
    camera = *from_file;
  } else {
    Eigen::Vector2i size = observations->front().image_size;
    if (!image_size_text.empty()) {
      auto parsed = ParseImageSize(image_size_text);
      if (!parsed.ok()) return Fail(parsed.status());
      size = *parsed;
    }
    auto from_fov = PinholeCamera::FromVerticalFov(fov_deg, size.x(), size.y());
    if (!from_fov.ok()) return Fail(from_fov.status().WithContext("--fov-deg/--image-size"));
    camera = *from_fov;
  }
  for (size_t i = 0; i < observations->size(); ++i) {
    const Observation& o = (*observations)[i];
    if (o.image_size.x() != camera->width() || o.image_size.y() != camera->height()) {
      return Fail(InvalidArgumentError(
          observations_path + ": observation " + std::to_string(i + 1) + " (frame " +
          std::to_string(o.frame) + "): field 'image_size' is " + std::to_string(o.image_size.x()) +
          "x" + std::to_string(o.image_size.y()) + " but the camera's is " +
          std::to_string(camera->width()) + "x" + std::to_string(camera->height())));
    }
  }

  // Observations with the "hands" field (`vnect detect --hands`): fit the fingers too.
  const bool fit_hands =
      !raw && std::any_of(observations->begin(), observations->end(),
                          [](const Observation& o) { return o.hands.left || o.hands.right; });
  // Every output opens before the fit, so a path that cannot be written fails before any work.
  auto out = AtomicOutputFile::Open(out_path);
  if (!out.ok()) return Fail(out.status().WithContext("--out"));
  std::optional<AtomicOutputFile> bvh;
  if (!bvh_path.empty()) {
    auto opened = AtomicOutputFile::Open(bvh_path);
    if (!opened.ok()) return Fail(opened.status().WithContext("--bvh"));
    bvh.emplace(*std::move(opened));
  }
  std::vector<std::unique_ptr<AnimationFile>> animation_files;
  for (const auto& [path, format] : {std::pair{gltf_path, AnimationFormat::kGltf},
                                     std::pair{vrma_path, AnimationFormat::kVrma}}) {
    if (path.empty()) continue;
    auto file = AnimationFile::Open(path, format, MedianFrameTimeS(*observations),
                                    fit_hands ? BodyWithHandsTopology() : SkeletonTopology::Body());
    if (!file.ok()) return Fail(file.status());
    animation_files.push_back(*std::move(file));
  }

  std::vector<SkeletonPose> poses;
  poses.reserve(observations->size());
  std::optional<Skeleton> skeleton;
  double height_before_mm = 0.0;  // The fitted skeleton's, before the first frame.
  if (raw) {
    for (const Observation& o : *observations) poses.push_back(fitting::RawPoseFromObservation(*camera, o));
  } else {
    SkeletonTrackerOptions options;
    options.camera = camera;
    options.person_height_mm = person_height_mm;
    options.calibration_keeps_observed_scale = height_option->count() == 0;
    options.grounding.enabled = !no_grounding;
    options.grounding.given_floor = *given_floor;
    options.height_from_given_floor = height_from_floor;
    options.pose_prior.lower_body = *lower_body_pose;
    options.hands.enabled = fit_hands;
    auto tracker = SkeletonTracker::Create(options);
    if (!tracker.ok()) return Fail(tracker.status());
    if (calibration_frames > 0) {
      const size_t n = std::min<size_t>(calibration_frames, observations->size());
      Status status = (*tracker)->CalibrateFrom(std::span(observations->data(), n));
      if (!status.ok()) return Fail(status.WithContext(observations_path));
    }
    height_before_mm = (*tracker)->skeleton().HeightMm();
    for (size_t i = 0; i < observations->size(); ++i) {
      auto pose = (*tracker)->Process((*observations)[i]);
      if (!pose.ok()) {
        return Fail(pose.status().WithContext(observations_path + ": observation " +
                                              std::to_string(i + 1)));
      }
      poses.push_back(*std::move(pose));
    }
    skeleton = (*tracker)->skeleton();
  }

  PoseLineOptions line_options;
  line_options.rotations = !raw;
  line_options.fit = !raw;
  for (const SkeletonPose& pose : poses) WritePoseLine(pose, out->stream(), line_options);

  if (bvh.has_value()) {
    BvhWriterOptions bvh_options;
    bvh_options.frame_time_s = MedianFrameTimeS(*observations);
    bvh_options.floor_frame = bvh_frame == "world";
    Status status = WriteBvh(*skeleton, poses, bvh_options, bvh->stream());
    if (!status.ok()) return Fail(status.WithContext(bvh_path));
  }
  // The animation files are written (and committed) first, since they can still fail on what they
  // hold; the pose lines and the BVH then appear only when both are complete.
  for (const std::unique_ptr<AnimationFile>& file : animation_files) {
    for (const SkeletonPose& pose : poses) {
      Status added = file->Add(pose);
      if (!added.ok()) return Fail(added);
    }
    Status finished = file->Finish(*skeleton);
    if (!finished.ok()) return Fail(finished);
  }
  Status status = out->Commit();
  if (!status.ok()) return Fail(status);
  if (bvh.has_value()) {
    status = bvh->Commit();
    if (!status.ok()) return Fail(status);
  }
  int tracked = 0;
  FloorSummary floor;
  for (const SkeletonPose& pose : poses) {
    if (pose.state == TrackingState::kUntracked) continue;
    ++tracked;
    floor.Note(pose.frame, pose.ground);
  }
  std::string outputs = out_path;
  for (const std::string& path : {bvh_path, gltf_path, vrma_path}) {
    if (!path.empty()) outputs += ", " + path;
  }
  std::fprintf(stderr, "vnect fit: %zu frames (%d with a person) -> %s\n%s", poses.size(), tracked,
               outputs.c_str(), floor.Line().c_str());
  if (height_from_floor) {
    // The skeleton keeps its height from before the first frame unless the floor gave a measure.
    const double height_mm = skeleton->HeightMm();
    if (std::abs(height_mm - height_before_mm) > 0.5) {
      std::fprintf(stderr, "height: %.0f mm, measured on the floor (%.0f before)\n", height_mm,
                   height_before_mm);
    } else {
      std::fprintf(stderr, "height: not measured (no still feet for 2 s over the floor, or a "
                           "floor more than 30 %% off the person's scale): %.0f mm as given\n",
                   height_mm);
    }
  }
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("fit", "fit the kinematic skeleton to 2D/3D joint observations (JSONL)",
                       RunFit);

}  // namespace vnect::app
