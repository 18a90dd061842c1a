#pragma once

#include <array>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vnect/core/joints.h"

namespace vnect::location_map::testing {

// Where the generated test networks are (LOCATION_MAP_FIXTURE_DIR, written at build time).
std::string FixturePath(const std::string& name);

// The 21 BGR colour codes in [0, 1] of the "colour" test network (colour_codes.json): heatmap j
// responds to pixels of colour code j.
std::array<Eigen::Vector3d, kNumJoints> LoadColourCodes();

// A black frame with one Gaussian blob per joint: pixel = 255 · exp(−r²/2σ²) · code of the nearest
// joint centre (so blobs never mix colours), drawn where the Gaussian is above 0.05.
// `centres_px` in continuous image coordinates (pixel centres at +0.5).
cv::Mat RenderBlobs(cv::Size size, const std::array<Eigen::Vector2d, kNumJoints>& centres_px,
                    const std::array<double, kNumJoints>& sigma_px,
                    const std::array<Eigen::Vector3d, kNumJoints>& codes);

}  // namespace vnect::location_map::testing
