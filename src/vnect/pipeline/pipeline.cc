#include "vnect/pipeline/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "vnect/core/stopwatch.h"
#include "vnect/pipeline/bounded_queue.h"
#include "vnect/pipeline/worker_pool.h"

namespace vnect {
namespace {

// A frame on its way from the decoder through the processing threads to the sink, with when
// its decoding started and, once fitted, the processor's loss count after it.
struct FrameInFlight {
  FrameResult result;
  std::chrono::steady_clock::time_point decode_start;
  int64_t losses = 0;
};

bool AnyoneTracked(const FrameResult& result) {
  return std::any_of(result.people.begin(), result.people.end(), [](const PersonResult& person) {
    return person.pose.state != TrackingState::kUntracked;
  });
}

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

// Runs `body` (returning Status) with any exception it throws turned into an error: the stages
// and sinks report errors as Status, but a library under them may throw (OpenCV, the standard
// library), and an exception leaving a thread would end the process (std::terminate) without a
// message or the outputs. The threads' boundaries are the one place that catches.
template <typename Body>
Status CatchExceptions(const std::string& what, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    return InternalError(what + " threw an exception: " + e.what());
  } catch (...) {
    return InternalError(what + " threw an unknown exception");
  }
}

void AppendStageLine(std::string& out, const char* name, const LatencyStats& stats) {
  char line[128];
  std::snprintf(line, sizeof(line), "  %-10s %8.2f %8.2f %8.2f\n", name,
                stats.QuantileMicros(0.5) / 1000.0, stats.QuantileMicros(0.99) / 1000.0,
                stats.MeanMicros() / 1000.0);
  out += line;
}

int64_t MicrosSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                               start)
      .count();
}

}  // namespace

Status PipelineOptions::Validate() const {
  if (frame_queue_capacity < 1 || frame_queue_capacity > 64) {
    return InvalidArgumentError("frame_queue_capacity must be in [1, 64]");
  }
  if (estimate_queue_capacity < 1 || estimate_queue_capacity > 64) {
    return InvalidArgumentError("estimate_queue_capacity must be in [1, 64]");
  }
  if (result_queue_capacity < 1 || result_queue_capacity > 64) {
    return InvalidArgumentError("result_queue_capacity must be in [1, 64]");
  }
  if (person_workers < 1 || person_workers > 64) {
    return InvalidArgumentError("person_workers must be in [1, 64]");
  }
  if (back_end_workers < 1 || back_end_workers > 64) {
    return InvalidArgumentError("back_end_workers must be in [1, 64]");
  }
  return OkStatus();
}

void PipelineSummary::NotePeople(const FrameResult& result) {
  for (const PersonResult& person : result.people) {
    if (person.pose.state == TrackingState::kUntracked || person.skeleton == nullptr) continue;
    last_height_mm = person.skeleton->HeightMm();
    if (!first_height_mm.has_value()) first_height_mm = last_height_mm;
    break;
  }
  for (const PersonResult& person : result.people) {
    if (floor.Note(result.frame.index, person.pose.ground)) return;
  }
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
  out += floor.Line();
  if (first_height_mm.has_value() && std::abs(*last_height_mm - *first_height_mm) > 0.5) {
    std::snprintf(line, sizeof(line), "skeleton: %.0f mm tall (%.0f mm at the start)\n",
                  *last_height_mm, *first_height_mm);
    out += line;
  }
  out += "  stage        p50 ms   p99 ms  mean ms\n";
  AppendStageLine(out, "decode", decode);
  AppendStageLine(out, "cnn", regressor);
  if (hands.count() > 0) AppendStageLine(out, "hands", hands);  // Part of cnn.
  AppendStageLine(out, "back end", back_end);
  AppendStageLine(out, "output", sink);
  AppendStageLine(out, "latency", latency);
  return out;
}

StatusOr<std::unique_ptr<Pipeline>> Pipeline::Create(const PipelineOptions& options,
                                                     std::unique_ptr<FrameProcessor> processor) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (processor == nullptr) return InvalidArgumentError("Pipeline needs a frame processor");
  return std::unique_ptr<Pipeline>(new Pipeline(options, std::move(processor)));
}

Status Pipeline::Run(FrameSource& source, FrameSink& sink, const Observer& observer,
                     PipelineSummary* summary) {
  CHECK(summary != nullptr);
  *summary = PipelineSummary();
  BoundedQueue<FrameInFlight> frames(options_.frame_queue_capacity);
  BoundedQueue<FrameInFlight> estimated(options_.estimate_queue_capacity);
  BoundedQueue<FrameInFlight> refined(options_.estimate_queue_capacity);
  const bool refines = processor_->regressor().refines();
  BoundedQueue<FrameInFlight> results(options_.result_queue_capacity);
  FirstError error;
  dropped_frames_.store(0);
  const bool live = source.live();
  const auto run_start = std::chrono::steady_clock::now();
  WorkerPool person_workers(options_.person_workers);

  std::thread decoder([&] {
    while (!stop_requested_.load()) {
      FrameInFlight item;
      item.decode_start = std::chrono::steady_clock::now();
      std::optional<Frame> decoded;
      Status status = CatchExceptions("decoding", [&]() -> Status {
        VNECT_ASSIGN_OR_RETURN(decoded, source.Next());
        return OkStatus();
      });
      if (!status.ok()) {
        error.Set(status.WithContext("reading " + source.description()));
        break;
      }
      if (!decoded.has_value()) break;
      item.result.frame = std::move(*decoded);
      item.result.times.decode_us = MicrosSince(item.decode_start);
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

  // Each processing thread hands frames on in the order it took them; on an error it closes the
  // queue it reads (so the thread before it stops) and the one it writes (so the one after it
  // finishes the frames already handed on).
  auto process_stage = [&](BoundedQueue<FrameInFlight>& in, BoundedQueue<FrameInFlight>& out,
                           const char* what, const auto& stage) {
    while (std::optional<FrameInFlight> item = in.Pop()) {
      const std::string where = "frame " + std::to_string(item->result.frame.index);
      Status status =
          CatchExceptions(std::string(what) + " " + where, [&] { return stage(*item); });
      if (!status.ok()) {
        error.Set(status.WithContext(where));
        in.Close();
        break;
      }
      if (!out.Push(std::move(*item))) break;
    }
    out.Close();
  };
  std::thread cnn([&] {
    process_stage(frames, estimated, "estimating", [&](FrameInFlight& item) {
      return processor_->Estimate(item.result, person_workers);
    });
  });
  // The hand path on the frame before the one whose bodies the CNN thread finds; a one-stage
  // regressor has nothing to refine, and no thread for it.
  WorkerPool refine_workers(refines ? options_.person_workers : 1);
  std::optional<std::thread> refiner;
  if (refines) {
    refiner.emplace([&] {
      process_stage(estimated, refined, "refining", [&](FrameInFlight& item) {
        return processor_->Refine(item.result, refine_workers);
      });
    });
  }
  WorkerPool back_end_workers(options_.back_end_workers);
  std::thread back_ends([&] {
    process_stage(refines ? refined : estimated, results, "fitting", [&](FrameInFlight& item) {
      VNECT_RETURN_IF_ERROR(processor_->Fit(item.result, back_end_workers));
      item.losses = processor_->losses();
      return OkStatus();
    });
  });

  auto stop_all = [&] {
    stop_requested_.store(true);
    frames.Close();
    estimated.Close();
    refined.Close();
    results.Close();
  };
  while (std::optional<FrameInFlight> item = results.Pop()) {
    FrameResult& result = item->result;
    const std::string where = "frame " + std::to_string(result.frame.index);
    Stopwatch watch;
    Status status = CatchExceptions("writing " + where, [&] { return sink.Write(result); });
    if (!status.ok()) {
      error.Set(status);
      stop_all();
      break;
    }
    result.times.sink_us = watch.ElapsedMicros();
    result.times.latency_us = MicrosSince(item->decode_start);
    ++summary->frames;
    const bool tracked = AnyoneTracked(result);
    if (tracked) ++summary->tracked_frames;
    summary->dropped_frames = dropped_frames_.load();
    summary->losses = item->losses;
    summary->decode.Add(result.times.decode_us);
    summary->regressor.Add(result.times.regressor_us);
    if (result.hand_path) summary->hands.Add(result.times.hands_us);
    if (tracked) summary->back_end.Add(result.times.back_end_us);
    summary->sink.Add(result.times.sink_us);
    summary->latency.Add(result.times.latency_us);
    summary->NotePeople(result);
    if (observer) {
      status = CatchExceptions("the observer of " + where, [&] {
        observer(result, *summary);
        return OkStatus();
      });
      if (!status.ok()) {
        error.Set(status);
        stop_all();
        break;
      }
    }
    if (sink.quit_requested()) stop_requested_.store(true);
  }
  // The source ended, a stop was requested, or something failed: let the threads finish.
  if (!error.Get().ok()) stop_all();
  decoder.join();
  cnn.join();
  if (refiner.has_value()) refiner->join();
  back_ends.join();
  summary->dropped_frames = dropped_frames_.load();
  summary->losses = processor_->losses();  // The back-end thread has ended.
  // The outputs hold the frames written, after an error too.
  if (summary->frames > 0) {
    error.Set(CatchExceptions("finishing the outputs", [&] { return sink.Finish(); }));
  }
  summary->wall_us = MicrosSince(run_start);
  return error.Get();
}

}  // namespace vnect
