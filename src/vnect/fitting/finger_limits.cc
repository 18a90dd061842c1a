#include "vnect/fitting/finger_limits.h"

#include <numbers>
#include <string>

#include <glog/logging.h>

#include "vnect/geometry/rotation.h"

namespace vnect::fitting {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The thumb's three joints: twist only. A relaxed thumb stays at rest.
constexpr FingerJointLimits kThumb{.has_flexion_range = false, .max_twist_rad = 20 * kDeg};
constexpr FingerJointLimits kMcp{.min_flexion_rad = -25 * kDeg, .max_flexion_rad = 95 * kDeg,
                                 .max_spread_rad = 20 * kDeg, .max_twist_rad = 10 * kDeg,
                                 .relaxed_flexion_rad = 20 * kDeg};
constexpr FingerJointLimits kPip{.min_flexion_rad = -5 * kDeg, .max_flexion_rad = 110 * kDeg,
                                 .max_spread_rad = 5 * kDeg, .max_twist_rad = 5 * kDeg,
                                 .relaxed_flexion_rad = 30 * kDeg};
constexpr FingerJointLimits kDip{.min_flexion_rad = -10 * kDeg, .max_flexion_rad = 90 * kDeg,
                                 .max_spread_rad = 5 * kDeg, .max_twist_rad = 5 * kDeg,
                                 .relaxed_flexion_rad = 15 * kDeg};
constexpr FingerJointLimits kTip{};

// The child of each rotated hand joint is the next index (kHandJointParent's chains).
int ChildOf(int index) { return index + 1; }

}  // namespace

bool IsRotatedHandJoint(int index) { return index % 4 != 3; }

const FingerJointLimits& LimitsOfHandJoint(int index) {
  CHECK(index >= 0 && index < kNumHandJoints) << index;
  if (!IsRotatedHandJoint(index)) return kTip;
  if (index < 4) return kThumb;
  switch (index % 4) {
    case 0: return kMcp;
    case 1: return kPip;
    default: return kDip;
  }
}

FingerAxes AxesOfHandJoint(HandSide side, int index) {
  CHECK(IsRotatedHandJoint(index)) << index;
  const std::string prefix = side == HandSide::kRight ? "r_" : "l_";
  const std::optional<Eigen::Vector3d> bone =
      DefaultHandJointOffset(prefix + std::string(kHandJointName[ChildOf(index)]));
  CHECK(bone.has_value());
  // At rest both palms face down (+y, skeleton.h's rest pose); the flexion axis b × n turns the
  // bone b towards the palm's side for either hand.
  const Eigen::Vector3d palm_normal(0.0, 1.0, 0.0);
  FingerAxes axes;
  axes.twist = bone->normalized();
  axes.flexion = axes.twist.cross(palm_normal).normalized();
  axes.spread = axes.flexion.cross(axes.twist);
  return axes;
}

std::array<Eigen::Matrix3d, kNumHandJoints> RelaxedHandPose(HandSide side) {
  std::array<Eigen::Matrix3d, kNumHandJoints> pose;
  for (int i = 0; i < kNumHandJoints; ++i) {
    pose[i] = Eigen::Matrix3d::Identity();
    if (!IsRotatedHandJoint(i)) continue;
    pose[i] = ExpSO3(LimitsOfHandJoint(i).relaxed_flexion_rad * AxesOfHandJoint(side, i).flexion);
  }
  return pose;
}

}  // namespace vnect::fitting
