#include "vnect/fitting/root_solver.h"

#include <Eigen/Cholesky>

namespace vnect::fitting {

namespace {
// A root closer than this to the camera plane is rejected, mm.
constexpr double kMinRootDepthMm = 10.0;
}  // namespace

StatusOr<Eigen::Vector3d> SolveRootPosition(const PinholeCamera& camera,
                                            std::span<const Eigen::Vector3d> joints_mm,
                                            std::span<const Eigen::Vector2d> keypoints_px,
                                            std::span<const double> weights,
                                            int refine_iterations) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  int used = 0;
  for (size_t j = 0; j < joints_mm.size(); ++j) {
    const double w = weights[j];
    if (!(w > 0.0)) continue;
    ++used;
    const double du = keypoints_px[j].x() - camera.cx();
    const double dv = keypoints_px[j].y() - camera.cy();
    const Eigen::Vector3d& p = joints_mm[j];
    const Eigen::Vector3d row_u(camera.fx(), 0.0, -du);
    const Eigen::Vector3d row_v(0.0, camera.fy(), -dv);
    const double b_u = du * p.z() - camera.fx() * p.x();
    const double b_v = dv * p.z() - camera.fy() * p.y();
    ata += w * (row_u * row_u.transpose() + row_v * row_v.transpose());
    atb += w * (row_u * b_u + row_v * b_v);
  }
  if (used < 2) {
    return InvalidArgumentError("root position needs at least 2 joints with confidence > 0, got " +
                                std::to_string(used));
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) {
    return InvalidArgumentError("root position is undetermined (degenerate keypoints)");
  }
  Eigen::Vector3d d = ldlt.solve(atb);

  // Gauss–Newton on Σ w ‖Π(P + d) − K‖²; stops early if a step would cross the camera plane.
  for (int it = 0; it < refine_iterations; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    bool in_front = true;
    for (size_t j = 0; j < joints_mm.size(); ++j) {
      if (!(weights[j] > 0.0)) continue;
      const Eigen::Vector3d q = joints_mm[j] + d;
      if (q.z() < kMinRootDepthMm) {
        in_front = false;
        break;
      }
      const Eigen::Matrix<double, 2, 3> jac = camera.ProjectJacobian(q);
      const Eigen::Vector2d r = camera.Project<double>(q) - keypoints_px[j];
      jtj += weights[j] * jac.transpose() * jac;
      jtr += weights[j] * jac.transpose() * r;
    }
    if (!in_front) break;
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite() || (d + step).z() < kMinRootDepthMm) break;
    d += step;
    if (step.norm() < 1e-6) break;
  }
  if (!d.allFinite() || d.z() < kMinRootDepthMm) {
    return InvalidArgumentError("root position solves to behind the camera (z = " +
                                std::to_string(d.z()) + " mm)");
  }
  return d;
}

}  // namespace vnect::fitting
