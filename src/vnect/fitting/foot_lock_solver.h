#pragma once

#include <array>
#include <memory>
#include <vector>

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <Eigen/Core>

#include "vnect/core/ground.h"
#include "vnect/core/status.h"
#include "vnect/fitting/cost_terms.h"
#include "vnect/fitting/ground_cost_terms.h"
#include "vnect/fitting/pose_model.h"
#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::fitting {

struct FootLockSolverOptions {
  // E = ω_pose E_pose + ω_lock E_lock + ω_floor E_floor + ω_ray E_ray + E_root (docs/fitting.md, "Grounding").
  // E_pose is E_IK against the filtered root-relative pose (every joint, mm²): the solve changes
  // the filtered pose only as much as the feet need. ω_lock and ω_floor (per mm²) make a planted
  // foot and the floor win over it: a 10 mm lock error costs as much as moving one joint by 10·√ω.
  double pose_weight = 1.0;
  double lock_weight = 100.0;
  double floor_weight = 100.0;
  // ω_ray E_ray (ground_cost_terms.h), every joint kept on its viewing ray from the filtered pose:
  // the legs reach a held foot by bending in depth, not across the image, so they stay on the
  // person (`vnect run`, whose anchors lie on the feet's rays). Per mm² across the ray; 0: no
  // term (`vnect fit`, whose anchors are where a foot was planted, off its ray); >= 0.
  double ray_weight = 0.0;
  // E_root: how far the root may leave its prior (the filtered root, plus the correction the feet
  // made before): a displacement of σ costs as much as 1 mm² of E_pose. Loose in depth (z), which
  // the image measures only through the person's size, so planted feet set it; firmer across
  // the image, where the keypoints pin the root. mm, > 0.
  Eigen::Vector3d root_sigma_mm{2.0, 2.0, 50.0};
  // Only the legs move (`vnect run`): the root's position and rotation and every joint above the
  // hips keep the filtered values, so holding a foot bends its leg and nothing else. With the
  // whole body free, the solve turned the pelvis and the spine in depth, along the rays E_ray
  // leaves free, to help the feet reach their anchors: the upper body's jitter doubled (taiji:
  // neck 9 → 20, spine 10 → 29 mm/frame²). Off (`vnect fit`): the root follows the feet.
  bool legs_only = false;
  // Levenberg–Marquardt iterations; > 0. The start (the filtered pose) is close: the terms move
  // a foot by centimetres.
  int max_iterations = 3;

  Status Validate() const;
};

// What one frame's foot-lock solve starts from and is pulled to.
struct FootLockTarget {
  JointRotations rotations;            // The filtered pose's θ.
  Eigen::Vector3d root_mm;             // Its root d.
  Eigen::Vector3d root_prior_mm;       // Where E_root pulls d.
  GroundPlane floor;
  std::array<Eigen::Vector3d, kNumFootPoints> anchors_mm{};  // Camera space (kFootJoints order).
  std::array<double, kNumFootPoints> lock_blend{};           // [0, 1]; 0: not locked.
  std::array<double, kNumFootPoints> min_height_mm{};        // E_floor's wall per foot point.
};

struct FootLockResult {
  JointRotations rotations;
  Eigen::Vector3d root_mm;
  JointPositions joints_3d_global_mm;  // FK of the two above.
};

// The grounding solve after the filters (paper §4.2's energy has no ground; issue 13 adds it):
// Levenberg–Marquardt over the same θ, d as SkeletonFitter, starting from the filtered pose, with
// the foot-lock and floor terms. Run after filtering so that what is published keeps the contacts
// (a lock inside the first fit would be smoothed away again by the filters that follow it).
// Thread-compatible.
class FootLockSolver {
 public:
  static StatusOr<std::unique_ptr<FootLockSolver>> Create(const Skeleton& skeleton,
                                                          const FootLockSolverOptions& options);
  FootLockResult Solve(const FootLockTarget& target);
  void SetSkeleton(const Skeleton& skeleton) { model_.SetSkeleton(skeleton); }

 private:
  FootLockSolver(const Skeleton& skeleton, const FootLockSolverOptions& options);

  FootLockSolverOptions options_;
  PoseModel model_;
  FitTarget pose_target_;  // The filtered root-relative pose, for IkCost.
  FootLockTarget target_;
  std::vector<std::unique_ptr<IkCost>> pose_costs_;
  std::vector<std::unique_ptr<FootLockCost>> lock_costs_;
  std::vector<std::unique_ptr<FloorCost>> floor_costs_;
  std::vector<std::unique_ptr<ViewRayCost>> ray_costs_;
  JointPositions filtered_mm_;  // The filtered pose in camera space: the rays of E_ray.
  std::unique_ptr<RootPriorCost> root_cost_;
  ceres::Problem problem_;
  ceres::Solver::Options solver_options_;
  Eigen::VectorXd x_;  // Sized once: the Problem holds its data pointer.
};

}  // namespace vnect::fitting
