#include "vnect/eval/metrics.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>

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
  return OkStatus();
}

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
  std::vector<std::pair<const SkeletonPose*, const SkeletonPose*>> matched;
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
  return m;
}

}  // namespace vnect
