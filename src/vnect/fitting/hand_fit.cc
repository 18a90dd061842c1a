#include "vnect/fitting/hand_fit.h"

#include <cmath>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>
#include <ceres/rotation.h>
#include <ceres/solver.h>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "vnect/core/joints.h"
#include "vnect/fitting/finger_limits.h"
#include "vnect/geometry/rotation.h"

namespace vnect::fitting {

Status HandFitWeights::Validate() const {
  if (!(direction_weight > 0.0) || !std::isfinite(direction_weight)) {
    return InvalidArgumentError("hand fit direction_weight must be finite and > 0");
  }
  for (double w : {projection_weight, limit_weight, rest_weight, temporal_weight}) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      return InvalidArgumentError("hand fit weights must be finite and >= 0");
    }
  }
  if (!(restart_bone_error_mm > 0.0)) {
    return InvalidArgumentError("hand fit restart_bone_error_mm must be > 0");
  }
  if (max_iterations <= 0 || initial_iterations <= 0) {
    return InvalidArgumentError("hand fit iterations must be > 0");
  }
  return OkStatus();
}

namespace {

constexpr int kNumRotatedHandJoints = 15;  // The 20 hand joints less the five tips.
constexpr int kNumParams = 3 + 3 * kNumRotatedHandJoints;
// The four finger MCPs among the 21 landmarks: their mean is the body's hand joint.
constexpr int kMcpLandmarks[] = {5, 9, 13, 17};

// The parameter slot of rotated hand joint `index` (the tips are every fourth).
int ParamOf(int index) { return 3 + 3 * (index - index / 4); }

std::string Prefix(HandSide side) { return side == HandSide::kRight ? "r_" : "l_"; }

// The residual blocks, in order.
constexpr int kDirectionResiduals = 3 * (1 + kNumHandJoints);    // Wrist → hand, every hand bone.
constexpr int kProjectionResiduals = 2 * kNumHandJoints;
constexpr int kLimitResiduals = 3 * kNumRotatedHandJoints;
constexpr int kRestResiduals = 3 * kNumRotatedHandJoints;
constexpr int kTemporalResiduals = kNumParams;
constexpr int kNumResiduals = kDirectionResiduals + kProjectionResiduals + kLimitResiduals +
                              kRestResiduals + kTemporalResiduals;

template <typename T>
Eigen::Matrix<T, 3, 3> RotationOf(const T* omega) {
  Eigen::Matrix<T, 3, 3> r;
  ceres::AngleAxisToRotationMatrix(omega, r.data());  // Column-major, as Eigen's default.
  return r;
}

template <typename T>
T Beyond(const T& value, double low, double high) {
  if (value < T(low)) return T(low) - value;
  if (value > T(high)) return value - T(high);
  return T(0.0);
}

// The whole hand energy as one functor: every term reads the same forward kinematics, which is
// most of the cost; the terms are the blocks of residuals listed in hand_fit.h, in that order.
class HandCost {
 public:
  HandCost(HandSide side, const HandBones& bones, const HandAnchor& anchor,
           const HandLandmarks& landmarks, const PinholeCamera& camera,
           const HandFitWeights& weights, const HandPose& start, bool temporal)
      : bones_(bones), anchor_(anchor), camera_(camera), start_wrist_(start.wrist) {
    const HandPositions target = HandJointsFromLandmarks(landmarks.world_mm);
    hand_direction_ = target.hand.normalized();
    for (int i = 0; i < kNumHandJoints; ++i) {
      const int parent = kHandJointParent[i];
      const Eigen::Vector3d from = parent < 0 ? target.hand : target.joints[parent];
      direction_[i] = (target.joints[i] - from).normalized();
      image_offset_[i] = landmarks.image_px[i + 1] - landmarks.image_px[0];
      if (!IsRotatedHandJoint(i)) continue;
      axes_[i] = AxesOfHandJoint(side, i);
      relaxed_[i] = LimitsOfHandJoint(i).relaxed_flexion_rad * axes_[i].flexion;
      start_omega_[i] = LogSO3(start.fingers[i]);
    }
    direction_scale_ = std::sqrt(weights.direction_weight);
    projection_scale_ = std::sqrt(weights.projection_weight);
    limit_scale_ = std::sqrt(weights.limit_weight);
    rest_scale_ = std::sqrt(weights.rest_weight);
    temporal_scale_ = temporal ? std::sqrt(weights.temporal_weight) : 0.0;
  }

  // x: the wrist's δ (θ_wrist = θ_start Exp(δ)), then each rotated hand joint's rotation vector.
  template <typename T>
  bool operator()(const T* x, T* r) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    using Mat3 = Eigen::Matrix<T, 3, 3>;
    const Mat3 wrist_global =
        (anchor_.forearm_rotation * start_wrist_).cast<T>() * RotationOf<T>(x);
    const Vec3 wrist = anchor_.wrist_in_cam.cast<T>();
    const Vec3 hand = wrist + wrist_global * bones_.hand_offset.cast<T>();
    std::array<Vec3, kNumHandJoints> p;
    std::array<Mat3, kNumHandJoints> global;
    for (int i = 0; i < kNumHandJoints; ++i) {
      const int parent = kHandJointParent[i];
      const Vec3& from = parent < 0 ? hand : p[parent];
      const Mat3& parent_global = parent < 0 ? wrist_global : global[parent];
      p[i] = from + parent_global * bones_.offsets[i].cast<T>();
      if (IsRotatedHandJoint(i)) global[i] = parent_global * RotationOf<T>(x + ParamOf(i));
    }

    T* out = r;
    const auto put = [&out](const auto& v) {
      for (int k = 0; k < v.size(); ++k) *out++ = v[k];
    };
    put(direction_scale_ * ((hand - wrist) - bones_.hand_offset.norm() * hand_direction_.cast<T>()));
    for (int i = 0; i < kNumHandJoints; ++i) {
      const int parent = kHandJointParent[i];
      const Vec3& from = parent < 0 ? hand : p[parent];
      put(direction_scale_ * ((p[i] - from) - bones_.offsets[i].norm() * direction_[i].cast<T>()));
    }
    if (wrist.z() < T(1.0)) return false;
    const Eigen::Matrix<T, 2, 1> wrist_px = camera_.Project<T>(wrist);
    for (int i = 0; i < kNumHandJoints; ++i) {
      if (p[i].z() < T(1.0)) return false;
      put(projection_scale_ * ((camera_.Project<T>(p[i]) - wrist_px) - image_offset_[i].cast<T>()));
    }
    for (int i = 0; i < kNumHandJoints; ++i) {
      if (!IsRotatedHandJoint(i)) continue;
      const FingerJointLimits& limits = LimitsOfHandJoint(i);
      const Vec3 fst = FlexionSpreadTwist<T>(axes_[i], Eigen::Map<const Vec3>(x + ParamOf(i)));
      *out++ = limits.has_flexion_range
                   ? limit_scale_ * Beyond(fst[0], limits.min_flexion_rad, limits.max_flexion_rad)
                   : T(0.0);
      *out++ = limits.has_flexion_range
                   ? limit_scale_ * Beyond(fst[1], -limits.max_spread_rad, limits.max_spread_rad)
                   : T(0.0);
      *out++ = limit_scale_ * Beyond(fst[2], -limits.max_twist_rad, limits.max_twist_rad);
    }
    for (int i = 0; i < kNumHandJoints; ++i) {
      if (!IsRotatedHandJoint(i)) continue;
      put(rest_scale_ * (Eigen::Map<const Vec3>(x + ParamOf(i)) - relaxed_[i].cast<T>()));
    }
    put(temporal_scale_ * Eigen::Map<const Vec3>(x));
    for (int i = 0; i < kNumHandJoints; ++i) {
      if (!IsRotatedHandJoint(i)) continue;
      put(temporal_scale_ * (Eigen::Map<const Vec3>(x + ParamOf(i)) - start_omega_[i].cast<T>()));
    }
    return true;
  }

 private:
  HandBones bones_;
  HandAnchor anchor_;
  const PinholeCamera& camera_;
  Eigen::Matrix3d start_wrist_;
  Eigen::Vector3d hand_direction_;
  std::array<Eigen::Vector3d, kNumHandJoints> direction_{};
  std::array<Eigen::Vector2d, kNumHandJoints> image_offset_{};
  std::array<FingerAxes, kNumHandJoints> axes_{};
  std::array<Eigen::Vector3d, kNumHandJoints> relaxed_{}, start_omega_{};
  double direction_scale_ = 0, projection_scale_ = 0, limit_scale_ = 0, rest_scale_ = 0,
         temporal_scale_ = 0;
};

double SumOfSquares(const double* r, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += r[i] * r[i];
  return sum;
}

}  // namespace

HandBones HandBones::FromSkeleton(const Skeleton& skeleton, HandSide side) {
  const SkeletonTopology& topology = skeleton.topology();
  HandBones bones;
  bones.hand_offset = skeleton.rest_offset(side == HandSide::kRight ? kRightHand : kLeftHand);
  for (int i = 0; i < kNumHandJoints; ++i) {
    const std::optional<int> id = topology.Find(Prefix(side) + std::string(kHandJointName[i]));
    CHECK(id.has_value()) << "HandBones: the skeleton has no hands";
    bones.offsets[i] = skeleton.rest_offset(*id);
  }
  return bones;
}

HandPositions HandForwardKinematics(const HandBones& bones, const HandAnchor& anchor,
                                    const HandPose& pose) {
  HandPositions p;
  const Eigen::Matrix3d wrist_global = anchor.forearm_rotation * pose.wrist;
  p.hand = anchor.wrist_in_cam + wrist_global * bones.hand_offset;
  std::array<Eigen::Matrix3d, kNumHandJoints> global;
  for (int i = 0; i < kNumHandJoints; ++i) {
    const int parent = kHandJointParent[i];
    const Eigen::Matrix3d& parent_global = parent < 0 ? wrist_global : global[parent];
    p.joints[i] = (parent < 0 ? p.hand : p.joints[parent]) + parent_global * bones.offsets[i];
    global[i] = parent_global * pose.fingers[i];
  }
  return p;
}

HandPositions HandJointsFromLandmarks(
    const std::array<Eigen::Vector3d, kNumHandLandmarks>& world_mm) {
  HandPositions p;
  for (int k : kMcpLandmarks) p.hand += 0.25 * (world_mm[k] - world_mm[0]);
  for (int i = 0; i < kNumHandJoints; ++i) p.joints[i] = world_mm[i + 1] - world_mm[0];
  return p;
}

bool CurlsBackwards(HandSide side, const std::array<Eigen::Vector3d, kNumHandLandmarks>& w) {
  // The palm's normal towards its inner side (hand_topology.h's rest pose: +y for both palms, the
  // right hand's index MCP at −z of its little finger's, the left's mirrored in x).
  Eigen::Vector3d palm = (w[5] - w[0]).cross(w[17] - w[0]);
  if (side == HandSide::kLeft) palm = -palm;
  double curl = 0.0;
  for (int mcp : kMcpLandmarks) curl += ((w[mcp + 1] - w[mcp]) + (w[mcp + 3] - w[mcp])).dot(palm);
  return curl < 0.0;
}

std::array<Eigen::Vector3d, kNumHandLandmarks> MirroredInDepth(
    const std::array<Eigen::Vector3d, kNumHandLandmarks>& world_mm) {
  std::array<Eigen::Vector3d, kNumHandLandmarks> out = world_mm;
  for (Eigen::Vector3d& p : out) p.z() = 2.0 * world_mm[0].z() - p.z();
  return out;
}

HandPose InitialHandPose(const HandBones& bones, const HandAnchor& anchor,
                         const HandLandmarks& landmarks) {
  const HandPositions target = HandJointsFromLandmarks(landmarks.world_mm);
  // The palm at rest in the wrist's frame, and where the landmarks put it (both from the wrist).
  HandPose pose;
  for (Eigen::Matrix3d& r : pose.fingers) r.setIdentity();
  const HandPositions rest = HandForwardKinematics(bones, HandAnchor{}, pose);
  const int palm[] = {0, 4, 8, 12, 16};  // Thumb CMC and the four MCPs.
  Eigen::Matrix3d covariance = rest.hand * target.hand.transpose();
  for (int i : palm) covariance += rest.joints[i] * target.joints[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d wrist_global = svd.matrixV() * d * svd.matrixU().transpose();
  pose.wrist = anchor.forearm_rotation.transpose() * wrist_global;
  // Fingers, parents first: the smallest rotation from the rest bone to the landmarks' bone.
  std::array<Eigen::Matrix3d, kNumHandJoints> global;
  for (int i = 0; i < kNumHandJoints; ++i) {
    const int parent = kHandJointParent[i];
    const Eigen::Matrix3d& parent_global = parent < 0 ? wrist_global : global[parent];
    if (IsRotatedHandJoint(i)) {
      const Eigen::Vector3d bone = bones.offsets[i + 1];
      const Eigen::Vector3d wanted =
          parent_global.transpose() * (target.joints[i + 1] - target.joints[i]);
      // Coinciding landmarks (a degenerate hand) leave the joint at rest.
      if (wanted.norm() > 1e-6) {
        pose.fingers[i] = Eigen::Quaterniond::FromTwoVectors(bone, wanted).toRotationMatrix();
      }
    }
    global[i] = parent_global * pose.fingers[i];
  }
  return pose;
}

HandPose FitHand(HandSide side, const HandBones& bones, const HandAnchor& anchor,
                 const HandLandmarks& landmarks, const PinholeCamera& camera,
                 const HandFitWeights& weights, const HandPose& start, bool temporal,
                 int max_iterations, HandFitSummary* summary) {
  auto* cost = new HandCost(side, bones, anchor, landmarks, camera, weights, start, temporal);
  std::array<double, kNumParams> x{};
  for (int i = 0; i < kNumHandJoints; ++i) {
    if (IsRotatedHandJoint(i)) {
      Eigen::Map<Eigen::Vector3d>(x.data() + ParamOf(i)) = LogSO3(start.fingers[i]);
    }
  }
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<HandCost, kNumResiduals, kNumParams>(cost), nullptr,
      x.data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(options, &problem, &ceres_summary);

  HandPose pose;
  pose.wrist = start.wrist * ExpSO3(Eigen::Map<const Eigen::Vector3d>(x.data()));
  for (int i = 0; i < kNumHandJoints; ++i) {
    pose.fingers[i] = IsRotatedHandJoint(i)
                          ? ExpSO3(Eigen::Map<const Eigen::Vector3d>(x.data() + ParamOf(i)))
                          : Eigen::Matrix3d::Identity();
  }
  if (summary != nullptr) {
    std::array<double, kNumResiduals> r{};
    summary->iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
    summary->termination = ceres::TerminationTypeToString(ceres_summary.termination_type);
    if ((*cost)(x.data(), r.data())) {
      const double* at = r.data();
      summary->direction_cost = SumOfSquares(at, kDirectionResiduals);
      summary->projection_cost = SumOfSquares(at += kDirectionResiduals, kProjectionResiduals);
      summary->limit_cost = SumOfSquares(at += kProjectionResiduals, kLimitResiduals);
      summary->rest_cost = SumOfSquares(at += kLimitResiduals, kRestResiduals);
      summary->temporal_cost = SumOfSquares(at += kRestResiduals, kTemporalResiduals);
      summary->total_cost = summary->direction_cost + summary->projection_cost +
                            summary->limit_cost + summary->rest_cost + summary->temporal_cost;
    }
  }
  return pose;
}

}  // namespace vnect::fitting
