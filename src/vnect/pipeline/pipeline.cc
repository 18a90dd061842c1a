#include "vnect/pipeline/pipeline.h"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "vnect/core/stopwatch.h"
#include "vnect/pipeline/bounded_queue.h"

namespace vnect {
namespace {

// A decoded frame on its way to the CNN thread, with when its decoding started.
struct DecodedFrame {
  Frame frame;
  int64_t decode_us = 0;
  std::chrono::steady_clock::time_point decode_start;
};

// A processed frame on its way to the sink.
struct ProcessedFrame {
  FrameResult result;
  std::chrono::steady_clock::time_point decode_start;
};

// The first error any thread reports wins; later ones are consequences of stopping.
class FirstError {
 public:
  void Set(const Status& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (status_.ok()) status_ = status;
  }
  Status Get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }

 private:
  mutable std::mutex mutex_;
  Status status_;
};

void AppendStageLine(std::string& out, const char* name, const LatencyStats& stats) {
  char line[128];
  std::snprintf(line, sizeof(line), "  %-10s %8.2f %8.2f %8.2f\n", name,
                stats.QuantileMicros(0.5) / 1000.0, stats.QuantileMicros(0.99) / 1000.0,
                stats.MeanMicros() / 1000.0);
  out += line;
}

}  // namespace

Status PipelineOptions::Validate() const {
  if (frame_queue_capacity < 1 || frame_queue_capacity > 64) {
    return InvalidArgumentError("frame_queue_capacity must be in [1, 64]");
  }
  if (result_queue_capacity < 1 || result_queue_capacity > 64) {
    return InvalidArgumentError("result_queue_capacity must be in [1, 64]");
  }
  return OkStatus();
}

std::string PipelineSummary::Report() const {
  char line[256];
  std::string out;
  const double tracked_pct = frames > 0 ? 100.0 * tracked_frames / frames : 0.0;
  std::snprintf(line, sizeof(line),
                "frames %lld, tracked %lld (%.1f%%), untracked %lld, dropped %lld, losses %lld\n",
                static_cast<long long>(frames), static_cast<long long>(tracked_frames), tracked_pct,
                static_cast<long long>(frames - tracked_frames),
                static_cast<long long>(dropped_frames), static_cast<long long>(losses));
  out += line;
  std::snprintf(line, sizeof(line), "throughput %.1f frames/s (%.2f s wall)\n",
                frames_per_second(), wall_us / 1e6);
  out += line;
  out += "  stage        p50 ms   p99 ms  mean ms\n";
  AppendStageLine(out, "decode", decode);
  AppendStageLine(out, "cnn", regressor);
  AppendStageLine(out, "back end", back_end);
  AppendStageLine(out, "output", sink);
  AppendStageLine(out, "latency", latency);
  return out;
}

StatusOr<std::unique_ptr<Pipeline>> Pipeline::Create(const PipelineOptions& options,
                                                     std::unique_ptr<PoseRegressor> regressor,
                                                     std::unique_ptr<PoseBackEnd> back_end) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (regressor == nullptr || back_end == nullptr) {
    return InvalidArgumentError("Pipeline needs a regressor and a back end");
  }
  return std::unique_ptr<Pipeline>(
      new Pipeline(options, std::move(regressor), std::move(back_end)));
}

Status Pipeline::ProcessFrame(FrameResult& result) {
  const Frame& frame = result.frame;
  Stopwatch watch;
  VNECT_ASSIGN_OR_RETURN(result.estimate, regressor_->Process(frame.bgr, frame.timestamp_us));
  result.times.regressor_us = watch.ElapsedMicros();

  SkeletonPose& pose = result.pose;
  if (!result.estimate.detected) {
    // Nobody in view: report the frame as untracked rather than invent a skeleton, and make the
    // back end start afresh when the person comes back (its filters and warm start would
    // otherwise pull the new pose towards the one before the loss).
    pose = SkeletonPose();
    pose.frame = frame.index;
    pose.timestamp_us = frame.timestamp_us;
    pose.state = TrackingState::kUntracked;
    if (tracking_) {
      back_end_->Reset();
      ++losses_;
    }
    tracking_ = false;
    return OkStatus();
  }

  Observation observation;
  observation.frame = frame.index;
  observation.timestamp_us = frame.timestamp_us;
  observation.image_size = Eigen::Vector2i(frame.bgr.cols, frame.bgr.rows);
  observation.keypoints_2d = result.estimate.keypoints_2d;
  observation.joints_3d_mm = result.estimate.joints_3d_mm;
  watch.Restart();
  VNECT_ASSIGN_OR_RETURN(pose, back_end_->Process(observation));
  result.times.back_end_us = watch.ElapsedMicros();
  pose.frame = frame.index;
  pose.timestamp_us = frame.timestamp_us;
  if (!pose.keypoints_2d) pose.keypoints_2d = result.estimate.keypoints_2d;
  if (!pose.box) pose.box = result.estimate.box;
  tracking_ = pose.state != TrackingState::kUntracked;
  return OkStatus();
}

Status Pipeline::Run(FrameSource& source, const Sink& sink, PipelineSummary* summary) {
  CHECK(summary != nullptr);
  *summary = PipelineSummary();
  BoundedQueue<DecodedFrame> frames(options_.frame_queue_capacity);
  BoundedQueue<ProcessedFrame> results(options_.result_queue_capacity);
  FirstError error;
  dropped_frames_.store(0);
  const bool live = source.live();
  const auto run_start = std::chrono::steady_clock::now();

  std::thread decoder([&] {
    while (!stop_requested_.load()) {
      DecodedFrame item;
      item.decode_start = std::chrono::steady_clock::now();
      auto next = source.Next();
      if (!next.ok()) {
        error.Set(next.status().WithContext("reading " + source.description()));
        break;
      }
      if (!next->has_value()) break;
      item.frame = std::move(**next);
      item.decode_us = std::chrono::duration_cast<std::chrono::microseconds>(
                           std::chrono::steady_clock::now() - item.decode_start)
                           .count();
      if (live) {
        int discarded = frames.PushDroppingOldest(std::move(item));
        if (discarded < 0) break;
        dropped_frames_ += discarded;
      } else if (!frames.Push(std::move(item))) {
        break;
      }
    }
    frames.Close();
  });

  std::thread processor([&] {
    while (std::optional<DecodedFrame> item = frames.Pop()) {
      ProcessedFrame processed;
      processed.decode_start = item->decode_start;
      processed.result.frame = std::move(item->frame);
      processed.result.times.decode_us = item->decode_us;
      Status status = ProcessFrame(processed.result);
      if (!status.ok()) {
        error.Set(status.WithContext("frame " + std::to_string(processed.result.frame.index)));
        frames.Close();
        break;
      }
      if (!results.Push(std::move(processed))) break;
    }
    results.Close();
  });

  auto stop_all = [&] {
    stop_requested_.store(true);
    frames.Close();
    results.Close();
  };
  while (std::optional<ProcessedFrame> item = results.Pop()) {
    FrameResult& result = item->result;
    Stopwatch watch;
    Status status = sink(result);
    result.times.sink_us = watch.ElapsedMicros();
    if (!status.ok()) {
      error.Set(status);
      stop_all();
      break;
    }
    result.times.latency_us = std::chrono::duration_cast<std::chrono::microseconds>(
                                  std::chrono::steady_clock::now() - item->decode_start)
                                  .count();
    ++summary->frames;
    if (result.pose.state != TrackingState::kUntracked) ++summary->tracked_frames;
    summary->decode.Add(result.times.decode_us);
    summary->regressor.Add(result.times.regressor_us);
    if (result.pose.state != TrackingState::kUntracked) {
      summary->back_end.Add(result.times.back_end_us);
    }
    summary->sink.Add(result.times.sink_us);
    summary->latency.Add(result.times.latency_us);
  }
  // The source ended, or a stop was requested: let the threads finish.
  if (!error.Get().ok()) stop_all();
  decoder.join();
  processor.join();
  summary->dropped_frames = dropped_frames_.load();
  summary->losses = losses_;
  summary->wall_us = std::chrono::duration_cast<std::chrono::microseconds>(
                         std::chrono::steady_clock::now() - run_start)
                         .count();
  return error.Get();
}

}  // namespace vnect
