#pragma once

#include <span>

#include <array>

#include <Eigen/Core>

#include "vnect/core/observation.h"
#include "vnect/core/status.h"
#include "vnect/geometry/camera.h"

namespace vnect::fitting {

// The root position d (camera space, mm) that best re-projects root-relative 3D joints onto 2D
// keypoints: argmin_d Σ_j w_j ‖Π(P^L_j + d) − K_j‖². Closed form first: multiplying out the
// projection makes every keypoint two equations linear in d,
//   fx (X_j + d_x) − (u_j − cx)(Z_j + d_z) = 0,   fy (Y_j + d_y) − (v_j − cy)(Z_j + d_z) = 0,
// solved by weighted linear least squares; then `refine_iterations` Gauss–Newton steps on the
// re-projection error itself. This is the fitter's first-frame initialisation and the `--raw`
// baseline. `keypoints_px` must be undistorted. Fails if fewer than 2 joints have weight > 0, the
// system is degenerate, or the solution lies behind the camera.
StatusOr<Eigen::Vector3d> SolveRootPosition(const PinholeCamera& camera,
                                            std::span<const Eigen::Vector3d> joints_mm,
                                            std::span<const Eigen::Vector2d> keypoints_px,
                                            std::span<const double> weights,
                                            int refine_iterations = 3);

}  // namespace vnect::fitting
