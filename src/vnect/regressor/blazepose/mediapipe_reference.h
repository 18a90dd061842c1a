#pragma once

// Test support: reads the files of data/mediapipe_reference/ (MediaPipe's own pipeline on the
// shared photos and video; see its README) and hashes decoded pixels the way they do.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/regressor/blazepose/landmark_decoding.h"
#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"

namespace vnect::blazepose::testing {

// One hand of a MediaPipe Holistic reference file (holistic/; "left" is the person's left).
struct ReferenceHand {
  std::optional<NormalizedRect> roi_from_pose;    // None: the wrist was not visible enough.
  std::optional<NormalizedRect> roi_from_recrop;
  std::optional<NormalizedRect> tracking_roi;
  float presence = 0.0f;
  // 21 landmarks (x, y pixels; z on the scale of x_norm) and world landmarks (metres); empty
  // when MediaPipe gave no hand.
  std::vector<Landmark> landmarks;
  std::vector<Landmark> world_landmarks;
};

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
  ReferenceHand left_hand, right_hand;  // Holistic files only.
};

// data/mediapipe_reference/ (from the VNECT_DATA_DIR compile definition).
std::string ReferenceDir();

// The landmark models in MediaPipe's complexity order (0 lite, 1 full, 2 heavy).
inline constexpr const char* kModelNames[] = {"lite", "full", "heavy"};

// Reads one reference JSON file; CHECK-fails with the path on a malformed file.
ReferenceFrame ReadReference(const std::string& path);

// Reads a video's frames as the references' makers decoded them: with the ffmpeg tool, which
// converts YUV to RGB with the stream's own BT.709 matrix (OpenCV's VideoCapture uses BT.601).
class FfmpegFrames {
 public:
  FfmpegFrames(const std::string& path, int width, int height);
  ~FfmpegFrames();
  FfmpegFrames(const FfmpegFrames&) = delete;
  FfmpegFrames& operator=(const FfmpegFrames&) = delete;
  bool Read(cv::Mat* frame);  // The next frame (BGR); false at the end or if ffmpeg failed.

 private:
  int width_, height_;
  FILE* pipe_ = nullptr;
};

// Lowercase hex SHA-256 of an 8-bit BGR image's pixels in RGB order, row-major.
std::string RgbSha256(const cv::Mat& bgr);

}  // namespace vnect::blazepose::testing
