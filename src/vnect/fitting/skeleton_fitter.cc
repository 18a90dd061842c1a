#include "vnect/fitting/skeleton_fitter.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "vnect/core/stopwatch.h"
#include "vnect/fitting/root_solver.h"
#include "vnect/geometry/rotation.h"

namespace vnect::fitting {

Status SkeletonFitterOptions::Validate() const {
  for (double w : {ik_weight, projection_weight, smoothness_weight, depth_weight,
                   rotation_prior_weight, near_plane_weight}) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      return InvalidArgumentError("fitter weights must be finite and >= 0");
    }
  }
  if (ik_weight + projection_weight <= 0.0) {
    return InvalidArgumentError("fitter needs ik_weight or projection_weight > 0");
  }
  if (!(projection_robust_scale_px >= 0.0) || !(ik_robust_scale_mm >= 0.0)) {
    return InvalidArgumentError("fitter robust scales must be >= 0");
  }
  if (max_iterations <= 0) return InvalidArgumentError("fitter max_iterations must be > 0");
  const double fraction = warm_start_angular_velocity_fraction;
  if (!(fraction >= 0.0 && fraction <= 1.0)) {
    return InvalidArgumentError("fitter warm_start_angular_velocity_fraction must be in [0, 1]");
  }
  if (!(function_tolerance > 0.0)) {
    return InvalidArgumentError("fitter function_tolerance must be > 0");
  }
  if (max_gap_us <= 0) return InvalidArgumentError("fitter max_gap_us must be > 0");
  if (!(max_mean_reprojection_px > 0.0)) {
    return InvalidArgumentError("fitter max_mean_reprojection_px must be > 0");
  }
  return OkStatus();
}

std::string FitSummary::BriefReport() const {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "%s LM %d it, E %.1f (ik %.3g proj %.3g smooth %.3g depth %.3g rot %.3g prior %.3g "
                "near %.3g), %s, %lld us",
                initialized ? "init" : "warm", iterations, total_cost, ik_cost, projection_cost,
                smoothness_cost, depth_cost, rotation_prior_cost, pose_prior_cost, near_plane_cost,
                termination.c_str(),
                static_cast<long long>(time_us));
  return buffer;
}

namespace {

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options options;
  // The cost and loss functions are members of the fitter.
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.enable_fast_removal = false;
  return options;
}

// The trust region Ceres' Levenberg–Marquardt has shrunk to after `rejected` steps in a row from
// `options`' initial one: each rejection divides the radius by a factor that doubles, from 2.
double RadiusAfterRejections(const ceres::Solver::Options& options, int rejected) {
  double radius = options.initial_trust_region_radius;
  double factor = 2.0;
  for (int i = 0; i < rejected; ++i, factor *= 2.0) radius /= factor;
  return radius;
}

}  // namespace

StatusOr<std::unique_ptr<SkeletonFitter>> SkeletonFitter::Create(
    const Skeleton& skeleton, const PinholeCamera& camera, const SkeletonFitterOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  return std::unique_ptr<SkeletonFitter>(new SkeletonFitter(skeleton, camera, options));
}

SkeletonFitter::SkeletonFitter(const Skeleton& skeleton, const PinholeCamera& camera,
                               const SkeletonFitterOptions& options)
    : options_(options),
      camera_(camera),
      model_(skeleton),
      target_(model_.num_joints()),
      smoothness_cost_(&model_, &temporal_, options.smoothness_weight),
      depth_cost_(&model_, &temporal_, options.depth_weight),
      rotation_prior_cost_(model_, options.rotation_prior_weight),
      pose_prior_cost_(&model_),
      near_plane_cost_(&model_, options.near_plane_weight),
      problem_(ProblemOptions()),
      x_(Eigen::VectorXd::Zero(model_.num_params())) {
  // The Huber scale is in residual units, which carry sqrt(weight).
  if (options.ik_robust_scale_mm > 0.0) {
    ik_loss_ = std::make_unique<ceres::HuberLoss>(std::sqrt(options.ik_weight) *
                                                   options.ik_robust_scale_mm);
  }
  if (options.projection_robust_scale_px > 0.0) {
    projection_loss_ = std::make_unique<ceres::HuberLoss>(std::sqrt(options.projection_weight) *
                                                           options.projection_robust_scale_px);
  }
  for (int j = 0; j < model_.num_joints(); ++j) {
    ik_costs_.push_back(std::make_unique<IkCost>(&model_, &target_, j, options.ik_weight));
    projection_costs_.push_back(std::make_unique<ProjectionCost>(&model_, &camera_, &target_, j,
                                                                 options.projection_weight));
    problem_.AddResidualBlock(ik_costs_.back().get(), ik_loss_.get(), x_.data());
    problem_.AddResidualBlock(projection_costs_.back().get(), projection_loss_.get(), x_.data());
  }
  for (ceres::CostFunction* term : std::initializer_list<ceres::CostFunction*>{
           &smoothness_cost_, &depth_cost_, &rotation_prior_cost_, &pose_prior_cost_,
           &near_plane_cost_}) {
    problem_.AddResidualBlock(term, nullptr, x_.data());
  }
  solver_options_.minimizer_type = ceres::TRUST_REGION;
  solver_options_.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // 51 parameters for the body (147 with both hands), about 250 residuals (700): a dense
  // normal-equations solve is the cheapest.
  solver_options_.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver_options_.max_num_iterations = options.max_iterations;
  solver_options_.function_tolerance = options.function_tolerance;
  solver_options_.num_threads = 1;
  solver_options_.logging_type = ceres::SILENT;
  solver_options_.minimizer_progress_to_stdout = false;
  previous_rotations_ = IdentityRotations(model_.num_joints());
}

void SkeletonFitter::Reset() {
  has_previous_ = false;
  previous_dt_us_ = 0;
  temporal_ = TemporalTarget();
}

void SkeletonFitter::SetSkeleton(const Skeleton& skeleton) {
  model_.SetSkeleton(skeleton);
  Reset();
}

double SkeletonFitter::TermCost(const ceres::CostFunction& term) {
  std::vector<double> residuals(term.num_residuals());
  const double* parameters[] = {x_.data()};
  if (!term.Evaluate(parameters, residuals.data(), nullptr)) return 0.0;
  double sum = 0.0;
  for (double r : residuals) sum += r * r;
  return sum;
}

template <typename Term>
double SkeletonFitter::TermCost(const std::vector<std::unique_ptr<Term>>& terms) {
  double sum = 0.0;
  for (const auto& term : terms) sum += TermCost(*term);
  return sum;
}

StatusOr<FitResult> SkeletonFitter::Fit(const FitTarget& target, int64_t timestamp_us) {
  const Stopwatch stopwatch;
  const size_t n = static_cast<size_t>(model_.num_joints());
  if (static_cast<size_t>(target.num_joints()) != n || target.joints_3d_weight.size() != n ||
      target.keypoints_px.size() != n || target.keypoints_weight.size() != n ||
      target.prior.rotations.size() != n || target.prior.weight.size() != n) {
    return InvalidArgumentError("fit target has " + std::to_string(target.num_joints()) +
                                " joints, the skeleton " + std::to_string(n));
  }
  target_ = target;
  // Temporal context: a gap (or a non-increasing timestamp) ends it.
  const int64_t dt_us = timestamp_us - previous_timestamp_us_;
  if (has_previous_ && (dt_us <= 0 || dt_us > options_.max_gap_us)) Reset();

  const bool warm = has_previous_;
  VNECT_ASSIGN_OR_RETURN(FitResult result, Solve(timestamp_us));
  if (warm && result.summary.mean_reprojection_px > options_.max_mean_reprojection_px) {
    // The closed-form restart replaces the warm solve only where it re-projects better: on a
    // webcam close-up the network's 3D puts a hand raised towards the lens so far forward that the
    // restart came out 80-140 px off where the warm solve was 20-25 px (docs/fitting.md).
    const TemporalTarget warm_temporal = temporal_;
    const Eigen::VectorXd warm_x = x_;
    const int64_t warm_dt_us = previous_dt_us_;
    const JointRotations warm_before_previous = before_previous_rotations_;
    Reset();
    StatusOr<FitResult> restarted = Solve(timestamp_us);
    if (restarted.ok() &&
        restarted->summary.mean_reprojection_px < result.summary.mean_reprojection_px) {
      result = *std::move(restarted);
      result.summary.reinitialized = true;
    } else {
      temporal_ = warm_temporal;
      x_ = warm_x;
      previous_dt_us_ = warm_dt_us;
      before_previous_rotations_ = warm_before_previous;
      previous_rotations_ = result.rotations;
      has_previous_ = true;
      previous_timestamp_us_ = timestamp_us;
    }
  }
  result.summary.time_us = stopwatch.ElapsedMicros();
  return result;
}

JointRotations SkeletonFitter::PredictedRotations(double dt_ratio) const {
  if (previous_dt_us_ <= 0) return previous_rotations_;
  JointRotations predicted = previous_rotations_;
  for (int j = 0; j < model_.num_joints(); ++j) {
    const Eigen::Vector3d step =
        LogSO3(before_previous_rotations_[j].transpose() * previous_rotations_[j]);
    predicted[j] = previous_rotations_[j] *
                   ExpSO3(options_.warm_start_angular_velocity_fraction * dt_ratio * step);
  }
  return predicted;
}

StatusOr<FitResult> SkeletonFitter::Solve(int64_t timestamp_us) {
  FitSummary summary;
  const int64_t dt_us = timestamp_us - previous_timestamp_us_;
  if (!has_previous_) {
    const int n = model_.num_joints();
    const std::unique_ptr<bool[]> present(new bool[n]);
    for (int j = 0; j < n; ++j) present[j] = target_.joints_3d_weight[j] > 0.0;
    // Rotations that nothing observes start where the prior holds them.
    const JointRotations rotations =
        AlignToPositions(model_.skeleton(), target_.joints_3d_mm, std::span<const bool>(present.get(), n),
                         &target_.prior.rotations);
    const JointPositions relative = ForwardKinematics(model_.skeleton(), rotations, Eigen::Vector3d::Zero());
    VNECT_ASSIGN_OR_RETURN(Eigen::Vector3d root,
                           SolveRootPosition(camera_, relative, target_.keypoints_px,
                                             target_.keypoints_weight));
    // The solve may start with a joint behind the camera (a close-up's arm that the network puts
    // further forward than the head is from the lens), where no projection is defined and the
    // solve would stop at once: move the body back until every weighted joint is in front.
    double nearest_mm = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (target_.keypoints_weight[j] > 0.0) nearest_mm = std::min(nearest_mm, root.z() + relative[j].z());
    }
    if (nearest_mm < kNearPlaneMm) root.z() += kNearPlaneMm - nearest_mm;
    model_.SetReference(rotations);
    x_.setZero();
    x_.head<3>() = root;
    summary.initialized = true;
  } else {
    temporal_.dt_ratio =
        previous_dt_us_ > 0 ? static_cast<double>(dt_us) / static_cast<double>(previous_dt_us_) : 1.0;
    model_.SetReference(PredictedRotations(temporal_.dt_ratio));
    x_.tail(3 * model_.num_rotated_joints()).setZero();  // x_'s root is the previous frame's.
  }
  pose_prior_cost_.SetTarget(target_.prior);

  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options_, &problem_, &ceres_summary);
  int rejected_before = 0;
  // Every step rejected (Ceres counts iteration 0 as a successful one): each solve starts with a
  // trust region so large that, where the energy bends sharply (a hand raised to the lens, at the
  // near-plane barrier), all max_iterations steps overshot and the pose stayed the last frame's.
  // On the desk close-up that froze the fit for 17 frames while the hand rose 200 px
  // (docs/fitting.md, "Partial views"). Go on from there with the trust region those rejections
  // left, as one longer solve would.
  if (ceres_summary.num_successful_steps <= 1 && ceres_summary.num_unsuccessful_steps > 0) {
    ceres::Solver::Options resumed = solver_options_;
    resumed.initial_trust_region_radius =
        RadiusAfterRejections(solver_options_, ceres_summary.num_unsuccessful_steps);
    rejected_before = ceres_summary.num_unsuccessful_steps;
    ceres::Solve(resumed, &problem_, &ceres_summary);
  }
  summary.iterations = rejected_before + static_cast<int>(ceres_summary.iterations.size()) - 1;
  summary.termination = ceres::TerminationTypeToString(ceres_summary.termination_type);

  FitResult result;
  result.rotations = model_.Rotations(x_.data());
  result.root_in_cam = x_.head<3>();
  result.joints_3d_global_mm = model_.Positions(x_.data());
  summary.ik_cost = TermCost(ik_costs_);
  summary.projection_cost = TermCost(projection_costs_);
  summary.smoothness_cost = TermCost(smoothness_cost_);
  summary.depth_cost = TermCost(depth_cost_);
  summary.rotation_prior_cost = TermCost(rotation_prior_cost_);
  summary.pose_prior_cost = TermCost(pose_prior_cost_);
  summary.near_plane_cost = TermCost(near_plane_cost_);
  summary.total_cost = summary.ik_cost + summary.projection_cost + summary.smoothness_cost +
                       summary.depth_cost + summary.rotation_prior_cost + summary.pose_prior_cost +
                       summary.near_plane_cost;
  // Weighted by the keypoints' weights: a barely seen joint (a wrist at the image border with
  // weight 0.05) that the fit rightly ignores must not count as a lost fit.
  double reprojection_sum = 0.0;
  double weight_sum = 0.0;
  for (int j = 0; j < model_.num_joints(); ++j) {
    const double w = target_.keypoints_weight[j];
    if (!(w > 0.0)) continue;
    const Eigen::Vector3d& p = result.joints_3d_global_mm[j];
    reprojection_sum +=
        w * (p.z() > 1.0 ? (camera_.Project<double>(p) - target_.keypoints_px[j]).norm() : 1e6);
    weight_sum += w;
  }
  summary.mean_reprojection_px = weight_sum > 0.0 ? reprojection_sum / weight_sum : 0.0;

  // History for the next frame.
  if (has_previous_) {
    temporal_.before_previous_mm = temporal_.previous_mm;
    temporal_.has_before_previous = true;
    previous_dt_us_ = dt_us;
  }
  temporal_.previous_mm = result.joints_3d_global_mm;
  temporal_.has_previous = true;
  has_previous_ = true;
  previous_timestamp_us_ = timestamp_us;
  before_previous_rotations_ = previous_rotations_;
  previous_rotations_ = result.rotations;
  result.summary = summary;
  return result;
}

}  // namespace vnect::fitting
