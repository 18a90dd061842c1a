#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/status.h"

namespace vnect {

// A pinhole camera with optional lens distortion (paper §4.2: "we assume the pinhole projection
// model"). Frames (docs/architecture.md): camera space is OpenCV's (x right, y down, z forward,
// mm); image coordinates are the project's pixels, in which pixel (i, j) has its centre at
// (i + 0.5, j + 0.5) (core/observation.h). OpenCV calibrations put pixel centres at integers, so
// FromOpenCvYaml shifts the principal point by +0.5 px on reading.
//
// Distortion (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]]) is kept apart from the pinhole model: the fitter
// works on undistorted keypoints (UndistortPixel) and the ideal projection Project(); a simulator that
// wants what a real lens sees uses ProjectDistorted().
class PinholeCamera {
 public:
  // The paper's assumption when the calibration is unknown (§4.2).
  static constexpr double kDefaultVerticalFovDeg = 54.0;

  // A camera with focal lengths fx, fy and principal point (cx, cy) in the project's pixel
  // convention, for an image of width x height pixels. CHECKs that the values are finite and positive.
  PinholeCamera(double fx, double fy, double cx, double cy, int width, int height);

  // Square pixels, principal point at the image centre, and the focal length that gives the vertical
  // field of view `vertical_fov_deg` (in (0, 180)) over `height` pixels.
  static StatusOr<PinholeCamera> FromVerticalFov(double vertical_fov_deg, int width, int height);

  // Reads an OpenCV calibration file (YAML or XML, as written by cv::FileStorage or OpenCV's
  // calibration sample): `camera_matrix` (3x3, required), `distortion_coefficients` or
  // `dist_coeffs` (optional, 4, 5 or 8 values), `image_width` and `image_height` (required, or
  // `image_size: [w, h]`). Errors name the file and the field.
  static StatusOr<PinholeCamera> FromOpenCvYaml(const std::string& path);

  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Vertical field of view in degrees implied by fy and the image height.
  double VerticalFovDeg() const;

  // OpenCV distortion coefficients (k1, k2, p1, p2, k3, k4, k5, k6); all zero if none were given.
  const std::array<double, 8>& distortion() const { return distortion_; }
  bool has_distortion() const;
  // Sets the distortion coefficients; `coefficients` must hold 4, 5 or 8 finite values.
  Status SetDistortion(const std::vector<double>& coefficients);

  // Ideal pinhole projection of a point in camera space (mm) to pixels. Templated so that cost
  // functions can use it with ceres::Jet. The point must be in front of the camera (z > 0); for
  // z <= 0 the result is meaningless (callers check).
  template <typename T>
  Eigen::Matrix<T, 2, 1> Project(const Eigen::Matrix<T, 3, 1>& point_in_cam) const {
    const T inv_z = T(1.0) / point_in_cam.z();
    return {T(fx_) * point_in_cam.x() * inv_z + T(cx_), T(fy_) * point_in_cam.y() * inv_z + T(cy_)};
  }

  // Jacobian of Project() with respect to the point, 2x3.
  Eigen::Matrix<double, 2, 3> ProjectJacobian(const Eigen::Vector3d& point_in_cam) const;

  // Projection through the lens distortion: what a real image of this camera shows.
  Eigen::Vector2d ProjectDistorted(const Eigen::Vector3d& point_in_cam) const;
  // Removes lens distortion from an observed pixel, so that Project() of the true point matches it.
  // Returns the pixel unchanged when the camera has no distortion.
  Eigen::Vector2d UndistortPixel(const Eigen::Vector2d& px) const;

  // The ray through a pixel, scaled to depth z = depth_mm (the inverse of Project()).
  Eigen::Vector3d Unproject(const Eigen::Vector2d& px, double depth_mm) const;

 private:
  double fx_, fy_, cx_, cy_;
  int width_, height_;
  std::array<double, 8> distortion_{};
};

}  // namespace vnect
