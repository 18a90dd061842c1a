#pragma once

#include <array>

#include "vnect/core/hands.h"
#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"

// The regions MediaPipe Holistic's hand path runs its two networks on (docs/hands.md), in its
// float32 arithmetic so that the regions are its own to within rounding. Points are normalised by
// the image size (x by width, y by height), as MediaPipe's landmarks are.
namespace vnect::hands {

using blazepose::NormalizedRect;
using blazepose::Point2f;

// The region hand_recrop runs on, from the body's wrist, pinky and index landmarks: centred on the
// estimated middle finger M = (2·index + pinky) / 3, side 2·|M − wrist| in pixels, rotated so that
// wrist → M points up in the crop; then moved by −0.1 side along its own y axis, squared and
// scaled 2.7× (HandLandmarksFromPoseToRecropRoi).
NormalizedRect RoiFromPose(const Point2f& wrist, const Point2f& pinky, const Point2f& index,
                           int image_width, int image_height);

// The region the hand landmark network runs on, from hand_recrop's two keypoints (the crop's
// centre and a point on its edge): centred on the first, side 2·|K1 − K0|, rotated so that K0 → K1
// points down; then moved by −0.1 side along its y axis and squared (HandRecropByRoiCpu).
NormalizedRect RoiFromRecrop(const std::array<Point2f, 2>& keypoints, int image_width,
                             int image_height);

// The tracking region from a frame's 21 hand landmarks: the box around the wrist and the palm's
// MCP and PIP joints, rotated so the wrist → middle knuckles direction points up, then moved by
// −0.1 side, squared and scaled 2× (HandLandmarksToRoi).
NormalizedRect RoiFromHandLandmarks(const std::array<Point2f, kNumHandLandmarks>& landmarks,
                                    int image_width, int image_height);

// Whether the previous frame's region may be kept (MediaPipe's RoiTrackingCalculator with the
// Holistic hand settings): it differs from this frame's re-crop region by at most 40° of rotation,
// 20 % of its size in translation along each of its axes and 40 % in size, and the previous
// landmarks all lie inside the re-crop region shrunk by 10 %.
bool KeepsTracking(const NormalizedRect& previous, const std::array<Point2f, kNumHandLandmarks>&
                                                       previous_landmarks,
                   const NormalizedRect& recrop, int image_width, int image_height);

}  // namespace vnect::hands
