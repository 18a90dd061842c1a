#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/core/parallel_runner.h"
#include "vnect/core/status.h"
#include "vnect/regressor/person_estimate.h"

namespace vnect {

// One network behind one interface (docs/architecture.md). An implementation owns the
// person localisation it needs (BlazePose's region tracking, VNect's box tracker), so it may use
// state from the previous frame; Reset() forgets it. Thread-compatible, not thread-safe.
class PoseRegressor {
 public:
  virtual ~PoseRegressor() = default;

  // Every person found in the frame (none: nobody in view), each with their track id.
  // `bgr_image`: 8-bit, 3 channels, BGR as OpenCV decodes; non-empty (kInvalidArgument if not).
  virtual StatusOr<std::vector<PersonEstimate>> Process(const cv::Mat& bgr_image,
                                                        int64_t timestamp_us) = 0;

  // The same, with the people's independent work (a network pass each) spread over `runner`'s
  // workers where the regressor can (one that keeps a copy of its network per worker); the
  // default runs Process().
  virtual StatusOr<std::vector<PersonEstimate>> ProcessWith(const cv::Mat& bgr_image,
                                                            int64_t timestamp_us,
                                                            ParallelRunner& runner) {
    (void)runner;
    return Process(bgr_image, timestamp_us);
  }

  // A regressor in two stages (the body regressor, then the hand path on the people it found:
  // hands/hands_regressor.h) lets a pipeline run the first stage of frame t + 1 beside the second
  // of frame t: ProcessUnrefined is the first (ProcessWith without the refinement), Refine the
  // second, given what ProcessUnrefined returned for the same frame, frames in order. The two
  // touch disjoint state, so each may run on its own thread. A one-stage regressor's
  // ProcessUnrefined is ProcessWith and its Refine does nothing.
  virtual bool refines() const { return false; }
  virtual StatusOr<std::vector<PersonEstimate>> ProcessUnrefined(const cv::Mat& bgr_image,
                                                                 int64_t timestamp_us,
                                                                 ParallelRunner& runner) {
    return ProcessWith(bgr_image, timestamp_us, runner);
  }
  virtual Status Refine(const cv::Mat& bgr_image, int64_t timestamp_us,
                        std::vector<PersonEstimate>& people, ParallelRunner& runner) {
    (void)bgr_image, (void)timestamp_us, (void)people, (void)runner;
    return OkStatus();
  }

  // Forget tracking state: the next Process() searches the whole image.
  virtual void Reset() = 0;

  // Human-readable name ("blazepose-full", "vnect:model.json") for summaries.
  virtual std::string name() const = 0;

  // Microseconds the last Process() or Refine() spent on the hand path (`--hands`; a part of
  // its whole time); none for a regressor without one (whose people's PersonEstimate::hands stay empty).
  virtual std::optional<int64_t> last_hands_us() const { return std::nullopt; }
};

}  // namespace vnect
