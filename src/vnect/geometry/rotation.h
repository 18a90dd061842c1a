#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vnect {

// Rotation helpers shared by the skeleton, the fitter and the BVH writer. Rotations act on column
// vectors (p' = R p); angles are in radians unless a name says `_deg`.

// The cross-product matrix: Skew(a) * b == a.cross(b).
Eigen::Matrix3d Skew(const Eigen::Vector3d& a);

// The exponential map of SO(3): the rotation by |omega| radians about omega's direction.
Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& omega);

// The inverse of ExpSO3, with |result| in [0, pi].
Eigen::Vector3d LogSO3(const Eigen::Matrix3d& rotation);

// The right Jacobian of SO(3): ExpSO3(omega + delta) ≈ ExpSO3(omega) * ExpSO3(RightJacobianSO3(omega)
// * delta) for small delta. Used for analytic derivatives of rotations parameterised by omega.
Eigen::Matrix3d RightJacobianSO3(const Eigen::Vector3d& omega);

// BVH's `Zrotation Xrotation Yrotation` channel order: R = Rz(z) * Rx(x) * Ry(y) (channels compose in
// listed order, io/bvh_writer.h). Angles in degrees, as BVH stores them; returned as (z, x, y).
Eigen::Matrix3d RotationFromEulerZxyDeg(const Eigen::Vector3d& zxy_deg);
// The inverse: for any rotation, (z, x, y) in degrees with x in [-90, 90]; at gimbal lock (x = ±90)
// y is set to 0 and z carries the rest.
Eigen::Vector3d EulerZxyDegFromRotation(const Eigen::Matrix3d& rotation);

}  // namespace vnect
