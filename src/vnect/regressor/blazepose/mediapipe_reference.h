#pragma once

// Test support: reads the files of data/mediapipe_reference/ (MediaPipe's own pipeline on the
// shared photos and video; see its README) and hashes decoded pixels the way they do.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/regressor/blazepose/landmark_decoding.h"
#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"

namespace vnect::blazepose::testing {

struct ReferenceFrame {
  std::string image;        // File name of the photo or frame.
  int width = 0, height = 0;
  int64_t timestamp_ms = 0;
  bool detected = false;
  std::string rgb_sha256;   // Of the decoded RGB pixels, row-major.
  std::vector<Landmark> landmarks;        // 33: x, y in pixels, z, visibility, presence.
  std::vector<Landmark> world_landmarks;  // 33, metres.
  std::optional<PoseDetection> detection;  // After NMS and letterbox removal.
  std::optional<NormalizedRect> roi_from_detection;
  std::optional<NormalizedRect> roi_from_landmarks;
};

// data/mediapipe_reference/ (from the VNECT_DATA_DIR compile definition).
std::string ReferenceDir();

// The landmark models in MediaPipe's complexity order (0 lite, 1 full, 2 heavy).
inline constexpr const char* kModelNames[] = {"lite", "full", "heavy"};

// Reads one reference JSON file; CHECK-fails with the path on a malformed file.
ReferenceFrame ReadReference(const std::string& path);

// Lowercase hex SHA-256 of an 8-bit BGR image's pixels in RGB order, row-major.
std::string RgbSha256(const cv::Mat& bgr);

}  // namespace vnect::blazepose::testing
