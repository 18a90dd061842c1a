#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "vnect/regressor/blazepose/blazepose_regressor.h"

namespace vnect::blazepose {

// The image with the bodies of people already found painted over in mid grey, so that a detector
// or landmark pass there finds the person behind them: BlazePose's landmark network is a
// single-person network and, shown two overlapping people, follows the nearer one (a photo of
// five skiers: the pass in the box of one behind put its hips and ankles on the skier in front,
// and was dropped as his duplicate; docs/run.md, "Several people"). Each body is painted as its
// bones (MediaPipe's connections between its landmarks), each as wide as a limb, a twelfth of the
// person's size, with its torso filled; people not `detected` are left as they are.
cv::Mat MaskPeople(const cv::Mat& bgr, const std::vector<const BlazePoseResult*>& people);

}  // namespace vnect::blazepose
