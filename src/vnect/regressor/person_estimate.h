#pragma once

#include <vector>

#include <Eigen/Core>

#include "vnect/core/hands.h"
#include "vnect/core/observation.h"

namespace vnect {

// One landmark of the network's own set (BlazePose: its 33, heels, fingers and face included;
// VNect: its 21 joints), before the mapping onto the 21 joints drops what they do not name.
struct NetworkLandmark {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();        // Image pixels of the full frame.
  // The network's 3D position about its own origin (BlazePose: between the hips; VNect: the
  // pelvis), camera-aligned axes (x right, y down, z away from the camera), mm.
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  // The network's probabilities that the landmark is not occluded and that it lies inside the
  // image, in [0, 1]. A network without such outputs (VNect) gives its joint confidence in both.
  double visibility = 0.0;
  double presence = 0.0;
};

// One person the CNN stage found in one frame (paper §4.1: K_t and P^L_t; docs/architecture.md,
// "The data model").
struct PersonEstimate {
  // Who this is from frame to frame, as the regressor follows them: a person keeps their id while
  // tracked. The single-person regressors give their one person id 0.
  int track_id = 0;
  // The id names someone it did not name before (its previous holder is gone for good): their
  // back end starts afresh. A returning person, and every frame after the first, has false.
  bool new_person = false;
  BoundingBox box;             // The region of the frame the network looked at.
  bool from_detector = false;  // The person was (re)found by a full-image search this frame.
  std::vector<NetworkLandmark> landmarks;  // The network's full landmark set, in its order.
  // The landmarks mapped onto the 21 joints (core/joints.h): what the back end fits.
  Keypoints2D keypoints_2d{};  // Image pixels of the full frame, confidence in [0, 1].
  Joints3D joints_3d_mm{};     // Root-relative (pelvis at 0), camera-aligned axes, mm.
  Hands hands;                 // The hand path's landmarks (issue 9); empty without --hands.
};

}  // namespace vnect
