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
  const uint8_t* data = bgr.data;
  const size_t step = bgr.step;
  const float inv_out_w = 1.0f / out_w;
  // Bilinear between the four pixel centres around (x, y), BGR → RGB; (fx, fy) are already
  // clamped so that the 2 × 2 neighbourhood lies in the image.
  auto sample = [&](float fx, float fy, int x1_step, size_t y1_step, float* out) {
    const int x0 = static_cast<int>(fx);
    const int y0 = static_cast<int>(fy);
    const float ax = fx - x0;
    const float ay = fy - y0;
    const uint8_t* p00 = data + y0 * step + x0 * 3;
    const uint8_t* p01 = p00 + x1_step;
    const uint8_t* p10 = p00 + y1_step;
    const uint8_t* p11 = p10 + x1_step;
    for (int ch = 0; ch < 3; ++ch) {  // ch counts RGB; the image is BGR.
      const int k = 2 - ch;
      const float top = p00[k] + ax * (p01[k] - p00[k]);
      const float bottom = p10[k] + ax * (p11[k] - p10[k]);
      out[ch] = (top + ay * (bottom - top)) * alpha + beta;
    }
  };
  for (int j = 0; j < out_h; ++j) {
    const float v = (j + 0.5f) / out_h;
    const float row_x = m01 * v + t0;
    const float row_y = m11 * v + t1;
    float* out = tensor + static_cast<size_t>(j) * out_w * 3;
    for (int i = 0; i < out_w; ++i, out += 3) {
      const float u = (i + 0.5f) * inv_out_w;
      const float x = m00 * u + row_x;  // Image pixels, continuous.
      const float y = m10 * u + row_y;
      if (x >= 0.5f && y >= 0.5f && x < width - 0.5f && y < height - 0.5f) {
        sample(x - 0.5f, y - 0.5f, 3, step, out);  // Interior: no clamping needed.
        continue;
      }
      // Outside (or not a number, from a degenerate region: never read memory with it).
      if (!std::isfinite(x) || !std::isfinite(y) ||
          (zero_border && (x < 0.0f || x > width || y < 0.0f || y > height))) {
        out[0] = out[1] = out[2] = beta;
        continue;
      }
      // Edge: clamp to the outermost pixel centres (replicated border).
      const float fx = std::clamp(x - 0.5f, 0.0f, static_cast<float>(width - 1));
      const float fy = std::clamp(y - 0.5f, 0.0f, static_cast<float>(height - 1));
      const bool last_col = static_cast<int>(fx) >= width - 1;
      const bool last_row = static_cast<int>(fy) >= height - 1;
      sample(fx, fy, last_col ? 0 : 3, last_row ? 0 : step, out);
    }
  }
}

}  // namespace vnect::blazepose
