#include "vnect/regressor/blazepose/blazepose_drawing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "vnect/regressor/blazepose/pose_connections.h"

namespace vnect::blazepose {
namespace {

// BlazePose numbers the person's left side with odd indices from 1 (face) and 11 (body) on.
enum class Side { kLeft, kRight, kMiddle };
Side SideOf(int landmark) {
  if (landmark == 0) return Side::kMiddle;
  if (landmark <= 10) return (landmark <= 3 || landmark == 7 || landmark == 9) ? Side::kLeft
                                                                               : Side::kRight;
  return landmark % 2 == 1 ? Side::kLeft : Side::kRight;
}

cv::Scalar ColorOf(Side side) {
  switch (side) {
    case Side::kLeft: return {255, 128, 0};
    case Side::kRight: return {0, 0, 255};
    case Side::kMiddle: return {0, 200, 0};
  }
  return {255, 255, 255};
}

// cv::Point with 4 fractional bits, so that lines are drawn at sub-pixel positions; the project's
// coordinates put pixel (i, j)'s centre at (i + 0.5, j + 0.5), OpenCV's drawing at (i, j).
constexpr int kShift = 4;
cv::Point ToDrawing(double x, double y) {
  return {static_cast<int>(std::lround((x - 0.5) * (1 << kShift))),
          static_cast<int>(std::lround((y - 0.5) * (1 << kShift)))};
}

}  // namespace

cv::Mat DrawBlazePose(const cv::Mat& bgr, const BlazePoseResult& result,
                      const Keypoints2D& joints) {
  cv::Mat out = bgr.clone();
  const int scale = std::max(1, std::min(out.cols, out.rows) / 300);  // Line width.
  if (!result.detected) {
    cv::putText(out, "no person", {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8 * scale,
                {0, 0, 255}, 2 * scale);
    return out;
  }
  const RotatedRect roi = ToPixels(result.roi, out.cols, out.rows);
  const double c = std::cos(roi.rotation), s = std::sin(roi.rotation);
  std::array<cv::Point, 4> corners;
  const std::array<std::pair<double, double>, 4> unit = {{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5},
                                                          {-0.5, 0.5}}};
  for (int k = 0; k < 4; ++k) {
    const double u = unit[k].first * roi.width, v = unit[k].second * roi.height;
    corners[k] = ToDrawing(roi.center_x + c * u - s * v, roi.center_y + s * u + c * v);
  }
  for (int k = 0; k < 4; ++k) {
    cv::line(out, corners[k], corners[(k + 1) % 4], {0, 220, 255}, scale, cv::LINE_AA, kShift);
  }
  const auto& lm = result.landmarks;
  for (const auto& [a, b] : kPoseConnections) {
    const Side side = SideOf(a) == SideOf(b) ? SideOf(a) : Side::kMiddle;
    cv::line(out, ToDrawing(lm[a].x, lm[a].y), ToDrawing(lm[b].x, lm[b].y), ColorOf(side),
             scale, cv::LINE_AA, kShift);
  }
  for (size_t i = 0; i < lm.size(); ++i) {
    const bool visible = lm[i].visibility >= 0.5f;
    cv::circle(out, ToDrawing(lm[i].x, lm[i].y), (2 * scale + 1) << kShift,
               ColorOf(SideOf(static_cast<int>(i))), visible ? cv::FILLED : scale, cv::LINE_AA,
               kShift);
  }
  for (const Keypoint2D& joint : joints) {
    cv::circle(out, ToDrawing(joint.px.x(), joint.px.y()), (scale + 1) << kShift,
               {255, 255, 255}, cv::FILLED, cv::LINE_AA, kShift);
  }
  return out;
}

}  // namespace vnect::blazepose
