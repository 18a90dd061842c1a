#include "vnect/pipeline/run_job.h"

#include <filesystem>
#include <utility>

#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/geometry/camera.h"
#include "vnect/io/bvh_writer.h"
#include "vnect/pipeline/cnn_tracker_options.h"
#include "vnect/pipeline/skeleton_tracker_back_end.h"

namespace vnect {

Status RunJobOptions::Validate() const {
  if (input.empty()) return InvalidArgumentError("--input is required");
  VNECT_RETURN_IF_ERROR(source.Validate());
  VNECT_RETURN_IF_ERROR(ParseRegressorSpec(model).status());
  VNECT_RETURN_IF_ERROR(regressor.Validate());
  if (!(vertical_fov_deg > 1.0 && vertical_fov_deg < 179.0)) {
    return InvalidArgumentError("--fov-deg must be in (1, 179) degrees");
  }
  if (!(person_height_mm > 500.0 && person_height_mm < 3000.0)) {
    return InvalidArgumentError("--person-height-mm must be a person's height in mm, (500, 3000)");
  }
  if (calibration_frames < 0) return InvalidArgumentError("--calibration-frames must be >= 0");
  if (!bvh_path.empty()) {
    std::error_code ec;
    if (std::filesystem::is_directory(bvh_path, ec)) {
      return InvalidArgumentError("--bvh '" + bvh_path + "' is a folder; give a file name");
    }
  }
  VNECT_RETURN_IF_ERROR(outputs.Validate());
  return pipeline.Validate();
}

StatusOr<std::unique_ptr<RunJob>> RunJob::Create(const RunJobOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  std::unique_ptr<RunJob> job(new RunJob());
  job->options_ = options;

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
  const cv::Matx33d camera_matrix(camera->fx(), 0, camera->cx(), 0, camera->fy(), camera->cy(), 0,
                                  0, 1);
  RunOutputsOptions outputs_options = options.outputs;
  outputs_options.person_height_mm = options.person_height_mm;
  VNECT_ASSIGN_OR_RETURN(job->outputs_, RunOutputs::Open(outputs_options, job->source_->fps(),
                                                         size, camera_matrix));
  if (!options.bvh_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(AtomicOutputFile bvh, AtomicOutputFile::Open(options.bvh_path));
    job->bvh_.emplace(std::move(bvh));
  }

  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<PoseRegressor> regressor,
                         CreatePoseRegressor(options.model, options.regressor));
  SkeletonTrackerOptions tracker_options = CnnTrackerOptions(options.smoothing);
  tracker_options.camera = camera;
  tracker_options.person_height_mm = options.person_height_mm;
  tracker_options.calibration_frames = options.calibration_frames;
  tracker_options.pose_prior = options.pose_prior;
  VNECT_ASSIGN_OR_RETURN(const RegressorSpec spec, ParseRegressorSpec(options.model));
  if (spec.kind == RegressorSpec::Kind::kBlazePose) {
    VNECT_ASSIGN_OR_RETURN(tracker_options.skeleton, BlazePoseSkeleton(options.person_height_mm));
  }
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<SkeletonTracker> tracker,
                         SkeletonTracker::Create(tracker_options));
  auto back_end = std::make_unique<SkeletonTrackerBackEnd>(std::move(tracker));
  job->back_end_ = back_end.get();
  VNECT_ASSIGN_OR_RETURN(job->pipeline_,
                         Pipeline::Create(options.pipeline, std::move(regressor),
                                          std::move(back_end)));
  return job;
}

RunJob::~RunJob() = default;

Status RunJob::Run(const Observer& observer, PipelineSummary* summary) {
  CHECK(pipeline_ != nullptr) << "Run() called twice";
  PipelineSummary so_far;
  Status status = pipeline_->Run(
      *source_,
      [&](const FrameResult& result) -> Status {
        VNECT_RETURN_IF_ERROR(outputs_->Write(result));
        if (bvh_) {
          // The BVH needs every frame's rotations and root, nothing else.
          SkeletonPose& kept = bvh_poses_.emplace_back(result.pose);
          kept.keypoints_2d.reset();
          kept.box.reset();
        }
        ++so_far.frames;
        if (result.pose.state != TrackingState::kUntracked) ++so_far.tracked_frames;
        so_far.dropped_frames = pipeline_->dropped_frames();
        if (observer) observer(result, so_far);
        if (outputs_->quit_requested()) pipeline_->RequestStop();
        return OkStatus();
      },
      summary);
  VNECT_RETURN_IF_ERROR(status);
  if (summary->frames == 0) return OutOfRangeError("no frame was processed");
  if (bvh_) {
    // The skeleton as it ended (calibrated, if --calibration-frames), at the source's frame rate.
    BvhWriterOptions bvh_options;
    bvh_options.frame_time_s = 1.0 / source_->fps();
    VNECT_RETURN_IF_ERROR(WriteBvh(back_end_->tracker().skeleton(), bvh_poses_, bvh_options,
                                   bvh_->stream())
                              .WithContext("--bvh " + options_.bvh_path));
  }
  VNECT_RETURN_IF_ERROR(outputs_->Finish());
  if (!options_.outputs.json_path.empty()) written_files_.push_back(options_.outputs.json_path);
  if (!options_.outputs.overlay_path.empty()) {
    written_files_.push_back(options_.outputs.overlay_path);
  }
  if (bvh_) {
    VNECT_RETURN_IF_ERROR(bvh_->Commit());
    bvh_.reset();
    written_files_.push_back(options_.bvh_path);
  }
  return OkStatus();
}

}  // namespace vnect
