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
    if (up.norm() > 1.0) up_sum_ += up.normalized();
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

void GroundPlaneEstimator::Refit() {
  if (static_cast<int>(samples_.size()) < options_.min_provisional_samples) return;
  const bool hold_tilt = estimated_normal_.has_value() && options_.estimated_prior_variance_mm2 > 0.0;
  const Eigen::Vector3d prior = hold_tilt ? *estimated_normal_ : UpPrior();
  const double prior_variance_mm2 =
      hold_tilt ? options_.estimated_prior_variance_mm2 : options_.prior_variance_mm2;
  Eigen::Vector3d normal = estimate_.plane.has_value() ? estimate_.plane->normal : prior;
  // Start from the current plane; the first time, at the samples' median height (most candidates
  // are planted feet). Refits start from the plane found so far, so that feet planted on a box or a
  // step for a while (another level) are outliers instead of pulling the floor up to them.
  double offset = 0.0;
  if (estimate_.plane.has_value()) {
    offset = estimate_.plane->offset_mm;
  } else {
    std::vector<double> heights;
    heights.reserve(samples_.size());
    for (const Eigen::Vector3d& s : samples_) heights.push_back(normal.dot(s));
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    offset = -heights[heights.size() / 2];
  }
  const Eigen::Matrix3d prior_term =
      prior_variance_mm2 * (Eigen::Matrix3d::Identity() - prior * prior.transpose());
  for (int iteration = 0; iteration < 4; ++iteration) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int count = 0;
    for (const Eigen::Vector3d& s : samples_) {
      if (std::abs(normal.dot(s) + offset) > options_.inlier_distance_mm) continue;
      sum += s;
      outer += s * s.transpose();
      ++count;
    }
    if (count < options_.min_provisional_samples) return;
    const Eigen::Vector3d centre = sum / count;
    const Eigen::Matrix3d scatter = outer / count - centre * centre.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter + prior_term);
    normal = eigen.eigenvectors().col(0);  // Smallest eigenvalue first.
    if (normal.dot(prior) < 0.0) normal = -normal;
    offset = -normal.dot(centre);
  }
  estimate_.plane = GroundPlane{normal, offset};
  const double seen_s = (last_timestamp_us_ - first_sample_us_) * 1e-6;
  if (total_samples_ >= options_.min_samples && seen_s >= options_.min_duration_s) {
    estimate_.state = GroundState::kEstimated;
    if (!estimated_normal_.has_value()) estimated_normal_ = normal;
  }
}

}  // namespace vnect
