#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace vnect {

// One decoded image of a stream.
struct Frame {
  int64_t index = 0;         // Position in the source (0 = its first frame, before --start).
  int64_t timestamp_us = 0;  // Strictly increasing within a source.
  cv::Mat bgr;               // 8-bit, 3 channels, BGR.
};

}  // namespace vnect
