#include "vnect/pipeline/run_job.h"

#include <algorithm>
#include <optional>
#include <thread>
#include <utility>

#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/geometry/camera.h"
#include "vnect/geometry/camera_floor.h"
#include "vnect/geometry/floor_frame.h"
#include "vnect/pipeline/cnn_tracker_options.h"
#include "vnect/pipeline/skeleton_tracker_back_end.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect {

Status RunJobOptions::Validate() const {
  if (input.empty()) return InvalidArgumentError("--input is required");
  VNECT_RETURN_IF_ERROR(source.Validate());
  VNECT_ASSIGN_OR_RETURN(const RegressorSpec spec, ParseRegressorSpec(model));
  VNECT_RETURN_IF_ERROR(regressor.Validate());
  if (max_people < 1 || max_people > 64) return InvalidArgumentError("--max-people must be in [1, 64]");
  VNECT_RETURN_IF_ERROR(CheckMaxPeople(spec, max_people));
  if (!(vertical_fov_deg > 1.0 && vertical_fov_deg < 179.0)) {
    return InvalidArgumentError("--fov-deg must be in (1, 179) degrees");
  }
  if (!(person_height_mm > 500.0 && person_height_mm < 3000.0)) {
    return InvalidArgumentError("--person-height-mm must be a person's height in mm, (500, 3000)");
  }
  if (calibration_frames < 0) return InvalidArgumentError("--calibration-frames must be >= 0");
  if (camera_height_mm.has_value() != camera_pitch_deg.has_value()) {
    return InvalidArgumentError("--camera-height-mm and --camera-pitch-deg go together");
  }
  if (camera_height_mm.has_value()) {
    VNECT_RETURN_IF_ERROR(ToePlaneFromCameraPose(*camera_height_mm, *camera_pitch_deg).status());
  }
  VNECT_RETURN_IF_ERROR(outputs.Validate());
  return pipeline.Validate();
}

namespace {

int Cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

// How many network tasks of a frame run side by side: one thread per person (with --hands, per
// hand: the hand path's tasks), as many as there are cores.
int PersonWorkers(int max_people, bool hands) {
  return std::min(hands ? 2 * max_people : max_people, Cores());
}

// How many back ends run side by side: one per person, as many as there are cores.
int BackEndWorkers(int max_people) { return std::min(max_people, Cores()); }

}  // namespace

StatusOr<std::unique_ptr<RunJob>> RunJob::Create(const RunJobOptions& requested) {
  VNECT_RETURN_IF_ERROR(requested.Validate());
  RunJobOptions options = requested;
  options.outputs.max_people = options.max_people;
  options.regressor.max_people = options.max_people;
  options.regressor.person_workers = options.pipeline.person_workers =
      PersonWorkers(options.max_people, options.regressor.hands);
  options.pipeline.back_end_workers = BackEndWorkers(options.max_people);
  std::unique_ptr<RunJob> job(new RunJob());
  job->options_ = options;
  // A floor that is not a plane fails here, before the video is opened.
  VNECT_ASSIGN_OR_RETURN(const std::optional<GroundPlane> given_floor,
                         GivenToePlane(options.camera_path, options.camera_height_mm,
                                       options.camera_pitch_deg));
  if (options.height_from_floor && !given_floor.has_value()) {
    return InvalidArgumentError(
        "--height-from-floor needs a known floor: --camera-height-mm and --camera-pitch-deg, or a "
        "floor in the --camera file");
  }

  // Cheap checks first: the input, the camera file, the outputs; then the networks.
  VNECT_ASSIGN_OR_RETURN(job->source_, OpenFrameSource(options.input, options.source));
  const cv::Size size = job->source_->frame_size();
  std::optional<PinholeCamera> camera;
  if (!options.camera_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(camera, PinholeCamera::FromOpenCvYaml(options.camera_path));
    if (camera->width() != size.width || camera->height() != size.height) {
      return InvalidArgumentError(
          "--camera '" + options.camera_path + "' is calibrated for " +
          std::to_string(camera->width()) + "x" + std::to_string(camera->height()) +
          " images, but " + options.input + " has " + std::to_string(size.width) + "x" +
          std::to_string(size.height));
    }
  } else {
    VNECT_ASSIGN_OR_RETURN(camera,
                           PinholeCamera::FromVerticalFov(options.vertical_fov_deg, size.width,
                                                          size.height));
  }
  VNECT_ASSIGN_OR_RETURN(
      job->outputs_,
      OpenRunOutputs(options.outputs,
                     StreamInfo{.fps = job->source_->fps(),
                                .frame_size = size,
                                .topology = options.regressor.hands ? BodyWithHandsTopology()
                                                                    : SkeletonTopology::Body()}));

  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<PoseRegressor> regressor,
                         CreatePoseRegressor(options.model, options.regressor));
  SkeletonTrackerOptions tracker_options = CnnTrackerOptions(options.smoothing);
  tracker_options.camera = camera;
  tracker_options.person_height_mm = options.person_height_mm;
  tracker_options.calibration_frames = options.calibration_frames;
  tracker_options.grounding.given_floor = given_floor;
  tracker_options.height_from_given_floor = options.height_from_floor;
  tracker_options.grounding.lock_feet = options.lock_feet;
  tracker_options.pose_prior = options.pose_prior;
  // The regressor's hand landmarks are fitted as fingers (docs/fitting.md, "Fingers").
  tracker_options.hands.enabled = options.regressor.hands;
  VNECT_ASSIGN_OR_RETURN(const RegressorSpec spec, ParseRegressorSpec(options.model));
  if (spec.kind == RegressorSpec::Kind::kBlazePose) {
    VNECT_ASSIGN_OR_RETURN(tracker_options.skeleton, BlazePoseSkeleton(options.person_height_mm));
  }
  // Each person who appears gets a tracker of their own, made with these options.
  BackEndFactory make_back_end = [tracker_options, camera = *camera]()
      -> StatusOr<std::unique_ptr<PoseBackEnd>> {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<SkeletonTracker> tracker,
                           SkeletonTracker::Create(tracker_options));
    return std::unique_ptr<PoseBackEnd>(
        std::make_unique<SkeletonTrackerBackEnd>(std::move(tracker), camera));
  };
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<FrameProcessor> processor,
                         FrameProcessor::Create(std::move(regressor), std::move(make_back_end)));
  VNECT_ASSIGN_OR_RETURN(job->pipeline_, Pipeline::Create(options.pipeline, std::move(processor)));
  return job;
}

RunJob::~RunJob() = default;

Status RunJob::Run(const Observer& observer, PipelineSummary* summary) {
  CHECK(!ran_) << "Run() called twice";
  ran_ = true;
  VNECT_RETURN_IF_ERROR(pipeline_->Run(*source_, *outputs_, observer, summary));
  if (summary->frames == 0) return OutOfRangeError("no frame was processed");
  return OkStatus();
}

}  // namespace vnect
