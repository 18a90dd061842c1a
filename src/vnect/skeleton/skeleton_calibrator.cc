#include "vnect/skeleton/skeleton_calibrator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <glog/logging.h>

#include "vnect/skeleton/kinematics.h"

namespace vnect {
namespace {

double Median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The observed vectors of one rigid bone (child minus joint, mm) over the frames where both ends
// are seen.
struct BoneSamples {
  int child = -1;
  std::vector<Eigen::Vector3d> vectors;
};

// Lengths beyond this many median absolute deviations from the median are outliers (a joint on the
// wrong limb) and left out.
constexpr double kOutlierMads = 3.0;

std::vector<Eigen::Vector3d> WithoutLengthOutliers(const std::vector<Eigen::Vector3d>& vectors) {
  if (vectors.size() < 3) return vectors;
  std::vector<double> lengths;
  for (const Eigen::Vector3d& v : vectors) lengths.push_back(v.norm());
  const double median = Median(lengths);
  std::vector<double> deviations;
  for (double l : lengths) deviations.push_back(std::abs(l - median));
  const double limit = kOutlierMads * 1.4826 * Median(deviations);
  if (!(limit > 0.0)) return vectors;
  std::vector<Eigen::Vector3d> kept;
  for (size_t i = 0; i < vectors.size(); ++i) {
    if (std::abs(lengths[i] - median) <= limit) kept.push_back(vectors[i]);
  }
  return kept;
}

// The spread of the bone lengths: a rigid bone's true length does not change, so its observed
// length varies only by the noise along the bone, (|b| − mean)² ≈ Σ_i u_i² s_i (u the bone's
// direction, s the noise variance of the bone vector along camera axis i). Calls
// visit(u², (|b| − mean)²) for every sample.
template <typename Visit>
void ForEachLengthSpread(const std::vector<BoneSamples>& bones, Visit visit) {
  for (const BoneSamples& bone : bones) {
    if (bone.vectors.size() < 2) continue;
    double mean_length = 0.0;
    for (const Eigen::Vector3d& v : bone.vectors) mean_length += v.norm();
    mean_length /= static_cast<double>(bone.vectors.size());
    for (const Eigen::Vector3d& v : bone.vectors) {
      visit(Eigen::Vector3d(v.normalized().cwiseAbs2()), std::pow(v.norm() - mean_length, 2));
    }
  }
}

// s = (s_x, s_y, s_z) by least squares over all bones and frames (one noise level for all of
// them), s >= 0 (the best of the feasible subsets of free axes: three unknowns).
Eigen::Vector3d BoneNoiseVariance(const std::vector<BoneSamples>& bones) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double yy = 0.0;
  ForEachLengthSpread(bones, [&](const Eigen::Vector3d& a, double y) {
    normal += a * a.transpose();
    rhs += a * y;
    yy += y * y;
  });
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_residual = yy;
  for (int subset = 1; subset < 8; ++subset) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      if (!(subset & (1 << i))) continue;
      b(i) = rhs(i);
      for (int k = 0; k < 3; ++k) {
        if (subset & (1 << k)) m(i, k) = normal(i, k);
      }
    }
    Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
    if (!lu.isInvertible()) continue;
    const Eigen::Vector3d s = lu.solve(b);
    if ((s.array() < 0.0).any()) continue;
    const double residual = yy - 2.0 * s.dot(rhs) + s.dot(normal * s);
    if (residual < best_residual) {
      best_residual = residual;
      best = s;
    }
  }
  return best;
}

// λ·s with λ >= 0 fitted to these vectors' length spread: for vectors whose directions do not
// sample every axis (a group's spokes: the spine is vertical, the hips horizontal, none along the
// view), the noise is taken to have the bones' anisotropy `s` and only its level is fitted.
Eigen::Vector3d ScaledNoiseVariance(const std::vector<BoneSamples>& vectors, const Eigen::Vector3d& s) {
  double ab = 0.0, aa = 0.0;
  ForEachLengthSpread(vectors, [&](const Eigen::Vector3d& a, double y) {
    ab += a.dot(s) * y;
    aa += a.dot(s) * a.dot(s);
  });
  if (!(aa > 0.0)) return Eigen::Vector3d::Zero();
  return std::max(ab / aa, 0.0) * s;
}

// |v|² from noisy observations v + n: E|v + n|² = |v|² + tr Σ_n whatever v's direction, so the mean
// squared length (without length outliers) less the noise variance is unbiased for a turning bone.
double DebiasedSquaredLength(const std::vector<Eigen::Vector3d>& vectors, double noise_variance) {
  const std::vector<Eigen::Vector3d> kept = WithoutLengthOutliers(vectors);
  double mean_squared = 0.0;
  for (const Eigen::Vector3d& v : kept) mean_squared += v.squaredNorm();
  return mean_squared / static_cast<double>(kept.size()) - noise_variance;
}

// A rigid group's shape (its joint and `count` children, frames where all are seen) from the
// debiased squared distances of all its point pairs: classical multidimensional scaling about the
// joint gives the children's offsets up to an orthogonal map, which is the one (reflection allowed)
// that best matches `oriented` (the Kabsch mean, whose orientation and handedness are the base's).
// Averaging Kabsch-rotated frames alone is biased towards the base's shape: each frame's rotation
// partly absorbs the noise that makes it look like the base. The noise of the joint-to-child
// vectors is estimated from their own length spread (ScaledNoiseVariance), since the group's joint
// may be the root, which root-relative P^L has without noise; child-to-child vectors have a bone's.
// With more than three children (a hand and its fingers) the offsets span at most three
// dimensions: the three largest eigenvalues are kept.
std::vector<Eigen::Vector3d> GroupShapeFromDistances(
    const std::vector<std::vector<Eigen::Vector3d>>& points, int count,
    const Eigen::Vector3d& bone_noise_variance, const std::vector<Eigen::Vector3d>& oriented) {
  std::vector<BoneSamples> spokes(count);
  for (int k = 0; k < count; ++k) {
    for (const auto& frame : points) spokes[k].vectors.push_back(frame[k + 1] - frame[0]);
    spokes[k].vectors = WithoutLengthOutliers(spokes[k].vectors);
  }
  const double spoke_noise_variance = ScaledNoiseVariance(spokes, bone_noise_variance).sum();
  Eigen::MatrixXd squared = Eigen::MatrixXd::Zero(count + 1, count + 1);
  for (int a = 0; a <= count; ++a) {
    for (int b = a + 1; b <= count; ++b) {
      std::vector<Eigen::Vector3d> differences;
      for (const auto& frame : points) differences.push_back(frame[b] - frame[a]);
      const double noise = a == 0 ? spoke_noise_variance : bone_noise_variance.sum();
      squared(a, b) = squared(b, a) = std::max(DebiasedSquaredLength(differences, noise), 1.0);
    }
  }
  // Gram matrix of the children's offsets from the joint (point 0).
  Eigen::MatrixXd gram(count, count);
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < count; ++b) {
      gram(a, b) = 0.5 * (squared(0, a + 1) + squared(0, b + 1) - squared(a + 1, b + 1));
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(count, 3);  // Rows: the children's offsets.
  const int rank = std::min(count, 3);  // Eigenvalues ascend: the largest are the last.
  x.leftCols(rank) = eigen.eigenvectors().rightCols(rank) *
                     eigen.eigenvalues().tail(rank).cwiseMax(0.0).cwiseSqrt().asDiagonal();
  Eigen::MatrixXd target(count, 3);
  for (int k = 0; k < count; ++k) target.row(k) = oriented[k].transpose();
  const Eigen::Matrix3d h = x.transpose() * target;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::MatrixXd turned = x * svd.matrixU() * svd.matrixV().transpose();
  std::vector<Eigen::Vector3d> shape(count);
  for (int k = 0; k < count; ++k) shape[k] = turned.row(k).transpose();
  return shape;
}

}  // namespace

void SkeletonCalibrator::Add(std::span<const Eigen::Vector3d> joints_mm,
                             std::span<const bool> present) {
  const size_t n = static_cast<size_t>(base_.num_joints());
  CHECK(joints_mm.size() == n && present.size() == n)
      << "SkeletonCalibrator::Add: a frame not sized by the skeleton's topology";
  frames_.push_back({{joints_mm.begin(), joints_mm.end()}, {present.begin(), present.end()}});
}

StatusOr<Skeleton> SkeletonCalibrator::Build() const {
  if (frames_.empty()) return FailedPreconditionError("skeleton calibration saw no frames");
  const SkeletonTopology& topology = base_.topology();
  std::vector<Eigen::Vector3d> offsets = base_.rest_offsets();

  // One-child bones: E|b + n|² = |b|² + tr Σ_n for any rotation of b, so the mean squared length
  // less the noise variance is unbiased, however fast the bone turns.
  std::vector<BoneSamples> bones;
  for (int j = 0; j < topology.num_joints(); ++j) {
    if (topology.children(j).size() != 1) continue;
    BoneSamples bone{.child = topology.children(j)[0], .vectors = {}};
    for (const Frame& frame : frames_) {
      if (frame.present[j] && frame.present[bone.child]) {
        bone.vectors.push_back(frame.joints_mm[bone.child] - frame.joints_mm[j]);
      }
    }
    bone.vectors = WithoutLengthOutliers(bone.vectors);  // For the noise fit.
    if (!bone.vectors.empty()) bones.push_back(std::move(bone));
  }
  const Eigen::Vector3d bone_noise_variance = BoneNoiseVariance(bones);
  for (const BoneSamples& bone : bones) {
    const double squared = DebiasedSquaredLength(bone.vectors, bone_noise_variance.sum());
    if (squared > 1.0) offsets[bone.child] = base_.rest_offset(bone.child).normalized() * std::sqrt(squared);
  }

  for (int j = 0; j < topology.num_joints(); ++j) {
    const std::vector<int>& children = topology.children(j);
    const int num_children = static_cast<int>(children.size());
    if (num_children < 2) continue;
    // A rigid group: only frames where all of it is seen.
    std::vector<Eigen::Vector3d> sum(num_children, Eigen::Vector3d::Zero());
    int count = 0;
    std::vector<std::vector<Eigen::Vector3d>> points;  // The joint, then its children.
    for (const Frame& frame : frames_) {
      bool complete = frame.present[j];
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      for (const int c : children) {
        complete = complete && frame.present[c];
        if (complete) h += (frame.joints_mm[c] - frame.joints_mm[j]) * base_.rest_offset(c).transpose();
      }
      if (!complete) continue;
      // The rotation R minimising sum |R q_c - o_c|^2 (q observed, o rest), H = sum q_c o_c^T.
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
      d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
      const Eigen::Matrix3d rest_from_observed = svd.matrixV() * d * svd.matrixU().transpose();
      for (int k = 0; k < num_children; ++k) {
        const int c = children[k];
        sum[k] += rest_from_observed * (frame.joints_mm[c] - frame.joints_mm[j]);
      }
      ++count;
      std::vector<Eigen::Vector3d>& p = points.emplace_back(num_children + 1);
      p[0] = frame.joints_mm[j];
      for (int k = 0; k < num_children; ++k) p[k + 1] = frame.joints_mm[children[k]];
    }
    if (count == 0) continue;
    std::vector<Eigen::Vector3d> kabsch_mean(num_children);
    for (int k = 0; k < num_children; ++k) kabsch_mean[k] = sum[k] / count;
    const std::vector<Eigen::Vector3d> shape =
        GroupShapeFromDistances(points, num_children, bone_noise_variance, kabsch_mean);
    for (int k = 0; k < num_children; ++k) offsets[children[k]] = shape[k];
  }
  return base_.WithRestOffsets(std::move(offsets));
}

}  // namespace vnect
