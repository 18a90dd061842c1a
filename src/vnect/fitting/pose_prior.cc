#include "vnect/fitting/pose_prior.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "vnect/geometry/rotation.h"

namespace vnect::fitting {

namespace {

constexpr double kHalfPi = 0.5 * std::numbers::pi;

// The rotations that move the legs' bones (hip: thigh, knee: shin, ankle: foot).
constexpr std::array<Joint, 6> kLegJoints = {kRightHip, kRightKnee, kRightAnkle,
                                             kLeftHip,  kLeftKnee,  kLeftAnkle};

bool IsLegJoint(int joint) {
  return std::find(kLegJoints.begin(), kLegJoints.end(), joint) != kLegJoints.end();
}

double Ramp(double value, double zero_at, double one_at) {
  return std::clamp((value - zero_at) / (one_at - zero_at), 0.0, 1.0);
}

// 0 → 0, 1 → 1 with zero slope at both ends, so a blend starts and ends without a jerk.
double SmoothStep(double s) { return s * s * (3.0 - 2.0 * s); }

}  // namespace

StatusOr<LowerBodyPose> ParseLowerBodyPose(const std::string& name) {
  if (name == "stand") return LowerBodyPose::kStand;
  if (name == "sit") return LowerBodyPose::kSit;
  if (name == "free") return LowerBodyPose::kFree;
  return InvalidArgumentError("--lower-body must be 'stand', 'sit' or 'free', not '" + name + "'");
}

const char* LowerBodyPoseName(LowerBodyPose pose) {
  switch (pose) {
    case LowerBodyPose::kStand: return "stand";
    case LowerBodyPose::kSit: return "sit";
    case LowerBodyPose::kFree: return "free";
  }
  return "?";
}

Status PosePriorOptions::Validate() const {
  if (!(unseen_confidence >= 0.0 && unseen_confidence < seen_confidence && seen_confidence <= 1.0)) {
    return InvalidArgumentError("pose prior needs 0 <= unseen_confidence < seen_confidence <= 1");
  }
  if (!(border_margin >= 0.0 && border_margin < 0.5)) {
    return InvalidArgumentError("pose prior border_margin must be in [0, 0.5)");
  }
  if (!(weight >= 0.0) || !std::isfinite(weight)) {
    return InvalidArgumentError("pose prior weight must be finite and >= 0");
  }
  if (!(hold_s >= 0.0) || !(blend_s > 0.0)) {
    return InvalidArgumentError("pose prior needs hold_s >= 0 and blend_s > 0");
  }
  return OkStatus();
}

std::array<double, kNumJoints> JointObservedness(const Observation& observation,
                                                 const PosePriorOptions& options) {
  std::array<double, kNumJoints> observed;
  const double width = observation.image_size.x(), height = observation.image_size.y();
  const double margin_px = options.border_margin * height;
  for (int j = 0; j < kNumJoints; ++j) {
    const Keypoint2D& k = observation.keypoints_2d[j];
    double seen = Ramp(k.confidence, options.unseen_confidence, options.seen_confidence);
    if (width > 0 && height > 0) {
      const double inside_px =
          std::min({k.px.x(), k.px.y(), width - k.px.x(), height - k.px.y()});
      seen *= margin_px > 0.0 ? Ramp(inside_px, 0.0, margin_px) : (inside_px > 0.0 ? 1.0 : 0.0);
    }
    observed[j] = seen;
  }
  return observed;
}

JointRotations NeutralPose(LowerBodyPose lower_body) {
  JointRotations pose = IdentityRotations();
  // Rest axes (skeleton.h): x right, y down, z forward; the person faces −z, her right is −x.
  // Arms down: the right upper arm turns from −x to +y, the left from +x to +y (about z).
  pose[kRightShoulder] = ExpSO3(Eigen::Vector3d(0.0, 0.0, -kHalfPi));
  pose[kLeftShoulder] = ExpSO3(Eigen::Vector3d(0.0, 0.0, kHalfPi));
  if (lower_body == LowerBodyPose::kSit) {
    // Thighs from down (+y) to her front (−z), shins back to down: −90° and +90° about x.
    for (Joint hip : {kRightHip, kLeftHip}) pose[hip] = ExpSO3(Eigen::Vector3d(-kHalfPi, 0.0, 0.0));
    for (Joint knee : {kRightKnee, kLeftKnee}) pose[knee] = ExpSO3(Eigen::Vector3d(kHalfPi, 0.0, 0.0));
  }
  return pose;
}

PosePrior::PosePrior(const PosePriorOptions& options)
    : options_(options), neutral_(NeutralPose(options.lower_body)) {
  Reset();
}

void PosePrior::Reset() {
  last_observed_ = neutral_;
  unobserved_s_.fill(std::numeric_limits<double>::infinity());
  has_previous_ = false;
}

const PartialView& PosePrior::Observe(const Observation& observation) {
  const double dt_s =
      has_previous_ ? 1e-6 * static_cast<double>(observation.timestamp_us - previous_timestamp_us_)
                    : 0.0;
  has_previous_ = true;
  previous_timestamp_us_ = observation.timestamp_us;
  view_.observed = JointObservedness(observation, options_);
  const bool free_legs = options_.lower_body == LowerBodyPose::kFree;
  for (int j = 0; j < kNumJoints; ++j) {
    const bool leg = IsLegJoint(j) || j == kRightToe || j == kLeftToe;
    view_.data_scale[j] = free_legs && leg ? 1.0 : view_.observed[j];
  }
  // A rotation moves every joint below it, so any of them that is seen observes it (a raised
  // hand in view holds the arm above it, also where the elbow is outside the image).
  const SkeletonTopology& body = *SkeletonTopology::Body();
  for (auto it = kJointsParentFirst.rbegin(); it != kJointsParentFirst.rend(); ++it) {
    const Joint j = *it;
    double observed = 0.0;
    for (const int c : body.children(j)) {
      observed = std::max({observed, view_.observed[c], rotation_observed_[c]});
    }
    rotation_observed_[j] = observed;
    unobserved_s_[j] = observed >= 0.5 ? 0.0 : unobserved_s_[j] + dt_s;
  }
  return view_;
}

PosePriorTarget PosePrior::Target() const {
  PosePriorTarget target(kNumJoints);
  target.rotations = last_observed_;
  const SkeletonTopology& body = *SkeletonTopology::Body();
  for (int j = 0; j < kNumJoints; ++j) {
    // No prior on the root (its rotation is the body's orientation in the camera, which has no
    // neutral value) and on leaves (no rotation); kFree leaves the legs to the network.
    if (j == kRootJoint || body.children(j).empty()) continue;
    if (options_.lower_body == LowerBodyPose::kFree && IsLegJoint(j)) continue;
    const double s = SmoothStep(Ramp(unobserved_s_[j], options_.hold_s,
                                     options_.hold_s + options_.blend_s));
    const Eigen::Matrix3d& last = last_observed_[j];
    target.rotations[j] = last * ExpSO3(s * LogSO3(last.transpose() * neutral_[j]));
    target.weight[j] = options_.weight * (1.0 - rotation_observed_[j]);
  }
  return target;
}

void PosePrior::Remember(const JointRotations& fitted) {
  for (int j = 0; j < kNumJoints; ++j) {
    if (rotation_observed_[j] >= 0.5) last_observed_[j] = fitted[j];
  }
}

PosePriorCost::PosePriorCost(const PoseModel* model)
    : PoseCostFunction(3 * model->num_rotated_joints(), model->num_params()),
      model_(model),
      omega_target_(model->num_rotated_joints(), Eigen::Vector3d::Zero()),
      scale_(model->num_rotated_joints(), 0.0) {}

void PosePriorCost::SetTarget(const PosePriorTarget& target) {
  const JointRotations& reference = model_->reference();
  for (int i = 0; i < model_->num_rotated_joints(); ++i) {
    const int j = model_->RotatedJoint(i);
    scale_[i] = std::sqrt(target.weight[j]);
    omega_target_[i] = LogSO3(reference[j].transpose() * target.rotations[j]);
  }
}

bool PosePriorCost::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const double* x = parameters[0];
  const int rotated = static_cast<int>(scale_.size());
  for (int i = 0; i < rotated; ++i) {
    Eigen::Map<Eigen::Vector3d>(residuals + 3 * i) =
        scale_[i] * (Eigen::Map<const Eigen::Vector3d>(x + 3 + 3 * i) - omega_target_[i]);
  }
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    JacobianMap jac = Jacobian(jacobians[0]);
    jac.setZero();
    for (int i = 0; i < rotated; ++i) {
      jac.block<3, 3>(3 * i, 3 + 3 * i).diagonal().setConstant(scale_[i]);
    }
  }
  return true;
}

}  // namespace vnect::fitting
