#include "vnect/regressor/blazepose/rect.h"

#include <cmath>
#include <numbers>

namespace vnect::blazepose {

RotatedRect ToPixels(const NormalizedRect& rect, int image_width, int image_height) {
  return RotatedRect{rect.x_center * image_width, rect.y_center * image_height,
                     rect.width * image_width, rect.height * image_height, rect.rotation};
}

float NormalizeRadians(float angle) {
  constexpr double kPi = std::numbers::pi;
  return static_cast<float>(angle - 2 * kPi * std::floor((angle - (-kPi)) / (2 * kPi)));
}

}  // namespace vnect::blazepose
