#include "vnect/regressor/blazepose/image_to_tensor.h"

#include <algorithm>
#include <cmath>

#include <glog/logging.h>

namespace vnect::blazepose {

LetterboxPadding PadRoiToAspect(int output_width, int output_height, RotatedRect* roi) {
  const float tensor_aspect = static_cast<float>(output_height) / output_width;
  const float roi_aspect = roi->height / roi->width;
  float horizontal = 0.0f;
  float vertical = 0.0f;
  if (tensor_aspect > roi_aspect) {
    roi->height = roi->width * tensor_aspect;
    vertical = (1.0f - roi_aspect / tensor_aspect) / 2.0f;
  } else {
    roi->width = roi->height / tensor_aspect;
    horizontal = (1.0f - tensor_aspect / roi_aspect) / 2.0f;
  }
  return {horizontal, vertical, horizontal, vertical};
}

void ImageToTensor(const cv::Mat& bgr, const RotatedRect& roi,
                   const TensorTransformOptions& options, float* tensor) {
  CHECK_EQ(bgr.type(), CV_8UC3);
  CHECK(!bgr.empty());
  const int width = bgr.cols;
  const int height = bgr.rows;
  // The affine map from tensor coordinates in [0, 1] to image pixels: scale to the rectangle,
  // rotate, move to its centre (MediaPipe's GetRotatedSubRectToRectTransformMatrix).
  const float c = std::cos(roi.rotation);
  const float s = std::sin(roi.rotation);
  const float m00 = roi.width * c, m01 = -roi.height * s;
  const float m10 = roi.width * s, m11 = roi.height * c;
  const float t0 = -0.5f * roi.width * c + 0.5f * roi.height * s + roi.center_x;
  const float t1 = -0.5f * roi.height * c - 0.5f * roi.width * s + roi.center_y;
  const float alpha = (options.range_max - options.range_min) / 255.0f;
  const float beta = options.range_min;
  const bool zero_border = options.border == BorderMode::kZero;
  const int out_w = options.output_width;
  const int out_h = options.output_height;
  for (int j = 0; j < out_h; ++j) {
    const float v = (j + 0.5f) / out_h;
    float* out_row = tensor + static_cast<size_t>(j) * out_w * 3;
    for (int i = 0; i < out_w; ++i) {
      const float u = (i + 0.5f) / out_w;
      const float x = m00 * u + m01 * v + t0;  // Image pixels, continuous.
      const float y = m10 * u + m11 * v + t1;
      float* out = out_row + i * 3;
      if (zero_border && (x < 0.0f || x > width || y < 0.0f || y > height)) {
        out[0] = out[1] = out[2] = beta;
        continue;
      }
      // Bilinear between the four pixel centres around (x, y), edges clamped.
      const float fx = std::clamp(x - 0.5f, 0.0f, static_cast<float>(width - 1));
      const float fy = std::clamp(y - 0.5f, 0.0f, static_cast<float>(height - 1));
      const int x0 = static_cast<int>(fx);
      const int y0 = static_cast<int>(fy);
      const int x1 = std::min(x0 + 1, width - 1);
      const int y1 = std::min(y0 + 1, height - 1);
      const float ax = fx - x0;
      const float ay = fy - y0;
      const uint8_t* p00 = bgr.ptr<uint8_t>(y0) + x0 * 3;
      const uint8_t* p01 = bgr.ptr<uint8_t>(y0) + x1 * 3;
      const uint8_t* p10 = bgr.ptr<uint8_t>(y1) + x0 * 3;
      const uint8_t* p11 = bgr.ptr<uint8_t>(y1) + x1 * 3;
      for (int ch = 0; ch < 3; ++ch) {  // ch counts RGB; the image is BGR.
        const int k = 2 - ch;
        const float top = p00[k] + ax * (p01[k] - p00[k]);
        const float bottom = p10[k] + ax * (p11[k] - p10[k]);
        out[ch] = (top + ay * (bottom - top)) * alpha + beta;
      }
    }
  }
}

}  // namespace vnect::blazepose
