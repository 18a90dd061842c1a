#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <vector>

#include <Eigen/Core>

#include "vnect/core/joints.h"
#include "vnect/core/observation.h"
#include "vnect/core/status.h"
#include "vnect/fitting/pose_cost_function.h"
#include "vnect/fitting/pose_model.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect::fitting {

// Partial views (issue 14; docs/fitting.md, "Partial views"): a joint the network does not see
// (low confidence, or outside the image) is not fitted to the network's guess; a prior on the
// joint rotations holds it instead, at the last pose in which it was seen for a short occlusion,
// then at a neutral pose.

// The neutral pose of the legs when they are not seen (`--lower-body`).
enum class LowerBodyPose {
  kStand,  // Legs straight below the hips, feet forward: the skeleton's rest pose.
  kSit,    // On a chair: thighs forward and level, shins vertical, feet forward.
  kFree,   // No prior on the legs: they are fitted to the network's guess at its confidence.
};

// "stand" | "sit" | "free"; anything else is kInvalidArgument.
StatusOr<LowerBodyPose> ParseLowerBodyPose(const std::string& name);
const char* LowerBodyPoseName(LowerBodyPose pose);

struct PosePriorOptions {
  // The legs' neutral pose.
  LowerBodyPose lower_body = LowerBodyPose::kStand;
  // A keypoint's confidence maps linearly onto how much the joint counts as seen: 0 at or below
  // unseen_confidence, 1 at or above seen_confidence. MediaPipe draws a BlazePose landmark as
  // visible from visibility 0.5. 0 <= unseen_confidence < seen_confidence <= 1.
  double unseen_confidence = 0.2;
  double seen_confidence = 0.5;
  // A keypoint less than this far inside the image border (a fraction of the image height) counts
  // as seen only in proportion, and not at all on or beyond the border: networks guess where the
  // joints outside the image are. [0, 0.5).
  double border_margin = 0.03;
  // The prior's weight on a joint rotation that nothing observes, mm² per rad²; it falls linearly
  // to 0 as the rotation becomes observed. >= 0. At this weight a 0.1 rad turn of a 400 mm shin
  // costs as much as a 30 mm error of its end joint in E_IK.
  double weight = 1e5;
  // How long a rotation that stops being observed is held at its last observed value, s; then it
  // turns to the neutral pose over `blend_s`. >= 0, > 0.
  double hold_s = 0.5;
  double blend_s = 1.0;

  Status Validate() const;
};

// Per joint, how much this observation sees it, in [0, 1] (the confidence and border ramps of
// `options`, multiplied).
std::array<double, kNumJoints> JointObservedness(const Observation& observation,
                                                 const PosePriorOptions& options);

// The neutral pose: local rotations of every joint (index = joint id). The rest pose (T-pose,
// standing), with the arms hanging down and the legs of `lower_body` (kFree: standing).
JointRotations NeutralPose(LowerBodyPose lower_body);

// What the fit pulls the rotations of unobserved joints to, one entry per joint of the skeleton's
// topology.
struct PosePriorTarget {
  // No prior (weight 0) for `num_joints` joints.
  explicit PosePriorTarget(int num_joints = kNumJoints)
      : rotations(IdentityRotations(num_joints)), weight(num_joints, 0.0) {}

  JointRotations rotations;   // θ*: local rotations, index = joint id.
  std::vector<double> weight;  // mm²/rad² per joint id; 0: no prior.
};

// This frame's partial view, from PosePrior::Observe().
struct PartialView {
  // How much each joint is observed, in [0, 1] (SkeletonPose::joint_confidence).
  std::array<double, kNumJoints> observed{};
  // What each joint's data terms (E_IK, E_proj) are weighted by, on top of its confidence: its
  // observedness; 1 for the legs with LowerBodyPose::kFree.
  std::array<double, kNumJoints> data_scale{};
};

// The prior's state over a stream: per rotated joint, the rotation last fitted while it was
// observed and how long it has not been since. It sees the body network's observation, so its
// target is the body's 21 joints. Thread-compatible.
class PosePrior {
 public:
  explicit PosePrior(const PosePriorOptions& options);

  // This frame's view of the joints; advances the occlusion clocks to observation.timestamp_us.
  const PartialView& Observe(const Observation& observation);
  // The target for this frame's fit: last observed rotations, turned towards the neutral pose
  // after `hold_s`, weighted by how unobserved each rotation is.
  PosePriorTarget Target() const;
  // After the fit: its rotations become the last observed ones of the observed joints.
  void Remember(const JointRotations& fitted);
  // Forgets the stream: rotations not yet observed again are at the neutral pose.
  void Reset();

 private:
  PosePriorOptions options_;
  JointRotations neutral_;
  PartialView view_;
  // Per joint id: how much its rotation is observed this frame (the most observed joint below).
  std::array<double, kNumJoints> rotation_observed_{};
  JointRotations last_observed_;
  std::array<double, kNumJoints> unobserved_s_{};  // Time since last observed; large: never.
  bool has_previous_ = false;
  int64_t previous_timestamp_us_ = 0;
};

// E_prior = Σ_j w_j ‖ω_j − ω*_j‖² (mm²): each rotated joint's parameter ω_j (θ_j = θ_ref,j Exp(ω_j),
// pose_model.h) against the ω* that reaches the target rotation, ω*_j = Log(θ_ref,jᵀ θ*_j). The
// distance is measured in the tangent space at the reference, exact where the target is reached;
// the reference is the previous frame's solution, so it is close to the target once held.
class PosePriorCost final : public PoseCostFunction {
 public:
  // No prior until SetTarget().
  explicit PosePriorCost(const PoseModel* model);
  // Sets the target (one entry per joint of the model) for the next solves, measured from the
  // model's reference θ_ref.
  void SetTarget(const PosePriorTarget& target);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const PoseModel* model_;
  std::vector<Eigen::Vector3d> omega_target_;  // Per rotated joint.
  std::vector<double> scale_;                  // sqrt(w_j), per rotated joint.
};

}  // namespace vnect::fitting
