#pragma once

#include <optional>
#include <string>

#include "vnect/core/ground.h"
#include "vnect/core/status.h"

namespace vnect {

// The known floor of a camera calibration file (the one --camera reads, geometry/camera.h), from
// an optional `floor` node in either of two forms:
//
//   floor:                        # the real floor in camera space (OpenCV axes, mm):
//     normal: [0.0, -0.97, -0.26] #   normal · p + offset_mm = 0; any length, either direction
//     offset_mm: 1450.0           #   (turned to point up, the offset with it)
//   floor:
//     camera_height_mm: 1500      # the camera above the floor, pitched down (degrees), not rolled
//     camera_pitch_deg: 15
//
// Unset without a `floor` node. A floor that is not a plane (a zero or non-finite normal, a
// non-finite offset), a camera below the floor or on its side, an impossible height or pitch, a
// missing or non-numeric field, or both forms at once: an error naming the file and the field.
// The plane returned is the real floor; the fit stands on the toe-joint plane above it
// (geometry/floor_frame.h, ToePlaneFromFloor).
StatusOr<std::optional<GroundPlane>> ReadCameraFileFloor(const std::string& path);

// The toe-joint plane a run is given, if any: from the camera's height and pitch
// (--camera-height-mm/--camera-pitch-deg, both or neither) or from the floor of the camera file
// `camera_path` (empty: none), not both; unset when neither gives one. Errors name the source.
StatusOr<std::optional<GroundPlane>> GivenToePlane(const std::string& camera_path,
                                                   std::optional<double> camera_height_mm,
                                                   std::optional<double> camera_pitch_deg);

}  // namespace vnect
