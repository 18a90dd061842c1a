#pragma once

#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"

namespace vnect::blazepose {

// The landmark model's region from two alignment points (normalised image coordinates): the
// detection's keypoints 0 and 1, or the landmark model's auxiliary landmarks 33 and 34.
// Centred on `center`, square in pixels with side 2·|scale_point − center|·`scale`, rotated so
// that center → scale_point points up in the crop (MediaPipe's AlignmentPointsRectsCalculator
// with target angle 90°, then RectTransformationCalculator with square_long).
NormalizedRect RoiFromAlignmentPoints(const Point2f& center, const Point2f& scale_point,
                                      int image_width, int image_height, float scale);

}  // namespace vnect::blazepose
