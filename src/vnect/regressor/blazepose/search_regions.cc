#include "vnect/regressor/blazepose/search_regions.h"

#include <algorithm>
#include <cmath>

namespace vnect::blazepose {

std::vector<RotatedRect> SearchRegions(int image_width, int image_height) {
  const float w = static_cast<float>(image_width), h = static_cast<float>(image_height);
  std::vector<RotatedRect> regions = {RotatedRect{0.5f * w, 0.5f * h, w, h, 0.0f}};
  const float side = std::min(w, h), length = std::max(w, h);
  if (length - side < 1.0f) return regions;
  // Squares from one end to the other, strides at most half a side.
  const int squares = static_cast<int>(std::ceil((length - side) / (0.5f * side))) + 1;
  const float stride = (length - side) / (squares - 1);
  for (int i = 0; i < squares; ++i) {
    const float center = 0.5f * side + i * stride;
    regions.push_back(w >= h ? RotatedRect{center, 0.5f * h, side, side, 0.0f}
                             : RotatedRect{0.5f * w, center, side, side, 0.0f});
  }
  return regions;
}

PoseDetection DetectionInImage(const PoseDetection& in_region, const RotatedRect& region,
                               int image_width, int image_height) {
  const float left = region.center_x - 0.5f * region.width;
  const float top = region.center_y - 0.5f * region.height;
  auto x = [&](float u) { return (left + u * region.width) / image_width; };
  auto y = [&](float v) { return (top + v * region.height) / image_height; };
  PoseDetection out = in_region;
  out.x_min = x(in_region.x_min);
  out.y_min = y(in_region.y_min);
  out.width = in_region.width * region.width / image_width;
  out.height = in_region.height * region.height / image_height;
  for (size_t k = 0; k < out.keypoints.size(); ++k) {
    out.keypoints[k] = Point2f{x(in_region.keypoints[k].x), y(in_region.keypoints[k].y)};
  }
  return out;
}

}  // namespace vnect::blazepose
