#include "vnect/skeleton/skeleton.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "vnect/skeleton/hand_topology.h"

namespace vnect {

namespace {

// Default bone vectors (mm, rest pose axes of skeleton.h) for an adult of about 1.7 m, from average
// anthropometric segment lengths; only their proportions matter, Normalized() rescales them.
std::array<Eigen::Vector3d, kNumJoints> DefaultBodyOffsets() {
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

// The default offsets of every joint of `topology`: the body's table, then the hands'.
StatusOr<std::vector<Eigen::Vector3d>> DefaultOffsets(const SkeletonTopology& topology) {
  const std::array<Eigen::Vector3d, kNumJoints> body = DefaultBodyOffsets();
  std::vector<Eigen::Vector3d> o(body.begin(), body.end());
  for (int j = kNumJoints; j < topology.num_joints(); ++j) {
    const std::optional<Eigen::Vector3d> hand = DefaultHandJointOffset(topology.name(j));
    if (!hand.has_value()) {
      return InvalidArgumentError("skeleton: no default proportions for joint '" +
                                  topology.name(j) + "'");
    }
    o.push_back(*hand);
  }
  return o;
}

std::vector<Eigen::Vector3d> Scaled(const std::vector<Eigen::Vector3d>& offsets, double factor) {
  std::vector<Eigen::Vector3d> out(offsets.size());
  for (size_t j = 0; j < offsets.size(); ++j) out[j] = offsets[j] * factor;
  return out;
}

// Whether `topology` begins with the body's joints (names and parents of core/joints.h).
bool BeginsWithBody(const SkeletonTopology& topology) {
  if (topology.num_joints() < kNumJoints) return false;
  for (int j = 0; j < kNumJoints; ++j) {
    if (topology.name(j) != kJointName[j] || topology.parent(j) != kJointParent[j]) return false;
  }
  return true;
}

}  // namespace

Skeleton Skeleton::Normalized() {
  const std::array<Eigen::Vector3d, kNumJoints> body = DefaultBodyOffsets();
  const Skeleton raw(SkeletonTopology::Body(), {body.begin(), body.end()});
  return Skeleton(raw.topology_, Scaled(raw.rest_offsets_, kNormalizedKneeNeckMm / raw.KneeNeckMm()));
}

StatusOr<Skeleton> Skeleton::Default(double person_height_mm,
                                     const std::shared_ptr<const SkeletonTopology>& topology) {
  VNECT_ASSIGN_OR_RETURN(std::vector<Eigen::Vector3d> offsets, DefaultOffsets(*topology));
  VNECT_ASSIGN_OR_RETURN(const Skeleton raw, FromRestOffsets(topology, std::move(offsets)));
  // The body's numbers as Normalized() has them, then scaled: the hands follow the body.
  const Skeleton normalized(topology,
                            Scaled(raw.rest_offsets_, kNormalizedKneeNeckMm / raw.KneeNeckMm()));
  return normalized.ScaledToHeight(person_height_mm);
}

StatusOr<Skeleton> Skeleton::FromRestOffsets(std::shared_ptr<const SkeletonTopology> topology,
                                             std::vector<Eigen::Vector3d> offsets) {
  if (topology == nullptr || !BeginsWithBody(*topology)) {
    return InvalidArgumentError("skeleton: the topology must begin with the body's 21 joints");
  }
  if (static_cast<int>(offsets.size()) != topology->num_joints()) {
    return InvalidArgumentError("skeleton: " + std::to_string(offsets.size()) + " offsets for " +
                                std::to_string(topology->num_joints()) + " joints");
  }
  offsets[topology->root()].setZero();
  for (int j = 0; j < topology->num_joints(); ++j) {
    if (j == topology->root()) continue;
    if (!offsets[j].allFinite() || offsets[j].norm() <= 1.0) {
      return InvalidArgumentError("skeleton: bone to '" + topology->name(j) +
                                  "' must be finite and longer than 1 mm");
    }
  }
  return Skeleton(std::move(topology), std::move(offsets));
}

StatusOr<Skeleton> Skeleton::FromRestOffsets(const std::array<Eigen::Vector3d, kNumJoints>& offsets) {
  return FromRestOffsets(SkeletonTopology::Body(), {offsets.begin(), offsets.end()});
}

StatusOr<Skeleton> Skeleton::WithRestOffsets(std::vector<Eigen::Vector3d> offsets) const {
  return FromRestOffsets(topology_, std::move(offsets));
}

StatusOr<Skeleton> Skeleton::ScaledToHeight(double person_height_mm) const {
  if (!(person_height_mm > 0.0 && person_height_mm < 5000.0)) {
    return InvalidArgumentError("person height must be in (0, 5000) mm, got " +
                                std::to_string(person_height_mm));
  }
  return Skeleton(topology_, Scaled(rest_offsets_, person_height_mm / HeightMm()));
}

std::vector<Eigen::Vector3d> Skeleton::RestPositions() const {
  std::vector<Eigen::Vector3d> p(rest_offsets_.size());
  for (int j : topology_->parent_first()) {
    const int parent = topology_->parent(j);
    p[j] = parent < 0 ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                      : Eigen::Vector3d(p[parent] + rest_offsets_[j]);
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
