#pragma once

#include "vnect/geometry/frame_transform.h"

namespace vnect {

// The frames of reference the output formats are written in, each as a transform from camera space
// (OpenCV: x right, y down, z forward, right-handed; mm). docs/architecture.md, "Frames of
// reference", lists every frame the project uses. A sink applies one of these to the pose of each
// frame; once the floor is known, a per-frame `x_from_world * world_from_camera` takes its place
// without changing the sink.

// BVH (and three.js, Blender): right-handed, Y up, the rest pose facing +Z; a half turn about x:
// (x, y, z) ↦ (x, −y, −z). The skeleton's rest pose (in camera axes, skeleton/skeleton.h) becomes
// the BVH rest pose by the same turn, which is also its own inverse.
FrameTransform BvhFromCamera();

// Unity's axes, which the VMC protocol uses: left-handed, x right, y up, z forward, with the camera
// at the origin looking along −z and the person (rest pose) facing it along +z. From camera space a
// point reflection, p ↦ −p: it swaps handedness, yet conjugating a rotation by it leaves the
// rotation matrix (and its quaternion) as it is. Units stay the caller's (mm; VMC scales to m).
FrameTransform UnityFromCamera();

// Unity's axes from the floor frame (geometry/floor_frame.h: Y up, X the camera's right laid flat,
// Z back towards the camera), as UnityFromCamera() is from camera space: the camera's right is
// Unity's −x, up is +y, and the camera looks along −z, so X ↦ −x, Y ↦ y, Z ↦ z. Composed with a
// frame's world_from_camera, the avatar stands upright on Unity's ground plane (y = 0).
FrameTransform UnityFromWorld();

// The floor frame of a pose (its world_from_camera) as a FrameTransform.
FrameTransform WorldFromCamera(const Eigen::Isometry3d& world_from_camera);

}  // namespace vnect
