#pragma once

#include <array>

#include <Eigen/Core>

#include "vnect/skeleton/hand_topology.h"

namespace vnect::fitting {

// How far each finger joint turns (issue 9, item 3; docs/fitting.md, "Fingers"), in the joint's own
// axes at rest: the bone it turns (twist), the axis across the knuckles that curls the finger
// towards the palm (flexion, positive towards the palm), and the palm's normal (sideways spread).
// Ranges are the active ranges of motion of adult fingers in hand-surgery tables, rounded: the MCP
// flexes to about 90° and extends (hyper-extends) by up to 20–30°; PIP and DIP are hinges that
// flex to 100–110° / 80–90° and barely extend; only the MCP spreads (about ±20°). The thumb's
// joints turn about axes that are set obliquely against the palm's and vary between people: the
// thumb gets no flexion range, only its twist is bounded.
struct FingerJointLimits {
  bool has_flexion_range = true;  // False for the thumb: flexion is not bounded.
  double min_flexion_rad = 0.0;   // Below: bending backwards.
  double max_flexion_rad = 0.0;
  double max_spread_rad = 0.0;    // |spread| above this is penalised.
  double max_twist_rad = 0.0;     // |twist| above this is penalised.
  double relaxed_flexion_rad = 0.0;  // The relaxed hand's flexion (what an unseen hand shows).
};

// The limits of hand joint `index` (kHandJointName order); a tip has no rotation (all zero).
const FingerJointLimits& LimitsOfHandJoint(int index);

// Joint `index`'s axes at rest (unit vectors in the joint's frame, skeleton.h's rest axes) for the
// hand `side`: twist along the bone the joint turns (to its child), flexion across it (a rotation
// about it by a positive angle curls the bone towards the palm), spread along the palm's normal.
struct FingerAxes {
  Eigen::Vector3d twist, flexion, spread;
};
FingerAxes AxesOfHandJoint(HandSide side, int index);

// Whether hand joint `index` turns a bone (every joint but the five tips).
bool IsRotatedHandJoint(int index);

// The relaxed hand: each rotated joint's local rotation (the tips' identity), the fingers
// slightly curled as a hand hangs at rest; `side`'s axes.
std::array<Eigen::Matrix3d, kNumHandJoints> RelaxedHandPose(HandSide side);

// The joint's flexion, spread and twist (rad) of local rotation vector ω (θ = Exp(ω)): ω's
// components along the joint's axes. Templated for ceres::Jet.
template <typename T>
Eigen::Matrix<T, 3, 1> FlexionSpreadTwist(const FingerAxes& axes, const Eigen::Matrix<T, 3, 1>& omega) {
  return {axes.flexion.cast<T>().dot(omega), axes.spread.cast<T>().dot(omega),
          axes.twist.cast<T>().dot(omega)};
}

}  // namespace vnect::fitting
