#pragma once

#include <random>
#include <vector>

#include "vnect/core/observation.h"
#include "vnect/fitting/pose_model.h"
#include "vnect/geometry/camera.h"
#include "vnect/geometry/rotation.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect::fitting::testing {

// The joints of `topology` whose rotation moves something (PoseModel's rotated joints).
inline std::vector<int> RotatedJoints(const SkeletonTopology& topology) {
  std::vector<int> joints;
  for (int j : topology.parent_first()) {
    if (!topology.children(j).empty()) joints.push_back(j);
  }
  return joints;
}

// Random local rotations of every rotated joint, angles up to max_angle_rad.
inline JointRotations RandomRotations(std::mt19937& rng, double max_angle_rad,
                                      const SkeletonTopology& topology = *SkeletonTopology::Body()) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  JointRotations r = IdentityRotations(topology.num_joints());
  for (int j : RotatedJoints(topology)) {
    r[j] = ExpSO3(Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * max_angle_rad * u(rng));
  }
  return r;
}

// A random parameter vector of a model: the root in front of the camera, rotation offsets up to
// max_omega_rad.
inline Eigen::VectorXd RandomParams(std::mt19937& rng, double max_omega_rad, const PoseModel& model) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x(model.num_params());
  for (int i = 0; i < model.num_params(); ++i) x[i] = u(rng) * max_omega_rad;
  x.head<3>() = Eigen::Vector3d(200 * u(rng), 100 * u(rng), 3500 + 500 * u(rng));
  return x;
}

// A smooth synthetic motion: every rotated joint swings sinusoidally (amplitude up to 0.6 rad,
// 0.3–1.3 Hz) about a random axis, and the root walks sideways and away at about 1 m/s.
class SyntheticMotion {
 public:
  SyntheticMotion(const Skeleton& skeleton, uint32_t seed)
      : skeleton_(skeleton), rotated_(RotatedJoints(skeleton.topology())) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const size_t n = rotated_.size();
    axis_.resize(n);
    amplitude_.resize(n);
    frequency_hz_.resize(n);
    phase_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      axis_[i] = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      amplitude_[i] = 0.6 * std::abs(u(rng));
      frequency_hz_[i] = 0.8 + 0.5 * u(rng);
      phase_[i] = 3.0 * u(rng);
    }
  }
  // The pose at time t: the body's camera-space joints.
  Joints3D Global(double t_s, JointRotations* rotations = nullptr) const {
    JointRotations r = IdentityRotations(skeleton_.num_joints());
    for (size_t i = 0; i < rotated_.size(); ++i) {
      r[rotated_[i]] =
          ExpSO3(axis_[i] * amplitude_[i] * std::sin(2 * M_PI * frequency_hz_[i] * t_s + phase_[i]));
    }
    if (rotations != nullptr) *rotations = r;
    return BodyJoints(ForwardKinematics(skeleton_, r, Root(t_s)));
  }
  static Eigen::Vector3d Root(double t_s) {
    return {-600.0 + 400.0 * t_s, 100.0 + 20.0 * std::sin(6.0 * t_s), 3500.0 + 300.0 * t_s};
  }

 private:
  Skeleton skeleton_;
  std::vector<int> rotated_;
  std::vector<Eigen::Vector3d> axis_;
  std::vector<double> amplitude_, frequency_hz_, phase_;
};

// What a per-frame estimator gives for `global`: projections with Gaussian pixel noise and
// root-relative 3D with Gaussian noise (mm), all confidences 1.
inline Observation MakeObservation(const PinholeCamera& camera, const Joints3D& global, int64_t frame,
                                   int64_t timestamp_us, double pixel_sigma, double mm_sigma,
                                   std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Observation o;
  o.frame = frame;
  o.timestamp_us = timestamp_us;
  o.image_size = {camera.width(), camera.height()};
  for (int j = 0; j < kNumJoints; ++j) {
    o.keypoints_2d[j].px =
        camera.Project<double>(global[j]) + pixel_sigma * Eigen::Vector2d(n(rng), n(rng));
    o.keypoints_2d[j].confidence = 1.0;
    o.joints_3d_mm[j] = global[j] - global[kRootJoint] + mm_sigma * Eigen::Vector3d(n(rng), n(rng), n(rng));
  }
  o.joints_3d_mm[kRootJoint].setZero();
  return o;
}

}  // namespace vnect::fitting::testing
