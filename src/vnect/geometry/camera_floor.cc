#include "vnect/geometry/camera_floor.h"

#include <cmath>
#include <exception>

#include <Eigen/Core>

#include "vnect/geometry/camera_file.h"
#include "vnect/geometry/floor_frame.h"

namespace vnect {
namespace {

// A number field of the floor node (a YAML .nan reads as a number, and is caught by the plane's
// checks), or fails naming the file and the field.
StatusOr<double> ReadNumber(const cv::FileNode& floor, const std::string& field,
                            const std::string& path) {
  const cv::FileNode node = floor[field];
  if (node.empty()) return InvalidArgumentError(path + ": field 'floor." + field + "' is missing");
  if (!node.isInt() && !node.isReal()) {
    return InvalidArgumentError(path + ": field 'floor." + field + "' must be a number");
  }
  return static_cast<double>(node);
}

StatusOr<Eigen::Vector3d> ReadNormal(const cv::FileNode& floor, const std::string& path) {
  const cv::FileNode node = floor["normal"];
  if (!node.isSeq() || node.size() != 3) {
    return InvalidArgumentError(path + ": field 'floor.normal' must be a list of 3 numbers");
  }
  Eigen::Vector3d normal;
  for (int i = 0; i < 3; ++i) {
    if (!node[i].isInt() && !node[i].isReal()) {
      return InvalidArgumentError(path + ": field 'floor.normal' must be a list of 3 numbers");
    }
    normal[i] = static_cast<double>(node[i]);
  }
  return normal;
}

StatusOr<GroundPlane> ReadFloorNode(const cv::FileNode& floor, const std::string& path) {
  if (!floor.isMap()) {
    return InvalidArgumentError(path + ": field 'floor' must be a map (normal and offset_mm, or "
                                "camera_height_mm and camera_pitch_deg)");
  }
  const bool plane = !floor["normal"].empty() || !floor["offset_mm"].empty();
  const bool pose = !floor["camera_height_mm"].empty() || !floor["camera_pitch_deg"].empty();
  if (plane == pose) {
    return InvalidArgumentError(path + ": field 'floor' needs either normal and offset_mm, or "
                                "camera_height_mm and camera_pitch_deg");
  }
  StatusOr<GroundPlane> floor_plane = [&]() -> StatusOr<GroundPlane> {
    if (pose) {
      VNECT_ASSIGN_OR_RETURN(const double height, ReadNumber(floor, "camera_height_mm", path));
      VNECT_ASSIGN_OR_RETURN(const double pitch, ReadNumber(floor, "camera_pitch_deg", path));
      return GroundFromCameraPose(height, pitch);
    }
    VNECT_ASSIGN_OR_RETURN(const Eigen::Vector3d normal, ReadNormal(floor, path));
    VNECT_ASSIGN_OR_RETURN(const double offset_mm, ReadNumber(floor, "offset_mm", path));
    return MakeGroundPlane(normal, offset_mm);
  }();
  if (!floor_plane.ok()) return floor_plane.status().WithContext(path + ": field 'floor'");
  // The toe-joint plane must exist too: the camera above the floor, and above the toes.
  const StatusOr<GroundPlane> toe_plane = ToePlaneFromFloor(*floor_plane);
  if (!toe_plane.ok()) return toe_plane.status().WithContext(path + ": field 'floor'");
  return *floor_plane;
}

}  // namespace

StatusOr<std::optional<GroundPlane>> ReadCameraFileFloor(const std::string& path) {
  cv::FileStorage fs;
  VNECT_RETURN_IF_ERROR(OpenCameraFile(path, &fs));
  // cv::FileNode throws on access of the wrong kind (geometry/camera.cc says more).
  try {
    const cv::FileNode floor = fs["floor"];
    if (floor.empty()) return std::optional<GroundPlane>();
    VNECT_ASSIGN_OR_RETURN(const GroundPlane plane, ReadFloorNode(floor, path));
    return std::optional<GroundPlane>(plane);
  } catch (const std::exception& e) {
    return DataLossError("camera file '" + path + "' is malformed: " + e.what());
  }
}

StatusOr<std::optional<GroundPlane>> GivenToePlane(const std::string& camera_path,
                                                   std::optional<double> camera_height_mm,
                                                   std::optional<double> camera_pitch_deg) {
  if (camera_height_mm.has_value() != camera_pitch_deg.has_value()) {
    return InvalidArgumentError("--camera-height-mm and --camera-pitch-deg go together");
  }
  std::optional<GroundPlane> file_floor;
  if (!camera_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(file_floor, ReadCameraFileFloor(camera_path));
  }
  if (camera_height_mm.has_value()) {
    if (file_floor.has_value()) {
      return InvalidArgumentError(
          "--camera-height-mm/--camera-pitch-deg and the floor of --camera '" + camera_path +
          "' both give the floor; give one");
    }
    StatusOr<GroundPlane> toe_plane = ToePlaneFromCameraPose(*camera_height_mm, *camera_pitch_deg);
    if (!toe_plane.ok()) {
      return toe_plane.status().WithContext("--camera-height-mm/--camera-pitch-deg");
    }
    return std::optional<GroundPlane>(*toe_plane);
  }
  if (!file_floor.has_value()) return std::optional<GroundPlane>();
  VNECT_ASSIGN_OR_RETURN(const GroundPlane toe_plane, ToePlaneFromFloor(*file_floor));
  return std::optional<GroundPlane>(toe_plane);
}

}  // namespace vnect
