#pragma once

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "vnect/core/observation.h"
#include "vnect/core/status.h"

namespace vnect {

// The CNN stage's result for one frame (paper §4.1: K_t and P^L_t).
struct PoseEstimate {
  bool detected = false;  // False: nobody in view; the other fields are meaningless.
  Keypoints2D keypoints_2d{};      // Image pixels of the full frame, confidence in [0, 1].
  Joints3D joints_3d_mm{};         // Root-relative (pelvis at 0), camera-aligned axes, mm.
  BoundingBox box;                 // The region of the frame the network looked at.
  bool from_detector = false;      // True when the person was (re)found by full-image search.
};

// One network behind one interface (docs/architecture.md). An implementation owns the
// person localisation it needs (BlazePose's region tracking, VNect's box tracker), so it may use
// state from the previous frame; Reset() forgets it. Thread-compatible, not thread-safe.
class PoseRegressor {
 public:
  virtual ~PoseRegressor() = default;

  // `bgr_image`: 8-bit, 3 channels, BGR as OpenCV decodes; non-empty (kInvalidArgument if not).
  virtual StatusOr<PoseEstimate> Process(const cv::Mat& bgr_image, int64_t timestamp_us) = 0;

  // Forget tracking state: the next Process() searches the whole image.
  virtual void Reset() = 0;

  // Human-readable name ("blazepose-full", "vnect:model.json") for summaries.
  virtual std::string name() const = 0;
};

}  // namespace vnect
