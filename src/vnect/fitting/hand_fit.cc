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
#include "vnect/fitting/near_plane_cost.h"
#include "vnect/geometry/rotation.h"

namespace vnect::fitting {

Status HandFitWeights::Validate() const {
  if (!(direction_weight > 0.0) || !std::isfinite(direction_weight)) {
    return InvalidArgumentError("hand fit direction_weight must be finite and > 0");
  }
  for (double w : {projection_weight, limit_weight, rest_weight, temporal_weight, near_weight}) {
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

constexpr int kNumFingers = 5;
constexpr int kJointsPerFinger = 4;  // Three rotated joints, then the tip.
constexpr int kWristParams = 3;
constexpr int kFingerParams = 9;     // The three rotated joints' rotation vectors.
constexpr int kNumParams = kWristParams + kNumFingers * kFingerParams;
// The four finger MCPs among the 21 landmarks: their mean is the body's hand joint.
constexpr int kMcpLandmarks[] = {5, 9, 13, 17};

// The parameter slot of rotated hand joint `index` (the tips are every fourth): finger f's
// rotations are the kFingerParams values from 3 + 9 f.
int ParamOf(int index) { return kWristParams + 3 * (index - index / 4); }

std::string Prefix(HandSide side) { return side == HandSide::kRight ? "r_" : "l_"; }

// The energy is split by what each residual depends on: the wrist's block (its bone to the hand
// joint and its temporal term) reads the wrist's rotation alone; each finger's block reads the
// wrist's and that finger's three. Ceres' automatic derivatives then carry 12 partials through
// a finger's forward kinematics instead of all 48: the fit takes a fraction of the time of one
// block over every parameter, for the same energy and the same Jacobian.
// The residuals of the wrist's block, in order:
constexpr int kWristDirectionResiduals = 3;
constexpr int kWristTemporalResiduals = 3;
constexpr int kWristResiduals = kWristDirectionResiduals + kWristTemporalResiduals;
// And of each finger's block:
constexpr int kFingerDirectionResiduals = 3 * kJointsPerFinger;
constexpr int kFingerProjectionResiduals = 2 * kJointsPerFinger;
constexpr int kFingerLimitResiduals = kFingerParams;
constexpr int kFingerRestResiduals = kFingerParams;
constexpr int kFingerTemporalResiduals = kFingerParams;
constexpr int kFingerNearResiduals = kJointsPerFinger;
constexpr int kFingerResiduals = kFingerDirectionResiduals + kFingerProjectionResiduals +
                                 kFingerLimitResiduals + kFingerRestResiduals +
                                 kFingerTemporalResiduals + kFingerNearResiduals;
// The 2D term projects a joint nearer than this as if it were this far: finite everywhere, and the
// barrier pushes the joint back to kNearPlaneMm.
constexpr double kNearestProjectedMm = 0.1 * kNearPlaneMm;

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

// What every block of one solve reads: the landmarks' bone directions and image offsets, the
// joints' axes, the relaxed and the start pose, the terms' scales.
struct HandTargets {
  HandTargets(HandSide side, const HandBones& bones, const HandAnchor& anchor,
              const HandLandmarks& landmarks, const PinholeCamera& camera,
              const HandFitWeights& weights, const HandPose& start, bool temporal)
      : bones(bones), anchor(anchor), camera(camera), start_wrist(start.wrist) {
    const HandPositions target = HandJointsFromLandmarks(landmarks.world_mm);
    hand_direction = target.hand.normalized();
    for (int i = 0; i < kNumHandJoints; ++i) {
      const int parent = kHandJointParent[i];
      const Eigen::Vector3d from = parent < 0 ? target.hand : target.joints[parent];
      direction[i] = (target.joints[i] - from).normalized();
      image_offset[i] = landmarks.image_px[i + 1] - landmarks.image_px[0];
      if (!IsRotatedHandJoint(i)) continue;
      axes[i] = AxesOfHandJoint(side, i);
      relaxed[i] = LimitsOfHandJoint(i).relaxed_flexion_rad * axes[i].flexion;
      start_omega[i] = LogSO3(start.fingers[i]);
    }
    direction_scale = std::sqrt(weights.direction_weight);
    projection_scale = std::sqrt(weights.projection_weight);
    limit_scale = std::sqrt(weights.limit_weight);
    rest_scale = std::sqrt(weights.rest_weight);
    temporal_scale = temporal ? std::sqrt(weights.temporal_weight) : 0.0;
    near_scale = std::sqrt(weights.near_weight);
  }

  // The wrist's global rotation for its δ (θ_wrist = θ_start Exp(δ)).
  template <typename T>
  Eigen::Matrix<T, 3, 3> WristGlobal(const T* delta) const {
    return (anchor.forearm_rotation * start_wrist).cast<T>() * RotationOf<T>(delta);
  }

  HandBones bones;
  HandAnchor anchor;
  const PinholeCamera& camera;
  Eigen::Matrix3d start_wrist;
  Eigen::Vector3d hand_direction;
  std::array<Eigen::Vector3d, kNumHandJoints> direction{};
  std::array<Eigen::Vector2d, kNumHandJoints> image_offset{};
  std::array<FingerAxes, kNumHandJoints> axes{};
  std::array<Eigen::Vector3d, kNumHandJoints> relaxed{}, start_omega{};
  double direction_scale = 0, projection_scale = 0, limit_scale = 0, rest_scale = 0,
         temporal_scale = 0, near_scale = 0;
};

// The wrist's block: x is its δ.
class WristCost {
 public:
  explicit WristCost(const HandTargets& targets) : t_(targets) {}

  template <typename T>
  bool operator()(const T* x, T* r) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    const Vec3 to_hand = t_.WristGlobal(x) * t_.bones.hand_offset.cast<T>();
    Eigen::Map<Vec3> direction(r), temporal(r + kWristDirectionResiduals);
    direction = t_.direction_scale *
                (to_hand - t_.bones.hand_offset.norm() * t_.hand_direction.cast<T>());
    temporal = t_.temporal_scale * Eigen::Map<const Vec3>(x);
    return true;
  }

 private:
  const HandTargets& t_;
};

// Finger `finger`'s block: x_wrist the wrist's δ, x its three joints' rotation vectors.
class FingerCost {
 public:
  FingerCost(const HandTargets& targets, int finger) : t_(targets), first_(kJointsPerFinger * finger) {}

  template <typename T>
  bool operator()(const T* x_wrist, const T* x, T* r) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    using Mat3 = Eigen::Matrix<T, 3, 3>;
    const Mat3 wrist_global = t_.WristGlobal(x_wrist);
    const Vec3 wrist = t_.anchor.wrist_in_cam.cast<T>();
    const Vec3 hand = wrist + wrist_global * t_.bones.hand_offset.cast<T>();
    std::array<Vec3, kJointsPerFinger> p;
    Mat3 global = wrist_global;
    for (int k = 0; k < kJointsPerFinger; ++k) {
      p[k] = (k == 0 ? hand : p[k - 1]) + global * t_.bones.offsets[first_ + k].cast<T>();
      if (k + 1 < kJointsPerFinger) global = global * RotationOf<T>(x + 3 * k);
    }

    T* out = r;
    const auto put = [&out](const auto& v) {
      for (int k = 0; k < v.size(); ++k) *out++ = v[k];
    };
    for (int k = 0; k < kJointsPerFinger; ++k) {
      const int i = first_ + k;
      put(t_.direction_scale * ((p[k] - (k == 0 ? hand : p[k - 1])) -
                                t_.bones.offsets[i].norm() * t_.direction[i].cast<T>()));
    }
    if (wrist.z() < T(1.0)) return false;
    const Eigen::Matrix<T, 2, 1> wrist_px = t_.camera.Project<T>(wrist);
    for (int k = 0; k < kJointsPerFinger; ++k) {
      Vec3 projected = p[k];
      if (projected.z() < T(kNearestProjectedMm)) projected.z() = T(kNearestProjectedMm);
      put(t_.projection_scale *
          ((t_.camera.Project<T>(projected) - wrist_px) - t_.image_offset[first_ + k].cast<T>()));
    }
    for (int k = 0; k + 1 < kJointsPerFinger; ++k) {
      const int i = first_ + k;
      const FingerJointLimits& limits = LimitsOfHandJoint(i);
      const Vec3 fst = FlexionSpreadTwist<T>(t_.axes[i], Eigen::Map<const Vec3>(x + 3 * k));
      *out++ = limits.has_flexion_range
                   ? t_.limit_scale * Beyond(fst[0], limits.min_flexion_rad, limits.max_flexion_rad)
                   : T(0.0);
      *out++ = limits.has_flexion_range
                   ? t_.limit_scale * Beyond(fst[1], -limits.max_spread_rad, limits.max_spread_rad)
                   : T(0.0);
      *out++ = t_.limit_scale * Beyond(fst[2], -limits.max_twist_rad, limits.max_twist_rad);
    }
    for (int k = 0; k + 1 < kJointsPerFinger; ++k) {
      put(t_.rest_scale * (Eigen::Map<const Vec3>(x + 3 * k) - t_.relaxed[first_ + k].cast<T>()));
    }
    for (int k = 0; k + 1 < kJointsPerFinger; ++k) {
      put(t_.temporal_scale *
          (Eigen::Map<const Vec3>(x + 3 * k) - t_.start_omega[first_ + k].cast<T>()));
    }
    for (int k = 0; k < kJointsPerFinger; ++k) {
      *out++ = p[k].z() < T(kNearPlaneMm) ? t_.near_scale * (T(kNearPlaneMm) - p[k].z()) : T(0.0);
    }
    return true;
  }

 private:
  const HandTargets& t_;
  int first_;  // The finger's first hand joint.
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
  const HandTargets targets(side, bones, anchor, landmarks, camera, weights, start, temporal);
  std::array<double, kNumParams> x{};
  for (int i = 0; i < kNumHandJoints; ++i) {
    if (IsRotatedHandJoint(i)) {
      Eigen::Map<Eigen::Vector3d>(x.data() + ParamOf(i)) = LogSO3(start.fingers[i]);
    }
  }
  const auto finger_params = [&x](int f) { return x.data() + kWristParams + kFingerParams * f; };
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<WristCost, kWristResiduals, kWristParams>(
          new WristCost(targets)),
      nullptr, x.data());
  for (int f = 0; f < kNumFingers; ++f) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<FingerCost, kFingerResiduals, kWristParams, kFingerParams>(
            new FingerCost(targets, f)),
        nullptr, x.data(), finger_params(f));
  }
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
    summary->iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
    summary->termination = ceres::TerminationTypeToString(ceres_summary.termination_type);
    // The terms at the solution, summed over the blocks (none when the wrist is behind the camera).
    HandFitSummary costs;
    std::array<double, kWristResiduals> wrist_r{};
    bool evaluated = WristCost(targets)(x.data(), wrist_r.data());
    costs.direction_cost = SumOfSquares(wrist_r.data(), kWristDirectionResiduals);
    costs.temporal_cost =
        SumOfSquares(wrist_r.data() + kWristDirectionResiduals, kWristTemporalResiduals);
    for (int f = 0; f < kNumFingers && evaluated; ++f) {
      std::array<double, kFingerResiduals> r{};
      evaluated = FingerCost(targets, f)(x.data(), finger_params(f), r.data());
      const double* at = r.data();
      costs.direction_cost += SumOfSquares(at, kFingerDirectionResiduals);
      costs.projection_cost += SumOfSquares(at += kFingerDirectionResiduals,
                                            kFingerProjectionResiduals);
      costs.limit_cost += SumOfSquares(at += kFingerProjectionResiduals, kFingerLimitResiduals);
      costs.rest_cost += SumOfSquares(at += kFingerLimitResiduals, kFingerRestResiduals);
      costs.temporal_cost += SumOfSquares(at += kFingerRestResiduals, kFingerTemporalResiduals);
      costs.near_cost += SumOfSquares(at += kFingerTemporalResiduals, kFingerNearResiduals);
    }
    if (evaluated) {
      summary->direction_cost = costs.direction_cost;
      summary->projection_cost = costs.projection_cost;
      summary->limit_cost = costs.limit_cost;
      summary->rest_cost = costs.rest_cost;
      summary->temporal_cost = costs.temporal_cost;
      summary->near_cost = costs.near_cost;
      summary->total_cost = costs.direction_cost + costs.projection_cost + costs.limit_cost +
                            costs.rest_cost + costs.temporal_cost + costs.near_cost;
    }
  }
  return pose;
}

}  // namespace vnect::fitting
