#pragma once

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

  Status Validate() const;
};

// Draws a frame's result onto a copy of `bgr`: the 2D keypoints' skeleton (the CNN's K_t), the
// fitted skeleton's projection when `camera` is given (through its lens distortion, as the image
// was taken: PinholeCamera::ProjectDistorted), a small view of the fitted 3D skeleton, and a line
// with the frame index and tracking state. Untracked frames get only the status line. Right-side
// bones are drawn red, left-side blue, the spine green.
cv::Mat DrawOverlay(const cv::Mat& bgr, const SkeletonPose& pose, const PinholeCamera* camera,
                    const OverlayOptions& options);

}  // namespace vnect
