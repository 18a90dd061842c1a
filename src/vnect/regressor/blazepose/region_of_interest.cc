#include "vnect/regressor/blazepose/region_of_interest.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vnect::blazepose {

NormalizedRect RoiFromAlignmentPoints(const Point2f& center, const Point2f& scale_point,
                                      int image_width, int image_height, float scale) {
  const float x0 = center.x * image_width;
  const float y0 = center.y * image_height;
  const float x1 = scale_point.x * image_width;
  const float y1 = scale_point.y * image_height;
  const float box_size = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0)) * 2.0f;
  constexpr float kTargetAngle = std::numbers::pi_v<float> / 2.0f;  // "Up" in the crop.
  NormalizedRect rect;
  rect.x_center = x0 / image_width;
  rect.y_center = y0 / image_height;
  rect.rotation = NormalizeRadians(kTargetAngle - std::atan2(-(y1 - y0), x1 - x0));
  // MediaPipe stores the square normalised, then RectTransformationCalculator takes the long side
  // back in pixels; the round trip is kept so that the float results are MediaPipe's.
  const float long_side = std::max(box_size / image_width * image_width,
                                   box_size / image_height * image_height);
  rect.width = long_side / image_width * scale;
  rect.height = long_side / image_height * scale;
  return rect;
}

}  // namespace vnect::blazepose
