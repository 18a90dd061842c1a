#include "vnect/eval/metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "vnect/eval/stature.h"

namespace vnect {

double MeanJointError(const Joints3D& pred, const Joints3D& truth, std::span<const Joint> joints) {
  CHECK(!joints.empty());
  double sum = 0.0;
  for (const Joint j : joints) sum += (pred[j] - truth[j]).norm();
  return sum / static_cast<double>(joints.size());
}

Joints3D RootRelative(const Joints3D& joints) {
  Joints3D out;
  for (int j = 0; j < kNumJoints; ++j) out[j] = joints[j] - joints[kRootJoint];
  return out;
}

Joints3D ProcrustesAligned(const Joints3D& pred, const Joints3D& truth,
                           std::span<const Joint> joints) {
  const int n = static_cast<int>(joints.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (int i = 0; i < n; ++i) {
    src.col(i) = pred[joints[i]];
    dst.col(i) = truth[joints[i]];
  }
  const Eigen::Matrix4d truth_from_pred = Eigen::umeyama(src, dst, /*with_scaling=*/true);
  Joints3D out;
  for (int j = 0; j < kNumJoints; ++j) {
    out[j] =
        truth_from_pred.topLeftCorner<3, 3>() * pred[j] + truth_from_pred.topRightCorner<3, 1>();
  }
  return out;
}

double PckFraction(const Joints3D& pred, const Joints3D& truth, double threshold_mm,
                   std::span<const Joint> joints) {
  CHECK(!joints.empty());
  int below = 0;
  for (const Joint j : joints) below += (pred[j] - truth[j]).norm() < threshold_mm ? 1 : 0;
  return static_cast<double>(below) / static_cast<double>(joints.size());
}

Status EvalOptions::Validate() const {
  if (!(pck_threshold_mm > 0)) return InvalidArgumentError("pck_threshold_mm must be > 0");
  if (!(auc_step_mm > 0)) return InvalidArgumentError("auc_step_mm must be > 0");
  if (!(auc_max_mm >= 0)) return InvalidArgumentError("auc_max_mm must be >= 0");
  if (!(contact_step_mm > 0) || !(contact_ankle_height_mm > 0) || !(contact_toe_height_mm > 0) ||
      !(world_floor_tolerance_mm > 0)) {
    return InvalidArgumentError("contact step, contact heights and world floor tolerance must be > 0");
  }
  if (!(penetration_depth_mm >= 0) || !(airborne_height_mm >= 0)) {
    return InvalidArgumentError("penetration depth and airborne height must be >= 0");
  }
  return OkStatus();
}

namespace {

using MatchedPairs = std::vector<std::pair<const SkeletonPose*, const SkeletonPose*>>;

bool IsToe(Joint j) { return j == kRightToe || j == kLeftToe; }

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

// The lowest foot point's height above `floor`.
double LowestFootHeightMm(const Joints3D& joints, const GroundPlane& floor) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Joint j : kFootJoints) lowest = std::min(lowest, floor.HeightMm(joints[j]));
  return lowest;
}

// Every matched truth frame has a floor plane (the caller checked).
GroundingMetrics Grounding(const MatchedPairs& matched, const EvalOptions& options) {
  GroundingMetrics m;
  double skating = 0.0, truth_skating = 0.0, height_error = 0.0;
  int toe_samples = 0, toes_in_floor = 0, frames_in_floor = 0, truth_on_floor = 0;
  for (size_t i = 0; i < matched.size(); ++i) {
    const SkeletonPose& p = *matched[i].first;
    const SkeletonPose& g = *matched[i].second;
    const GroundPlane& floor = *g.ground->plane;
    const Joints3D& pj = p.joints_3d_global_mm;
    const Joints3D& gj = g.joints_3d_global_mm;
    const bool next = i + 1 < matched.size() && matched[i + 1].second->frame == g.frame + 1;
    bool frame_in_floor = false;
    for (int k = 0; k < kNumFootPoints; ++k) {
      const Joint j = kFootJoints[k];
      const double h_true = floor.HeightMm(gj[j]);
      const double h_pred = floor.HeightMm(pj[j]);
      if (IsToe(j)) {
        ++toe_samples;
        if (h_pred < -options.penetration_depth_mm) {
          ++toes_in_floor;
          frame_in_floor = true;
        }
      }
      if (p.contacts.has_value()) {
        m.has_contacts = true;
        if ((*p.contacts)[k]) {
          ++m.contact_flags;
          if (h_true > options.airborne_height_mm) ++m.airborne_contact_flags;
        }
      }
      if (!next) continue;
      const Joints3D& gj_next = matched[i + 1].second->joints_3d_global_mm;
      const Joints3D& pj_next = matched[i + 1].first->joints_3d_global_mm;
      const double true_step = (gj_next[j] - gj[j]).norm();
      const double max_height =
          IsToe(j) ? options.contact_toe_height_mm : options.contact_ankle_height_mm;
      if (true_step < options.contact_step_mm && h_true <= max_height) {
        ++m.contact_samples;
        skating += (pj_next[j] - pj[j]).norm();
        truth_skating += true_step;
        height_error += std::abs(h_pred - h_true);
      }
    }
    frames_in_floor += frame_in_floor ? 1 : 0;
    truth_on_floor +=
        std::abs(LowestFootHeightMm(gj, floor)) <= options.world_floor_tolerance_mm ? 1 : 0;
    if (p.joints_3d_world_mm.has_value()) {
      ++m.world_frames;
      double lowest_y = std::numeric_limits<double>::infinity();
      for (const Joint j : kFootJoints) lowest_y = std::min(lowest_y, (*p.joints_3d_world_mm)[j].y());
      m.world_on_floor_fraction += std::abs(lowest_y) <= options.world_floor_tolerance_mm ? 1 : 0;
    }
  }
  const double frames = static_cast<double>(matched.size());
  if (m.contact_samples > 0) {
    m.foot_skating_mm_per_frame = skating / m.contact_samples;
    m.truth_foot_skating_mm_per_frame = truth_skating / m.contact_samples;
    m.planted_height_error_mm = height_error / m.contact_samples;
  }
  m.toe_penetration_fraction = static_cast<double>(toes_in_floor) / toe_samples;
  m.toe_penetration_frame_fraction = frames_in_floor / frames;
  m.truth_on_floor_fraction = truth_on_floor / frames;
  if (m.contact_flags > 0) {
    m.airborne_contact_fraction = static_cast<double>(m.airborne_contact_flags) / m.contact_flags;
  }
  if (m.world_frames > 0) m.world_on_floor_fraction /= m.world_frames;

  // Pred's floor: the last known plane against the truth's, and how far it moved once estimated.
  std::vector<Eigen::Vector3d> estimated_normals;
  for (const auto& [p, g] : matched) {
    if (!p->ground.has_value() || !p->ground->plane.has_value()) continue;
    const GroundState state = p->ground->state;
    if (state == GroundState::kEstimating) continue;
    if (state == GroundState::kEstimated || !estimated_normals.empty()) {
      estimated_normals.push_back(p->ground->plane->normal);
    }
    m.has_floor = true;
    m.floor_normal_error_deg = AngleDeg(p->ground->plane->normal, g->ground->plane->normal);
    m.floor_offset_error_mm = p->ground->plane->offset_mm - g->ground->plane->offset_mm;
  }
  for (size_t a = 0; a < estimated_normals.size(); ++a) {
    for (size_t b = a + 1; b < estimated_normals.size(); ++b) {
      m.floor_normal_max_movement_deg = std::max(
          m.floor_normal_max_movement_deg, AngleDeg(estimated_normals[a], estimated_normals[b]));
    }
  }
  return m;
}

}  // namespace

StatusOr<SequenceMetrics> EvaluateSequence(const std::vector<SkeletonPose>& pred,
                                           const std::vector<SkeletonPose>& truth,
                                           const EvalOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  std::map<int64_t, const SkeletonPose*> pred_by_frame;
  for (const SkeletonPose& p : pred) {
    if (p.state != TrackingState::kUntracked) pred_by_frame[p.frame] = &p;
  }
  std::vector<double> auc_thresholds_mm;
  for (int i = 0; i * options.auc_step_mm <= options.auc_max_mm + 1e-9; ++i) {
    auc_thresholds_mm.push_back(i * options.auc_step_mm);
  }

  SequenceMetrics m;
  m.truth_frames = static_cast<int>(truth.size());
  // Matched pairs in truth order, with their frame numbers for the acceleration error.
  MatchedPairs matched;
  std::map<int64_t, bool> truth_frames;
  for (const SkeletonPose& g : truth) {
    truth_frames[g.frame] = true;
    const auto it = pred_by_frame.find(g.frame);
    if (it == pred_by_frame.end()) {
      m.missing_frame_numbers.push_back(g.frame);
      continue;
    }
    matched.emplace_back(it->second, &g);
  }
  for (const auto& [frame, p] : pred_by_frame)
    m.extra_pred_frames += truth_frames.count(frame) ? 0 : 1;
  m.matched_frames = static_cast<int>(matched.size());
  m.missing_frames = static_cast<int>(m.missing_frame_numbers.size());
  if (matched.empty()) {
    return InvalidArgumentError("no predicted frame matches a truth frame by frame number (" +
                                std::to_string(pred.size()) + " pred lines, " +
                                std::to_string(truth.size()) + " truth lines)");
  }

  for (const auto& [p, g] : matched) {
    m.mpjpe_mm += MeanJointError(p->joints_3d_global_mm, g->joints_3d_global_mm);
    const Joints3D p_rel = RootRelative(p->joints_3d_global_mm);
    const Joints3D g_rel = RootRelative(g->joints_3d_global_mm);
    m.root_relative_mpjpe_mm += MeanJointError(p_rel, g_rel);
    m.pa_mpjpe_mm += MeanJointError(ProcrustesAligned(p_rel, g_rel), g_rel);
    m.pck += PckFraction(p_rel, g_rel, options.pck_threshold_mm);
    double auc = 0.0;
    for (const double t : auc_thresholds_mm) auc += PckFraction(p_rel, g_rel, t);
    m.auc += auc / static_cast<double>(auc_thresholds_mm.size());
    m.root_depth_error_mm +=
        std::abs(p->joints_3d_global_mm[kRootJoint].z() - g->joints_3d_global_mm[kRootJoint].z());
  }
  const double n = static_cast<double>(matched.size());
  m.mpjpe_mm /= n;
  m.root_relative_mpjpe_mm /= n;
  m.pa_mpjpe_mm /= n;
  m.pck /= n;
  m.auc /= n;
  m.root_depth_error_mm /= n;

  double accel_sum = 0.0;
  for (size_t i = 1; i + 1 < matched.size(); ++i) {
    const SkeletonPose& g0 = *matched[i - 1].second;
    const SkeletonPose& g1 = *matched[i].second;
    const SkeletonPose& g2 = *matched[i + 1].second;
    if (g1.frame != g0.frame + 1 || g2.frame != g1.frame + 1) continue;
    const Joints3D& p0 = matched[i - 1].first->joints_3d_global_mm;
    const Joints3D& p1 = matched[i].first->joints_3d_global_mm;
    const Joints3D& p2 = matched[i + 1].first->joints_3d_global_mm;
    double frame_sum = 0.0;
    for (const Joint j : kEvalJoints) {
      const Eigen::Vector3d accel_pred = p2[j] - 2.0 * p1[j] + p0[j];
      const Eigen::Vector3d accel_truth =
          g2.joints_3d_global_mm[j] - 2.0 * g1.joints_3d_global_mm[j] + g0.joints_3d_global_mm[j];
      frame_sum += (accel_pred - accel_truth).norm();
    }
    accel_sum += frame_sum / static_cast<double>(kEvalJoints.size());
    ++m.accel_frames;
  }
  if (m.accel_frames > 0) m.accel_error_mm_per_frame2 = accel_sum / m.accel_frames;

  int bones = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    const int parent = kJointParent[j];
    if (parent < 0) continue;
    std::vector<double> lengths;
    lengths.reserve(matched.size());
    for (const auto& [p, g] : matched) {
      lengths.push_back((p->joints_3d_global_mm[j] - p->joints_3d_global_mm[parent]).norm());
    }
    double mean = 0.0;
    for (const double l : lengths) mean += l / n;
    double variance = 0.0;
    for (const double l : lengths) variance += (l - mean) * (l - mean) / n;
    const double std_mm = std::sqrt(variance);
    m.bone_length_std_mean_mm += std_mm;
    m.bone_length_std_max_mm = std::max(m.bone_length_std_max_mm, std_mm);
    ++bones;
  }
  m.bone_length_std_mean_mm /= bones;

  std::vector<Joints3D> pred_root_relative, truth_root_relative;
  bool truth_has_floor = true;
  for (const auto& [p, g] : matched) {
    pred_root_relative.push_back(RootRelative(p->joints_3d_global_mm));
    truth_root_relative.push_back(RootRelative(g->joints_3d_global_mm));
    truth_has_floor = truth_has_floor && g->ground.has_value() && g->ground->plane.has_value();
  }
  VNECT_ASSIGN_OR_RETURN(const double pred_stature_mm, StatureMm(pred_root_relative));
  VNECT_ASSIGN_OR_RETURN(const double truth_stature_mm, StatureMm(truth_root_relative));
  m.size_ratio = pred_stature_mm / truth_stature_mm;
  if (truth_has_floor) m.grounding = Grounding(matched, options);
  return m;
}

}  // namespace vnect
