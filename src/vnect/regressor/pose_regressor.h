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

  // Forget tracking state: the next Process() searches the whole image.
  virtual void Reset() = 0;

  // Human-readable name ("blazepose-full", "vnect:model.json") for summaries.
  virtual std::string name() const = 0;

  // Microseconds the last Process() spent on the hand path (`--hands`; a part of its whole time);
  // none for a regressor without one (whose people's PersonEstimate::hands stay empty).
  virtual std::optional<int64_t> last_hands_us() const { return std::nullopt; }
};

}  // namespace vnect
