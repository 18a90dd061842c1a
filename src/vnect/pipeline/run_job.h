#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vnect/core/status.h"
#include "vnect/io/atomic_output_file.h"
#include "vnect/pipeline/cnn_tracker_options.h"
#include "vnect/pipeline/pipeline.h"
#include "vnect/pipeline/regressor_factory.h"
#include "vnect/pipeline/run_outputs.h"
#include "vnect/video/frame_source.h"

namespace vnect {

class SkeletonTrackerBackEnd;

// Everything `vnect run` does, as one configurable unit (the CLI maps flags onto this; the
// end-to-end benchmark and tests use it directly).
struct RunJobOptions {
  // Video file, camera index, image folder, glob or URL (FrameSource).
  std::string input;
  FrameSourceOptions source;
  // The pose network: lite | full | heavy | vnect:DESC.json (regressor_factory.h).
  std::string model = "full";
  RegressorFactoryOptions regressor;
  // OpenCV calibration file; empty = a pinhole camera with `vertical_fov_deg`.
  std::string camera_path;
  // Vertical field of view when the calibration is unknown, deg (paper §4.2: 54).
  double vertical_fov_deg = 54.0;
  // The person's height; scales the default skeleton (mm).
  double person_height_mm = 1700.0;
  // Bone lengths averaged over this many first tracked frames; 0 = default proportions.
  int calibration_frames = 0;
  // Steadiness against latency of the back end's filters (cnn_tracker_options.h).
  Smoothing smoothing = Smoothing::kSmooth;
  // What holds the joints the network does not see (--lower-body).
  fitting::PosePriorOptions pose_prior;
  // BVH of the whole run; empty = none.
  std::string bvh_path;
  RunOutputsOptions outputs;
  PipelineOptions pipeline;

  Status Validate() const;
  bool HasOutput() const {
    return !outputs.json_path.empty() || !outputs.overlay_path.empty() || outputs.display ||
           !bvh_path.empty() || outputs.vmc.has_value() || outputs.websocket.has_value();
  }
};

// A prepared run: Create() opens the source, every output and the networks, so that any bad input
// fails before a frame is processed; Run() processes the source and commits the outputs.
class RunJob {
 public:
  // Called on the caller's thread after each frame is written.
  using Observer = std::function<void(const FrameResult&, const PipelineSummary& so_far)>;

  static StatusOr<std::unique_ptr<RunJob>> Create(const RunJobOptions& options);
  ~RunJob();

  // Processes the source to its end (or RequestStop(), or the window closing), then commits every
  // output. On error nothing is committed.
  Status Run(const Observer& observer, PipelineSummary* summary);
  // Thread-safe and async-signal-safe.
  void RequestStop() { pipeline_->RequestStop(); }

  const FrameSource& source() const { return *source_; }
  std::string regressor_name() const { return pipeline_->regressor().name(); }
  // The output files, once Run() has committed them.
  const std::vector<std::string>& written_files() const { return written_files_; }

 private:
  RunJob() = default;

  RunJobOptions options_;
  std::unique_ptr<FrameSource> source_;
  std::unique_ptr<RunOutputs> outputs_;
  std::unique_ptr<Pipeline> pipeline_;
  const SkeletonTrackerBackEnd* back_end_ = nullptr;  // Owned by pipeline_.
  std::optional<AtomicOutputFile> bvh_;
  std::vector<SkeletonPose> bvh_poses_;  // Every frame, for the BVH written at the end.
  std::vector<std::string> written_files_;
};

}  // namespace vnect
