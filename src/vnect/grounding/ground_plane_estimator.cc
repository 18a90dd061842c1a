#include "vnect/grounding/ground_plane_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <glog/logging.h>

namespace vnect {
namespace {

// A leg counts as straight (for the up prior) when thigh and shank are within this angle.
constexpr double kStraightLegMaxAngleRad = 20.0 * M_PI / 180.0;
// ... and its neck-over-ankles direction counts only within this angle of the image's up (−y):
// a camera is not rolled or pitched further than that, and a straight-legged body beyond it is
// upside down or lying (a cartwheel's single inverted frame made the up prior, and with it the
// floor, point 128° away on 005_06).
constexpr double kMaxUpFromImageUpRad = 50.0 * M_PI / 180.0;

bool LegStraight(const Joints3D& p, Joint hip, Joint knee, Joint ankle) {
  const Eigen::Vector3d thigh = p[knee] - p[hip], shank = p[ankle] - p[knee];
  if (thigh.norm() < 1.0 || shank.norm() < 1.0) return false;
  const double cosine = thigh.normalized().dot(shank.normalized());
  return cosine > std::cos(kStraightLegMaxAngleRad);
}

}  // namespace

Status GroundPlaneEstimatorOptions::Validate() const {
  for (double v : {still_speed_mm_per_s, lowest_margin_mm, inlier_distance_mm, prior_variance_mm2}) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      return InvalidArgumentError("ground plane speeds, distances and the prior variance must be > 0");
    }
  }
  if (!(estimated_prior_variance_mm2 >= 0.0) || !std::isfinite(estimated_prior_variance_mm2)) {
    return InvalidArgumentError("ground plane estimated_prior_variance_mm2 must be >= 0");
  }
  if (!(min_duration_s >= 0.0)) return InvalidArgumentError("ground plane min_duration_s must be >= 0");
  if (min_provisional_samples < 3 || min_samples < min_provisional_samples) {
    return InvalidArgumentError("ground plane needs 3 <= min_provisional_samples <= min_samples");
  }
  if (max_samples < 2 * min_samples) {
    return InvalidArgumentError("ground plane max_samples must be >= 2 * min_samples");
  }
  if (refit_interval < 1) return InvalidArgumentError("ground plane refit_interval must be >= 1");
  if (!(refit_support_ratio >= 1.0) || !std::isfinite(refit_support_ratio)) {
    return InvalidArgumentError("ground plane refit_support_ratio must be >= 1");
  }
  return OkStatus();
}

GroundPlaneEstimator::GroundPlaneEstimator(const GroundPlaneEstimatorOptions& options)
    : options_(options) {
  CHECK(options.Validate().ok()) << options.Validate().ToString();
}

void GroundPlaneEstimator::Reset() {
  samples_.clear();
  total_samples_ = 0;
  up_sum_.setZero();
  has_first_sample_ = false;
  frames_since_fit_ = 0;
  estimate_ = GroundEstimate();
  estimated_normal_.reset();
}

Eigen::Vector3d GroundPlaneEstimator::UpPrior() const {
  if (up_sum_.norm() < 1e-9) return -Eigen::Vector3d::UnitY();
  return up_sum_.normalized();
}

void GroundPlaneEstimator::Add(const Joints3D& pose_in_cam,
                               const std::array<double, kNumFootPoints>& speed_mm_per_s,
                               int64_t timestamp_us) {
  last_timestamp_us_ = timestamp_us;
  if (LegStraight(pose_in_cam, kRightHip, kRightKnee, kRightAnkle) &&
      LegStraight(pose_in_cam, kLeftHip, kLeftKnee, kLeftAnkle)) {
    const Eigen::Vector3d ankles = 0.5 * (pose_in_cam[kRightAnkle] + pose_in_cam[kLeftAnkle]);
    const Eigen::Vector3d up = pose_in_cam[kNeck] - ankles;
    if (up.norm() > 1.0 && -up.normalized().y() > std::cos(kMaxUpFromImageUpRad)) {
      up_sum_ += up.normalized();
    }
  }

  const Eigen::Vector3d up = estimate_.plane.has_value() ? estimate_.plane->normal : UpPrior();
  double lowest = std::numeric_limits<double>::infinity();
  for (int i : kToeFootPoints) lowest = std::min(lowest, up.dot(pose_in_cam[kFootJoints[i]]));
  for (int i : kToeFootPoints) {
    const Eigen::Vector3d& toe = pose_in_cam[kFootJoints[i]];
    // Only a still toe near the lower one: a still foot held in the air is no floor.
    if (!(speed_mm_per_s[i] < options_.still_speed_mm_per_s)) continue;
    if (up.dot(toe) > lowest + options_.lowest_margin_mm) continue;
    samples_.push_back(toe);
    ++total_samples_;
    if (!has_first_sample_) {
      has_first_sample_ = true;
      first_sample_us_ = timestamp_us;
    }
  }
  if (static_cast<int>(samples_.size()) > options_.max_samples) {
    // Thin the older half: every other of its samples goes, so old evidence keeps some weight.
    const size_t half = samples_.size() / 2;
    size_t kept = 0;
    for (size_t i = 0; i < half; i += 2) samples_[kept++] = samples_[i];
    for (size_t i = half; i < samples_.size(); ++i) samples_[kept++] = samples_[i];
    samples_.resize(kept);
  }
  if (++frames_since_fit_ >= options_.refit_interval) {
    frames_since_fit_ = 0;
    Refit();
  }
}

std::optional<GroundPlane> GroundPlaneEstimator::FitFrom(GroundPlane plane,
                                                         const Eigen::Vector3d& prior,
                                                         double prior_variance_mm2) const {
  const Eigen::Matrix3d prior_term =
      prior_variance_mm2 * (Eigen::Matrix3d::Identity() - prior * prior.transpose());
  for (int iteration = 0; iteration < 4; ++iteration) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int count = 0;
    for (const Eigen::Vector3d& s : samples_) {
      if (std::abs(plane.normal.dot(s) + plane.offset_mm) > options_.inlier_distance_mm) continue;
      sum += s;
      outer += s * s.transpose();
      ++count;
    }
    if (count < options_.min_provisional_samples) return std::nullopt;
    const Eigen::Vector3d centre = sum / count;
    const Eigen::Matrix3d scatter = outer / count - centre * centre.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter + prior_term);
    plane.normal = eigen.eigenvectors().col(0);  // Smallest eigenvalue first.
    if (plane.normal.dot(prior) < 0.0) plane.normal = -plane.normal;
    plane.offset_mm = -plane.normal.dot(centre);
  }
  return plane;
}

std::optional<GroundPlane> GroundPlaneEstimator::FitFromPrior(const Eigen::Vector3d& prior,
                                                              double prior_variance_mm2) const {
  // At the samples' median height along the prior: most candidates are planted feet.
  std::vector<double> heights;
  heights.reserve(samples_.size());
  for (const Eigen::Vector3d& s : samples_) heights.push_back(prior.dot(s));
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  return FitFrom(GroundPlane{prior, -heights[heights.size() / 2]}, prior, prior_variance_mm2);
}

bool GroundPlaneEstimator::Refines(const GroundPlane& candidate, const GroundPlane& current) const {
  int current_inliers = 0, kept = 0, candidate_inliers = 0;
  for (const Eigen::Vector3d& s : samples_) {
    const bool in_candidate =
        std::abs(candidate.normal.dot(s) + candidate.offset_mm) <= options_.inlier_distance_mm;
    candidate_inliers += in_candidate;
    if (std::abs(current.normal.dot(s) + current.offset_mm) <= options_.inlier_distance_mm) {
      ++current_inliers;
      kept += in_candidate;
    }
  }
  return candidate_inliers >= options_.refit_support_ratio * current_inliers &&
         kept >= 0.5 * current_inliers;
}

void GroundPlaneEstimator::Refit() {
  if (static_cast<int>(samples_.size()) < options_.min_provisional_samples) return;
  const bool hold_tilt = estimated_normal_.has_value() && options_.estimated_prior_variance_mm2 > 0.0;
  const Eigen::Vector3d prior = hold_tilt ? *estimated_normal_ : UpPrior();
  const double prior_variance_mm2 =
      hold_tilt ? options_.estimated_prior_variance_mm2 : options_.prior_variance_mm2;
  std::optional<GroundPlane> plane;
  if (!estimate_.plane.has_value()) {
    plane = FitFromPrior(prior, prior_variance_mm2);
  } else {
    // Refits start from the plane found so far, so that feet planted on a box or a step for a
    // while (another level) are outliers instead of pulling the floor up to them. But a first
    // plane tilted by a few degrees (toes wandering along their viewing rays while the person
    // stood far away) gates out, as outliers, the samples that would correct it once the person
    // has walked a metre: on a slow walk towards the camera (05_01_walk at the `half` noise) it
    // explained 84 of 995 samples and stood 40 cm above the true floor 2 m from the camera. So
    // the plane fitted afresh from the prior replaces it when it explains clearly more samples
    // and at least half of those the current plane explains (a refinement, not another level).
    plane = FitFrom(*estimate_.plane, prior, prior_variance_mm2);
    const std::optional<GroundPlane> afresh = FitFromPrior(prior, prior_variance_mm2);
    if (afresh.has_value() && (!plane.has_value() || Refines(*afresh, *plane))) plane = afresh;
  }
  if (!plane.has_value()) return;
  estimate_.plane = plane;
  const double seen_s = (last_timestamp_us_ - first_sample_us_) * 1e-6;
  if (total_samples_ >= options_.min_samples && seen_s >= options_.min_duration_s) {
    estimate_.state = GroundState::kEstimated;
    if (!estimated_normal_.has_value()) estimated_normal_ = plane->normal;
  }
}

}  // namespace vnect
