#include "vnect/skeleton/skeleton.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vnect {

namespace {

// Default bone vectors (mm, rest pose axes of skeleton.h) for an adult of about 1.7 m, from average
// anthropometric segment lengths; only their proportions matter, Normalized() rescales them.
std::array<Eigen::Vector3d, kNumJoints> DefaultOffsets() {
  std::array<Eigen::Vector3d, kNumJoints> o;
  o[kPelvis] = {0, 0, 0};
  o[kSpine] = {0, -230, 0};
  o[kNeck] = {0, -260, 0};
  o[kHead] = {0, -110, -10};
  o[kHeadTop] = {0, -130, 10};
  o[kRightShoulder] = {-165, 25, 0};
  o[kLeftShoulder] = {165, 25, 0};
  o[kRightElbow] = {-290, 0, 0};
  o[kLeftElbow] = {290, 0, 0};
  o[kRightWrist] = {-250, 0, 0};
  o[kLeftWrist] = {250, 0, 0};
  o[kRightHand] = {-90, 0, 0};
  o[kLeftHand] = {90, 0, 0};
  o[kRightHip] = {-100, 30, 0};
  o[kLeftHip] = {100, 30, 0};
  o[kRightKnee] = {0, 430, 0};
  o[kLeftKnee] = {0, 430, 0};
  o[kRightAnkle] = {0, 420, 0};
  o[kLeftAnkle] = {0, 420, 0};
  o[kRightToe] = {0, 55, -140};
  o[kLeftToe] = {0, 55, -140};
  return o;
}

std::array<Eigen::Vector3d, kNumJoints> Scaled(const std::array<Eigen::Vector3d, kNumJoints>& offsets,
                                               double factor) {
  std::array<Eigen::Vector3d, kNumJoints> out;
  for (int j = 0; j < kNumJoints; ++j) out[j] = offsets[j] * factor;
  return out;
}

}  // namespace

Skeleton Skeleton::Normalized() {
  const Skeleton raw(DefaultOffsets());
  return Skeleton(Scaled(raw.rest_offsets_, kNormalizedKneeNeckMm / raw.KneeNeckMm()));
}

StatusOr<Skeleton> Skeleton::Default(double person_height_mm) {
  return Normalized().ScaledToHeight(person_height_mm);
}

StatusOr<Skeleton> Skeleton::FromRestOffsets(const std::array<Eigen::Vector3d, kNumJoints>& offsets) {
  std::array<Eigen::Vector3d, kNumJoints> o = offsets;
  o[kRootJoint].setZero();
  for (int j = 0; j < kNumJoints; ++j) {
    if (j == kRootJoint) continue;
    if (!o[j].allFinite() || o[j].norm() <= 1.0) {
      return InvalidArgumentError("skeleton: bone to '" + std::string(kJointName[j]) +
                                  "' must be finite and longer than 1 mm");
    }
  }
  return Skeleton(o);
}

StatusOr<Skeleton> Skeleton::ScaledToHeight(double person_height_mm) const {
  if (!(person_height_mm > 0.0 && person_height_mm < 5000.0)) {
    return InvalidArgumentError("person height must be in (0, 5000) mm, got " +
                                std::to_string(person_height_mm));
  }
  return Skeleton(Scaled(rest_offsets_, person_height_mm / HeightMm()));
}

std::array<Eigen::Vector3d, kNumJoints> Skeleton::RestPositions() const {
  std::array<Eigen::Vector3d, kNumJoints> p;
  for (Joint j : kJointsParentFirst) {
    p[j] = kJointParent[j] < 0 ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                               : Eigen::Vector3d(p[kJointParent[j]] + rest_offsets_[j]);
  }
  return p;
}

double Skeleton::HeightMm() const {
  const auto p = RestPositions();
  // y points down: the ankle is the larger y.
  const double ankle_y = std::max(p[kRightAnkle].y(), p[kLeftAnkle].y());
  return (ankle_y - p[kHeadTop].y()) / (1.0 - kAnkleHeightFraction);
}

double Skeleton::KneeNeckMm() const {
  const auto p = RestPositions();
  return std::max(p[kRightKnee].y(), p[kLeftKnee].y()) - p[kNeck].y();
}

}  // namespace vnect
