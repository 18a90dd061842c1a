#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "vnect/core/status.h"
#include "vnect/output/frame_result.h"
#include "vnect/output/floor_summary.h"
#include "vnect/output/frame_sink.h"
#include "vnect/pipeline/frame_processor.h"
#include "vnect/pipeline/latency_stats.h"
#include "vnect/video/frame_source.h"

namespace vnect {

struct PipelineOptions {
  // Decoded frames that may wait for the CNN. Files: the decoder blocks when it is full (no frame
  // is lost). Live sources: the oldest waiting frame is dropped (the queue never grows, the CNN
  // always gets a recent frame). 1–64.
  int frame_queue_capacity = 2;
  // Frames whose networks are done that may wait for the next stage (the hand path, then the back
  // ends; each queue this long); the thread before blocks when it is full. 1–64.
  int estimate_queue_capacity = 1;
  // Results that may wait for the sink (output writing); the back-end thread blocks when it is full.
  int result_queue_capacity = 2;
  // Threads that run the networks of people side by side (each person's landmark pass, each
  // hand's; the CNN thread is one of them), 1–64. One network split over threads instead stalls at
  // every operator when another process is busy (XNNPACK with 2 threads measured 5–27x slower here).
  int person_workers = 1;
  // Threads that run people's back ends side by side (the back-end thread is one of them), 1–64.
  int back_end_workers = 1;

  Status Validate() const;
};

struct PipelineSummary {
  int64_t frames = 0;          // Frames processed (given to the sink).
  int64_t tracked_frames = 0;  // Of those, with someone's skeleton (kDetected or kTracked).
  int64_t dropped_frames = 0;  // Live sources: decoded but skipped because the CNN was behind.
  int64_t losses = 0;          // Times a person was lost after being tracked.
  int64_t wall_us = 0;         // From the first decode to the last sink call.
  LatencyStats decode, regressor, hands, back_end, sink, latency;  // hands: --hands only.
  // The floor of the first person in a frame who has one known (estimated or given).
  FloorSummary floor;
  // The first tracked person's skeleton height in the first and the last frame they were seen
  // (a streaming calibration or --height-from-floor changes it), mm.
  std::optional<double> first_height_mm, last_height_mm;

  double frames_per_second() const { return wall_us > 0 ? frames * 1e6 / wall_us : 0.0; }
  // Notes a frame's floor into `floor` and its first tracked person's skeleton height.
  void NotePeople(const FrameResult& result);
  // Multi-line text: counts, throughput, the floor (where the camera stands over it, in the form
  // --camera-height-mm/--camera-pitch-deg take), per-stage p50/p99.
  std::string Report() const;
};

// Frame source → FrameProcessor (the regressor, then each person's back end and the tracking
// states) → sink, on four threads (decode; the CNN, FrameProcessor::Estimate; the back ends,
// FrameProcessor::Fit; the caller's thread for the sink) so that decoding, the back ends of frame t
// and output writing overlap the networks of frame t + 1, and a fifth for a regressor that refines
// (the hand path, FrameProcessor::Refine: the hands of frame t + 1 beside the bodies of t + 2);
// person_workers − 1 more for each network stage and back_end_workers − 1 for the back ends take
// people's (and hands') work off those threads (worker_pool.h). Results reach the sink in frame order. It only schedules: what happens to a
// frame is the processor's. This is the only place that knows about threads, queues and clocks;
// the stages are thread-unaware.
class Pipeline {
 public:
  // Called on the caller's thread after the sink wrote a frame, with the frame's complete times
  // and the counts so far.
  using Observer = std::function<void(const FrameResult&, const PipelineSummary& so_far)>;

  static StatusOr<std::unique_ptr<Pipeline>> Create(const PipelineOptions& options,
                                                    std::unique_ptr<FrameProcessor> processor);

  // Runs until the source ends, RequestStop() is called, the sink asks to quit, or something fails:
  // a stage's or the sink's error, or an exception thrown on any of the threads (returned as
  // kInternal naming the frame). Then, if any frame was written, finishes the sink, after an error
  // too, so its outputs hold the frames done (a failing sink leaves out itself, see SinkList); the
  // first error is returned and the summary of what was done is in `summary`. Call once.
  Status Run(FrameSource& source, FrameSink& sink, const Observer& observer,
             PipelineSummary* summary);

  // Thread-safe (and async-signal-safe): the run finishes the frames in flight and returns OK.
  void RequestStop() { stop_requested_.store(true); }

  const PoseRegressor& regressor() const { return processor_->regressor(); }

 private:
  Pipeline(const PipelineOptions& options, std::unique_ptr<FrameProcessor> processor)
      : options_(options), processor_(std::move(processor)) {}

  PipelineOptions options_;
  std::unique_ptr<FrameProcessor> processor_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<int64_t> dropped_frames_{0};
};

}  // namespace vnect
