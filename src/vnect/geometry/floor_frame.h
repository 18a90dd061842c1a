#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vnect/core/ground.h"
#include "vnect/core/status.h"

namespace vnect {

// The floor frame ("world", docs/architecture.md): Y up along the floor's normal, the origin on the
// floor under a chosen point (the first tracked pelvis), X along the camera's x axis (its right)
// laid flat on the floor, Z = X × Y (right-handed, pointing from the scene back towards the camera,
// so the camera looks roughly along −Z as in OpenGL, three.js, Blender's BVH import and glTF). mm.
//
// `origin_in_cam` is any point above the floor; the origin is its foot on the plane. CHECKs that
// the normal is a unit vector not parallel to the camera's x axis.
Eigen::Isometry3d FloorFromCamera(const GroundPlane& floor, const Eigen::Vector3d& origin_in_cam);

// How far a standing person's toe joints (the balls of the feet, where skeletons put them) are
// above the real floor, mm: the toe-joint plane of core/ground.h is the real floor raised by it.
inline constexpr double kToeJointHeightMm = 25.0;

// The toe-joint plane (core/ground.h) over a camera `camera_height_mm` above the real floor (> 0,
// < 100 m, and above the toe joints), pitched down by `pitch_deg` (in (−90, 90)), not rolled.
StatusOr<GroundPlane> ToePlaneFromCameraPose(double camera_height_mm, double pitch_deg);

// The toe-joint plane (core/ground.h) over a real `floor` (camera space): the floor raised by
// kToeJointHeightMm. Fails when the camera (the origin) is not above a standing person's toes.
StatusOr<GroundPlane> ToePlaneFromFloor(const GroundPlane& floor);

// The floor seen by a camera `camera_height_mm` above it (> 0, < 100 m), pitched down by
// `pitch_deg` (in (−90, 90); positive: looking down) and not rolled, in camera space. The plane is
// where the floor is: callers that want the toe-joint plane (core/ground.h) raise it.
StatusOr<GroundPlane> GroundFromCameraPose(double camera_height_mm, double pitch_deg);

// Where a camera stands over a toe-joint plane (core/ground.h), the inverse of
// ToePlaneFromCameraPose: its centre's height above the real floor (the plane lowered by
// kToeJointHeightMm), mm; its downward pitch and its roll (positive: the image's right side down),
// degrees. What a run's summary reports of an estimated floor, in the form
// --camera-height-mm/--camera-pitch-deg take.
struct CameraPoseOverFloor {
  double height_mm = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};
CameraPoseOverFloor CameraPoseOverToePlane(const GroundPlane& toe_plane);

// A plane from any normal and offset (normalised; the normal turned to point up, i.e. towards the
// camera's −y half-space, with the offset negated with it). Fails for a non-finite or near-zero
// normal or a non-finite offset: such a "floor" is not a plane; and for a normal within 8° of the
// camera's x axis (a camera rolled onto its side), which leaves the floor frame's X undefined.
StatusOr<GroundPlane> MakeGroundPlane(const Eigen::Vector3d& normal, double offset_mm);

}  // namespace vnect
