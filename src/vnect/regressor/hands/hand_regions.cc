#include "vnect/regressor/hands/hand_regions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace vnect::hands {
namespace {

using blazepose::NormalizeRadians;

constexpr float kPi = std::numbers::pi_v<float>;

// MediaPipe's RectTransformationCalculator: the shift is in units of the rectangle's size before
// squaring and scaling, along its own (rotated) axes.
NormalizedRect Transform(NormalizedRect rect, int image_width, int image_height, float shift_y,
                         float scale) {
  const float w = static_cast<float>(image_width), h = static_cast<float>(image_height);
  const float x_shift = (-h * rect.height * shift_y * std::sin(rect.rotation)) / w;
  const float y_shift = (h * rect.height * shift_y * std::cos(rect.rotation)) / h;
  rect.x_center += x_shift;
  rect.y_center += y_shift;
  const float long_side = std::max(rect.width * w, rect.height * h);
  rect.width = long_side / w * scale;
  rect.height = long_side / h * scale;
  return rect;
}

// A square region centred on `center` with side 2·|scale_point − center| (pixels), rotated so that
// center → scale_point points at `target_angle` (MediaPipe's DetectionsToRects alignment).
NormalizedRect AlignedRect(const Point2f& center, const Point2f& scale_point, float target_angle,
                           int image_width, int image_height) {
  const float w = static_cast<float>(image_width), h = static_cast<float>(image_height);
  const float x0 = center.x * w, y0 = center.y * h;
  const float x1 = scale_point.x * w, y1 = scale_point.y * h;
  const float box_size = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0)) * 2.0f;
  NormalizedRect rect;
  rect.x_center = x0 / w;
  rect.y_center = y0 / h;
  rect.width = box_size / w;
  rect.height = box_size / h;
  rect.rotation = NormalizeRadians(target_angle - std::atan2(-(y1 - y0), x1 - x0));
  return rect;
}

}  // namespace

NormalizedRect RoiFromPose(const Point2f& wrist, const Point2f& pinky, const Point2f& index,
                           int image_width, int image_height) {
  const float w = static_cast<float>(image_width), h = static_cast<float>(image_height);
  // MediaPipe estimates the middle finger in pixels, then normalises it again.
  const Point2f middle{(2.0f * index.x * w + pinky.x * w) / 3.0f / w,
                       (2.0f * index.y * h + pinky.y * h) / 3.0f / h};
  NormalizedRect rect = AlignedRect(middle, wrist, 0.0f, image_width, image_height);
  // The side is 2·|M − wrist| like AlignedRect's, but the angle is that of wrist → M, up.
  rect.rotation = NormalizeRadians(
      kPi / 2 - std::atan2(-(middle.y * h - wrist.y * h), middle.x * w - wrist.x * w));
  return Transform(rect, image_width, image_height, -0.1f, 2.7f);
}

NormalizedRect RoiFromRecrop(const std::array<Point2f, 2>& keypoints, int image_width,
                             int image_height) {
  const NormalizedRect rect =
      AlignedRect(keypoints[0], keypoints[1], -kPi / 2, image_width, image_height);
  return Transform(rect, image_width, image_height, -0.1f, 1.0f);
}

NormalizedRect RoiFromHandLandmarks(const std::array<Point2f, kNumHandLandmarks>& landmarks,
                                    int image_width, int image_height) {
  // The wrist and the joints that move least with the fingers: thumb CMC-IP, the other fingers'
  // MCP and PIP (MediaPipe's palm subset).
  constexpr int kPalm[] = {0, 1, 2, 3, 5, 6, 9, 10, 13, 14, 17, 18};
  const float w = static_cast<float>(image_width), h = static_cast<float>(image_height);
  const Point2f& wrist = landmarks[0];
  const Point2f &index_mcp = landmarks[5], &middle_mcp = landmarks[9], &ring_mcp = landmarks[13];
  const float x1 = ((index_mcp.x + ring_mcp.x) / 2.0f + middle_mcp.x) / 2.0f * w;
  const float y1 = ((index_mcp.y + ring_mcp.y) / 2.0f + middle_mcp.y) / 2.0f * h;
  const float rotation =
      NormalizeRadians(kPi / 2 - std::atan2(-(y1 - wrist.y * h), x1 - wrist.x * w));
  const float reverse = NormalizeRadians(-rotation);

  float min_x = std::numeric_limits<float>::max(), min_y = min_x;
  float max_x = std::numeric_limits<float>::lowest(), max_y = max_x;
  for (int i : kPalm) {
    min_x = std::min(min_x, landmarks[i].x);
    max_x = std::max(max_x, landmarks[i].x);
    min_y = std::min(min_y, landmarks[i].y);
    max_y = std::max(max_y, landmarks[i].y);
  }
  const float axis_center_x = (max_x + min_x) / 2.0f, axis_center_y = (max_y + min_y) / 2.0f;
  // The box in the hand's own axes, about the axis-aligned centre, in pixels.
  min_x = min_y = std::numeric_limits<float>::max();
  max_x = max_y = std::numeric_limits<float>::lowest();
  for (int i : kPalm) {
    const float x = (landmarks[i].x - axis_center_x) * w;
    const float y = (landmarks[i].y - axis_center_y) * h;
    const float px = x * std::cos(reverse) - y * std::sin(reverse);
    const float py = x * std::sin(reverse) + y * std::cos(reverse);
    min_x = std::min(min_x, px);
    max_x = std::max(max_x, px);
    min_y = std::min(min_y, py);
    max_y = std::max(max_y, py);
  }
  const float center_x = (max_x + min_x) / 2.0f, center_y = (max_y + min_y) / 2.0f;
  NormalizedRect rect;
  rect.x_center =
      (center_x * std::cos(rotation) - center_y * std::sin(rotation) + w * axis_center_x) / w;
  rect.y_center =
      (center_x * std::sin(rotation) + center_y * std::cos(rotation) + h * axis_center_y) / h;
  rect.width = (max_x - min_x) / w;
  rect.height = (max_y - min_y) / h;
  rect.rotation = rotation;
  return Transform(rect, image_width, image_height, -0.1f, 2.0f);
}

bool KeepsTracking(const NormalizedRect& previous,
                   const std::array<Point2f, kNumHandLandmarks>& previous_landmarks,
                   const NormalizedRect& recrop, int image_width, int image_height) {
  constexpr float kMaxRotationDegrees = 40.0f, kMaxTranslation = 0.2f, kMaxScale = 0.4f;
  constexpr float kRecropMargin = -0.1f;
  const float w = static_cast<float>(image_width), h = static_cast<float>(image_height);
  // Both in the re-crop region's axes.
  const float cosa = std::cos(-recrop.rotation), sina = std::sin(-recrop.rotation);
  auto rotated = [&](float x, float y) {
    return Point2f{x * w * cosa - y * h * sina, x * w * sina + y * h * cosa};
  };
  const Point2f prev_center = rotated(previous.x_center, previous.y_center);
  const Point2f recrop_center = rotated(recrop.x_center, recrop.y_center);
  const float recrop_w = recrop.width * w, recrop_h = recrop.height * h;

  float rotation_diff = (previous.rotation - recrop.rotation) / kPi * 180.0f;
  if (rotation_diff > 180.0f) rotation_diff -= 360.0f;
  if (rotation_diff < -180.0f) rotation_diff += 360.0f;
  if (std::abs(rotation_diff) > kMaxRotationDegrees) return false;
  if (std::abs(prev_center.x - recrop_center.x) > recrop_w * kMaxTranslation) return false;
  if (std::abs(prev_center.y - recrop_center.y) > recrop_h * kMaxTranslation) return false;
  if (std::abs(previous.width * w - recrop_w) > recrop_w * kMaxScale) return false;
  if (std::abs(previous.height * h - recrop_h) > recrop_h * kMaxScale) return false;

  const float half_w = recrop_w * (1.0f + kRecropMargin) * 0.5f;
  const float half_h = recrop_h * (1.0f + kRecropMargin) * 0.5f;
  return std::all_of(previous_landmarks.begin(), previous_landmarks.end(), [&](const Point2f& p) {
    const Point2f q = rotated(p.x, p.y);
    return recrop_center.x - half_w < q.x && q.x < recrop_center.x + half_w &&
           recrop_center.y - half_h < q.y && q.y < recrop_center.y + half_h;
  });
}

}  // namespace vnect::hands
