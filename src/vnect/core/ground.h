#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "vnect/core/joints.h"

namespace vnect {

// The floor as a plane in camera space (OpenCV axes, mm): the points p with normal·p + offset_mm = 0.
// `normal` is a unit vector pointing up, away from the floor towards the person (for a level
// camera roughly (0, −1, 0)). The floor is the plane that planted toe joints stand on: a skeleton
// has no soles, so this is where its lowest points rest, and where a BVH's grid should be.
struct GroundPlane {
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitY();
  double offset_mm = 0.0;

  // Height of `point_in_cam` above the floor, mm (negative: below it).
  double HeightMm(const Eigen::Vector3d& point_in_cam) const { return normal.dot(point_in_cam) + offset_mm; }
};

// Where a frame's floor comes from.
enum class GroundState {
  kEstimating,  // Not known yet: collecting planted feet. A provisional plane may be given.
  kEstimated,   // Fitted to planted feet; refined as more evidence comes.
  kGiven,       // From the user (camera height and pitch, or the camera YAML).
};

std::string_view GroundStateName(GroundState state);
std::optional<GroundState> GroundStateFromName(std::string_view name);

// A frame's ground: the state and, unless nothing is known yet, the plane.
struct GroundEstimate {
  GroundState state = GroundState::kEstimating;
  std::optional<GroundPlane> plane;
};

// The foot points whose contact with the floor is tracked, in the pose line's "contacts" order.
inline constexpr int kNumFootPoints = 4;
inline constexpr std::array<Joint, kNumFootPoints> kFootJoints = {kRightAnkle, kRightToe,
                                                                  kLeftAnkle, kLeftToe};
// The toes' indices in kFootJoints (the points that define the floor, GroundPlane).
inline constexpr std::array<int, 2> kToeFootPoints = {1, 3};
// Per foot point of kFootJoints: planted on the floor in this frame.
using FootContacts = std::array<bool, kNumFootPoints>;

}  // namespace vnect
