#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vnect/core/status.h"
#include "vnect/output/run_outputs.h"
#include "vnect/output/sink_list.h"
#include "vnect/pipeline/cnn_tracker_options.h"
#include "vnect/pipeline/pipeline.h"
#include "vnect/pipeline/regressor_factory.h"
#include "vnect/video/frame_source.h"

namespace vnect {

// Everything `vnect run` does, as one configurable unit (the CLI maps flags onto this; the
// end-to-end benchmark and tests use it directly).
struct RunJobOptions {
  // Video file, camera index, image folder, glob or URL (FrameSource).
  std::string input;
  FrameSourceOptions source;
  // The pose network: lite | full | heavy | vnect:DESC.json (regressor_factory.h).
  std::string model = "full";
  RegressorFactoryOptions regressor;
  // People followed at once (--max-people); above 1 the outputs take their several-people forms
  // (docs/data_formats.md) and people are followed side by side on up to this many threads (no
  // more than the CPU's cores).
  int max_people = 1;
  // OpenCV calibration file; empty = a pinhole camera with `vertical_fov_deg`. Its optional
  // `floor` node is a given floor (geometry/camera_floor.h).
  std::string camera_path;
  // Vertical field of view when the calibration is unknown, deg (paper §4.2: 54).
  double vertical_fov_deg = 54.0;
  // The person's height; scales the default skeleton (mm).
  double person_height_mm = 1700.0;
  // The camera's height above the floor (mm) and downward pitch (deg): a given floor instead of
  // one estimated from the feet. Both or neither.
  std::optional<double> camera_height_mm;
  std::optional<double> camera_pitch_deg;
  // Measure the person's height from the given floor and rescale the skeleton to it once known
  // (--height-from-floor; SkeletonTrackerOptions::height_from_given_floor): person_height_mm is
  // then the first guess. Needs a given floor.
  bool height_from_floor = false;
  // Hold planted feet on the floor with the foot-lock solve (--no-lock-feet turns it off;
  // cnn_tracker_options.cc).
  bool lock_feet = true;
  // Bone lengths averaged over this many first tracked frames; 0 = default proportions.
  int calibration_frames = 0;
  // Steadiness against latency of the back end's filters (cnn_tracker_options.h).
  Smoothing smoothing = Smoothing::kSmooth;
  // What holds the joints the network does not see (--lower-body).
  fitting::PosePriorOptions pose_prior;
  RunOutputsOptions outputs;
  PipelineOptions pipeline;

  Status Validate() const;
};

// A prepared run: Create() opens the source, every output and the networks, so that any bad input
// fails before a frame is processed; Run() processes the source and finishes the outputs.
class RunJob {
 public:
  using Observer = Pipeline::Observer;

  static StatusOr<std::unique_ptr<RunJob>> Create(const RunJobOptions& options);
  ~RunJob();

  // Processes the source to its end (or RequestStop(), or the window closing), then finishes every
  // output. On an error the outputs that did not fail hold the frames done (written_files() lists
  // them); a run in which no frame was processed leaves no file.
  Status Run(const Observer& observer, PipelineSummary* summary);
  // Thread-safe and async-signal-safe: the frames in flight are finished, a source waiting to
  // reconnect gives up, and Run() finishes the outputs and returns OK.
  void RequestStop() {
    pipeline_->RequestStop();
    source_->Cancel();
  }

  const FrameSource& source() const { return *source_; }
  std::string regressor_name() const { return pipeline_->regressor().name(); }
  // The output files, once Run() has finished them.
  std::vector<std::string> written_files() const { return outputs_->files(); }
  // The outputs' lines for the summary (network outputs: sent and dropped).
  std::vector<std::string> outputs_report() const { return outputs_->report(); }

 private:
  RunJob() = default;

  RunJobOptions options_;
  std::unique_ptr<FrameSource> source_;
  std::unique_ptr<SinkList> outputs_;
  std::unique_ptr<Pipeline> pipeline_;
  bool ran_ = false;
};

}  // namespace vnect
