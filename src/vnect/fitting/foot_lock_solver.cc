#include "vnect/fitting/foot_lock_solver.h"

#include <algorithm>
#include <cmath>

#include <ceres/manifold.h>

namespace vnect::fitting {

Status FootLockSolverOptions::Validate() const {
  for (double w : {pose_weight, lock_weight, floor_weight}) {
    if (!(w > 0.0) || !std::isfinite(w)) return InvalidArgumentError("foot lock weights must be > 0");
  }
  if (!(ray_weight >= 0.0) || !std::isfinite(ray_weight)) {
    return InvalidArgumentError("foot lock ray_weight must be >= 0");
  }
  if (!(root_sigma_mm.minCoeff() > 0.0) || !root_sigma_mm.allFinite()) {
    return InvalidArgumentError("foot lock root_sigma_mm must be > 0");
  }
  if (max_iterations <= 0) return InvalidArgumentError("foot lock max_iterations must be > 0");
  return OkStatus();
}

StatusOr<std::unique_ptr<FootLockSolver>> FootLockSolver::Create(
    const Skeleton& skeleton, const FootLockSolverOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  return std::unique_ptr<FootLockSolver>(new FootLockSolver(skeleton, options));
}

namespace {

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.enable_fast_removal = false;
  return options;
}

// The entries of x that are not a leg's: the root's position, and the rotation of every joint
// that moves no foot point or that also moves the neck (the pelvis, the spine).
std::vector<int> AllButTheLegs(const PoseModel& model) {
  const SkeletonTopology& topology = model.skeleton().topology();
  std::vector<int> fixed = {0, 1, 2};
  for (int i = 0; i < model.num_rotated_joints(); ++i) {
    const int joint = model.RotatedJoint(i);
    const bool moves_a_foot =
        std::any_of(kFootJoints.begin(), kFootJoints.end(),
                    [&](Joint foot) { return topology.IsAncestor(joint, foot); });
    if (moves_a_foot && !topology.IsAncestor(joint, kNeck)) continue;
    for (int k = 0; k < 3; ++k) fixed.push_back(3 + 3 * i + k);
  }
  return fixed;
}

}  // namespace

FootLockSolver::FootLockSolver(const Skeleton& skeleton, const FootLockSolverOptions& options)
    : options_(options),
      model_(skeleton),
      pose_target_(model_.num_joints()),
      problem_(ProblemOptions()),
      x_(Eigen::VectorXd::Zero(model_.num_params())) {
  std::fill(pose_target_.joints_3d_weight.begin(), pose_target_.joints_3d_weight.end(), 1.0);
  for (int j = 0; j < model_.num_joints(); ++j) {
    pose_costs_.push_back(std::make_unique<IkCost>(&model_, &pose_target_, j, options.pose_weight));
    problem_.AddResidualBlock(pose_costs_.back().get(), nullptr, x_.data());
  }
  for (int i = 0; i < kNumFootPoints; ++i) {
    lock_costs_.push_back(std::make_unique<FootLockCost>(&model_, kFootJoints[i], &target_.anchors_mm[i],
                                                         &target_.lock_blend[i], options.lock_weight));
    floor_costs_.push_back(std::make_unique<FloorCost>(&model_, kFootJoints[i], &target_.floor,
                                                       &target_.min_height_mm[i], options.floor_weight));
    problem_.AddResidualBlock(lock_costs_.back().get(), nullptr, x_.data());
    problem_.AddResidualBlock(floor_costs_.back().get(), nullptr, x_.data());
  }
  if (options.ray_weight > 0.0) {
    filtered_mm_.resize(model_.num_joints(), Eigen::Vector3d::UnitZ());
    for (int j = 0; j < model_.num_joints(); ++j) {
      ray_costs_.push_back(
          std::make_unique<ViewRayCost>(&model_, j, &filtered_mm_[j], options.ray_weight));
      problem_.AddResidualBlock(ray_costs_.back().get(), nullptr, x_.data());
    }
  }
  root_cost_ = std::make_unique<RootPriorCost>(model_, &target_.root_prior_mm, options.root_sigma_mm);
  problem_.AddResidualBlock(root_cost_.get(), nullptr, x_.data());
  if (options.legs_only) {
    problem_.SetManifold(x_.data(),
                         new ceres::SubsetManifold(model_.num_params(), AllButTheLegs(model_)));
  }
  solver_options_.minimizer_type = ceres::TRUST_REGION;
  solver_options_.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options_.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver_options_.max_num_iterations = options.max_iterations;
  solver_options_.num_threads = 1;
  solver_options_.logging_type = ceres::SILENT;
}

FootLockResult FootLockSolver::Solve(const FootLockTarget& target) {
  target_ = target;
  const JointPositions filtered = ForwardKinematics(model_.skeleton(), target.rotations, target.root_mm);
  for (int j = 0; j < model_.num_joints(); ++j) pose_target_.joints_3d_mm[j] = filtered[j] - target.root_mm;
  if (!ray_costs_.empty()) filtered_mm_ = filtered;
  model_.SetReference(target.rotations);
  x_.setZero();
  x_.head<3>() = target.root_mm;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options_, &problem_, &summary);
  FootLockResult result;
  result.rotations = model_.Rotations(x_.data());
  result.root_mm = x_.head<3>();
  result.joints_3d_global_mm = ForwardKinematics(model_.skeleton(), result.rotations, result.root_mm);
  return result;
}

}  // namespace vnect::fitting
