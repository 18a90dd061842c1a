#pragma once

#include <opencv2/core.hpp>

#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"

namespace vnect::blazepose {

// How samples outside the image are filled.
enum class BorderMode {
  kZero,       // Any sample whose position lies outside the image is 0 (before value mapping):
               // a hard cut, not a blend with a zero border (the detector's letterbox).
  kReplicate,  // Positions are clamped to the image (the landmark crop).
};

// Output of an image-to-tensor conversion (MediaPipe's ImageToTensorCalculator, GPU path).
struct TensorTransformOptions {
  int output_width = 256;              // Tensor width in pixels.
  int output_height = 256;             // Tensor height in pixels.
  float range_min = 0.0f;              // Value a 0 byte maps to.
  float range_max = 1.0f;              // Value a 255 byte maps to.
  BorderMode border = BorderMode::kReplicate;
};

// Grows `roi` (pixels) to the tensor's aspect ratio around its centre and returns the padding
// that this added, as fractions of the grown rectangle (MediaPipe's PadRoi with keep_aspect_ratio).
LetterboxPadding PadRoiToAspect(int output_width, int output_height, RotatedRect* roi);

// Samples the rotated rectangle `roi` (pixels, already padded to the tensor's aspect) of the
// 8-bit image `bgr` (3 channels, BGR as OpenCV decodes) into `tensor` (output_height ×
// output_width × 3 floats, NHWC, RGB as the networks expect): tensor pixel (i, j) takes the bilinear sample at the image position that its
// centre ((i + 0.5) / w, (j + 0.5) / h) maps to, with image pixel centres at (k + 0.5).
void ImageToTensor(const cv::Mat& bgr, const RotatedRect& roi,
                   const TensorTransformOptions& options, float* tensor);

}  // namespace vnect::blazepose
