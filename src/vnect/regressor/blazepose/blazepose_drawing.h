#pragma once

#include <opencv2/core.hpp>

#include "vnect/regressor/blazepose/blazepose_regressor.h"

namespace vnect::blazepose {

// Draws one frame's BlazePose result onto a copy of `bgr`: the landmark region (yellow rotated
// square), MediaPipe's 35 landmark connections (the person's right side red, left side blue, the
// middle green), the 33 landmarks (filled if visibility ≥ 0.5, hollow otherwise) and the 21 joints
// mapped from them, `joints` (white dots). An image with nobody found gets a "no person" label.
cv::Mat DrawBlazePose(const cv::Mat& bgr, const BlazePoseResult& result,
                      const Keypoints2D& joints);

}  // namespace vnect::blazepose
