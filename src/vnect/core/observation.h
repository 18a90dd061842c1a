#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "vnect/core/hands.h"
#include "vnect/core/joints.h"

namespace vnect {

// A 2D keypoint in OpenCV image coordinates (pixel (i, j) has its centre at (i + 0.5, j + 0.5)).
struct Keypoint2D {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double confidence = 0.0;  // In [0, 1]; 0 means the joint is missing.
};

using Keypoints2D = std::array<Keypoint2D, kNumJoints>;
// Per-joint 3D positions in millimetres; which frame they are in is said by the field name.
using Joints3D = std::array<Eigen::Vector3d, kNumJoints>;

// What the CNN stage (or any per-frame estimator) gives for one frame: K_t and P^L_t of the paper.
struct Observation {
  int64_t frame = 0;
  int64_t timestamp_us = 0;
  Eigen::Vector2i image_size = Eigen::Vector2i::Zero();  // Width, height in pixels.
  Keypoints2D keypoints_2d{};
  // Root-relative, pelvis at 0, axes aligned with the camera (x right, y down, z forward), mm.
  Joints3D joints_3d_mm{};
  Hands hands;  // The person's hand landmarks when the hand path ran (issue 9); else empty.
};

// An axis-aligned box in image pixels.
struct BoundingBox {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

enum class TrackingState {
  kUntracked,     // Nobody in view: no skeleton is output.
  kDetected,      // (Re-)initialised from a full-image detection this frame.
  kTracked,       // Followed from the previous frame's keypoints.
};

}  // namespace vnect
