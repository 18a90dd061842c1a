#include "vnect/geometry/floor_frame.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glog/logging.h>

namespace vnect {

Eigen::Isometry3d FloorFromCamera(const GroundPlane& floor, const Eigen::Vector3d& origin_in_cam) {
  const Eigen::Vector3d up = floor.normal;
  CHECK_NEAR(up.norm(), 1.0, 1e-6);
  Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX() - up.x() * up;
  CHECK_GT(x_axis.norm(), 1e-6) << "floor normal parallel to the camera's x axis";
  x_axis.normalize();
  const Eigen::Vector3d z_axis = x_axis.cross(up);
  Eigen::Matrix3d floor_from_camera_rotation;
  floor_from_camera_rotation.row(0) = x_axis.transpose();
  floor_from_camera_rotation.row(1) = up.transpose();
  floor_from_camera_rotation.row(2) = z_axis.transpose();
  const Eigen::Vector3d origin_on_floor = origin_in_cam - floor.HeightMm(origin_in_cam) * up;
  Eigen::Isometry3d floor_from_camera = Eigen::Isometry3d::Identity();
  floor_from_camera.linear() = floor_from_camera_rotation;
  floor_from_camera.translation() = -floor_from_camera_rotation * origin_on_floor;
  return floor_from_camera;
}

StatusOr<GroundPlane> GroundFromCameraPose(double camera_height_mm, double pitch_deg) {
  if (!(camera_height_mm > 0.0 && camera_height_mm < 100'000.0)) {
    return InvalidArgumentError("camera height must be in (0, 100000) mm above the floor, got " +
                                std::to_string(camera_height_mm));
  }
  if (!(pitch_deg > -90.0 && pitch_deg < 90.0)) {
    return InvalidArgumentError("camera pitch must be in (-90, 90) degrees (positive: looking "
                                "down), got " + std::to_string(pitch_deg));
  }
  const double pitch_rad = pitch_deg * M_PI / 180.0;
  // A camera pitched down has its forward axis (+z) tilted towards the floor: up · z = −sin(pitch);
  // its image-down axis (+y) points mostly down: up · y = −cos(pitch). The camera centre, the
  // origin, is camera_height_mm above the plane.
  GroundPlane floor;
  floor.normal = Eigen::Vector3d(0.0, -std::cos(pitch_rad), -std::sin(pitch_rad));
  floor.offset_mm = camera_height_mm;
  return floor;
}

StatusOr<GroundPlane> ToePlaneFromCameraPose(double camera_height_mm, double pitch_deg) {
  VNECT_ASSIGN_OR_RETURN(const GroundPlane floor,
                         GroundFromCameraPose(camera_height_mm, pitch_deg));
  return ToePlaneFromFloor(floor);
}

StatusOr<GroundPlane> ToePlaneFromFloor(const GroundPlane& floor) {
  // The camera centre is the origin: its height above the floor is the offset.
  if (!(floor.offset_mm > kToeJointHeightMm)) {
    return InvalidArgumentError("camera height must be above a standing person's toes (" +
                                std::to_string(kToeJointHeightMm) + " mm), got " +
                                std::to_string(floor.offset_mm));
  }
  GroundPlane toe_plane = floor;
  toe_plane.offset_mm -= kToeJointHeightMm;
  return toe_plane;
}

CameraPoseOverFloor CameraPoseOverToePlane(const GroundPlane& toe_plane) {
  // GroundFromCameraPose's normal (0, −cos p, −sin p), turned about the camera's z by the roll.
  const Eigen::Vector3d& n = toe_plane.normal;
  CameraPoseOverFloor pose;
  pose.height_mm = toe_plane.offset_mm + kToeJointHeightMm;
  pose.pitch_deg = std::asin(std::clamp(-n.z(), -1.0, 1.0)) * 180.0 / M_PI;
  // Rolled right side down, the camera's x axis points partly down: up · x = −sin(roll).
  pose.roll_deg = std::atan2(-n.x(), -n.y()) * 180.0 / M_PI;
  return pose;
}

StatusOr<GroundPlane> MakeGroundPlane(const Eigen::Vector3d& normal, double offset_mm) {
  if (!normal.allFinite() || !(normal.norm() > 1e-9) || !std::isfinite(offset_mm)) {
    return InvalidArgumentError("a floor needs a finite, non-zero normal and a finite offset");
  }
  GroundPlane floor;
  const double norm = normal.norm();
  floor.normal = normal / norm;
  floor.offset_mm = offset_mm / norm;
  if (floor.normal.y() > 0.0) {  // Pointing down (towards the camera's +y): turn it up.
    floor.normal = -floor.normal;
    floor.offset_mm = -floor.offset_mm;
  }
  if (std::abs(floor.normal.x()) > std::cos(8.0 * M_PI / 180.0)) {
    return InvalidArgumentError("a floor normal along the camera's x axis (a camera on its side) "
                                "is not supported");
  }
  return floor;
}

}  // namespace vnect
