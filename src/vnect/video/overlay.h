#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/geometry/camera.h"

namespace vnect {

struct OverlayOptions {
  // Side of the 3D view in the top-right corner, as a fraction of the frame height (0 = none).
  double inset_fraction = 0.35;
  // The 3D view looks at the root-relative skeleton from this angle around the vertical axis, deg
  // (0 = the camera's own view, 90 = from the person's right... a side view shows depth).
  double inset_azimuth_deg = 60.0;
  // Extent of the 3D view's square, mm: a person up to this tall fits.
  double inset_extent_mm = 2200.0;
  // Keypoints with less confidence are not drawn, in [0, 1].
  double min_confidence = 0.1;
  // The floor grid, once the floor is known: lines this far apart (mm, > 0) ...
  double floor_grid_spacing_mm = 500.0;
  // ... out to this distance from the point of the floor under the person (mm, >= 0; 0 = no grid).
  double floor_grid_extent_mm = 3000.0;

  Status Validate() const;
};

// Draws a frame's result onto a copy of `bgr`: the 2D keypoints' skeleton (the CNN's K_t), the
// fitted skeleton's projection when `camera` is given (through its lens distortion, as the image
// was taken: PinholeCamera::ProjectDistorted), a small view of the fitted 3D skeleton, and a line
// with the frame index and tracking state. Untracked frames get only the status line. Right-side
// bones are drawn red, left-side blue, the spine green; fitted fingers (a fit with hands) thin, in
// their side's colour, grey where the hand is not seen. Once the floor is known (the pose has a
// world_from_camera) and with `camera`: the floor grid (kFloorGridColour) on the real floor, a
// standing toe joint's height (floor_frame.h, kToeJointHeightMm) under the toe-joint plane, fixed
// in the floor frame, around the person; and a ring (kPlantedFootColour) on each planted foot
// point.
inline const cv::Scalar kFloorGridColour(60, 200, 120);   // BGR: green-teal.
inline const cv::Scalar kPlantedFootColour(0, 230, 255);  // BGR: yellow.

cv::Mat DrawOverlay(const cv::Mat& bgr, const SkeletonPose& pose, const PinholeCamera* camera,
                    const OverlayOptions& options);

// Several people's overlay: each as DrawOverlay draws one, but all in their own colour
// (PersonColour) with "id k" at their region's corner, everyone in the one 3D view, and a status
// line with the frame index and how many are tracked.
struct OverlayPerson {
  int id = 0;
  const SkeletonPose* pose = nullptr;
};
cv::Mat DrawPeopleOverlay(const cv::Mat& bgr, int64_t frame,
                          const std::vector<OverlayPerson>& people, const PinholeCamera* camera,
                          const OverlayOptions& options);

// The colour a person's id is drawn in (BGR), distinct for ids 0–7.
cv::Scalar PersonColour(int id);

}  // namespace vnect
