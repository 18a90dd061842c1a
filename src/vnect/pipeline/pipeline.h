#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/pipeline/latency_stats.h"
#include "vnect/pipeline/pose_back_end.h"
#include "vnect/regressor/pose_regressor.h"
#include "vnect/video/frame.h"
#include "vnect/video/frame_source.h"

namespace vnect {

struct PipelineOptions {
  // Decoded frames that may wait for the CNN. Files: the decoder blocks when it is full (no frame
  // is lost). Live sources: the oldest waiting frame is dropped (the queue never grows, the CNN
  // always gets a recent frame). 1–64.
  int frame_queue_capacity = 2;
  // Results that may wait for the sink (output writing); the CNN thread blocks when it is full.
  int result_queue_capacity = 2;

  Status Validate() const;
};

// Wall time of each stage for one frame, µs.
struct StageTimes {
  int64_t decode_us = 0;     // FrameSource::Next(): decoding (and, live, waiting for the camera).
  int64_t regressor_us = 0;  // PoseRegressor::Process(): person localisation + CNN.
  int64_t back_end_us = 0;   // PoseBackEnd::Process(): filters, retarget, fit, filter.
  int64_t sink_us = 0;       // The caller's sink: output writing, overlay, display.
  int64_t latency_us = 0;    // From the start of decoding to the end of the sink.
};

// Everything the pipeline knows about one frame, handed to the sink.
struct FrameResult {
  Frame frame;
  PoseEstimate estimate;  // The regressor's raw per-frame output (K_t, P^L_t).
  SkeletonPose pose;      // The back end's output; state kUntracked when nobody was found.
  StageTimes times;
};

struct PipelineSummary {
  int64_t frames = 0;          // Frames processed (given to the sink).
  int64_t tracked_frames = 0;  // Of those, with a skeleton (state kDetected or kTracked).
  int64_t dropped_frames = 0;  // Live sources: decoded but skipped because the CNN was behind.
  int64_t losses = 0;          // Times the person was lost after being tracked.
  int64_t wall_us = 0;         // From the first decode to the last sink call.
  LatencyStats decode, regressor, back_end, sink, latency;

  double frames_per_second() const { return wall_us > 0 ? frames * 1e6 / wall_us : 0.0; }
  // Multi-line text: counts, throughput, per-stage p50/p99.
  std::string Report() const;
};

// Frame source → PoseRegressor → PoseBackEnd → sink, on three threads (decode; CNN + back end;
// the caller's thread for the sink) so that decoding and output writing overlap the CNN. Results
// reach the sink in frame order. Tracking states (paper §4.1): a frame where the regressor finds
// nobody becomes kUntracked (no skeleton is invented) and resets the back end, so that when the
// person returns the fitter starts afresh from the new observation. This is the only place that
// knows about threads, queues and clocks; the stages are thread-unaware.
class Pipeline {
 public:
  // The sink sees every processed frame in order; an error from it stops the run.
  using Sink = std::function<Status(const FrameResult&)>;

  static StatusOr<std::unique_ptr<Pipeline>> Create(const PipelineOptions& options,
                                                    std::unique_ptr<PoseRegressor> regressor,
                                                    std::unique_ptr<PoseBackEnd> back_end);

  // Runs until the source ends, RequestStop() is called, or a stage fails (that error is
  // returned; the summary of what was done is still in `summary`). Call once.
  Status Run(FrameSource& source, const Sink& sink, PipelineSummary* summary);

  // Thread-safe (and async-signal-safe): the run finishes the frames in flight and returns OK.
  void RequestStop() { stop_requested_.store(true); }

  // Frames dropped so far in the current run (live sources); thread-safe, for progress lines.
  int64_t dropped_frames() const { return dropped_frames_.load(); }

  const PoseRegressor& regressor() const { return *regressor_; }

 private:
  Pipeline(const PipelineOptions& options, std::unique_ptr<PoseRegressor> regressor,
           std::unique_ptr<PoseBackEnd> back_end)
      : options_(options), regressor_(std::move(regressor)), back_end_(std::move(back_end)) {}

  // The CNN + back end for one frame, with the tracking-state logic.
  Status ProcessFrame(FrameResult& result);

  PipelineOptions options_;
  std::unique_ptr<PoseRegressor> regressor_;
  std::unique_ptr<PoseBackEnd> back_end_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<int64_t> dropped_frames_{0};
  bool tracking_ = false;  // The previous frame had a skeleton.
  int64_t losses_ = 0;
};

}  // namespace vnect
