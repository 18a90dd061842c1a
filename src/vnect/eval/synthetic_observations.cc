#include "vnect/eval/synthetic_observations.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "vnect/eval/mocap_floor.h"
#include "vnect/eval/stature.h"

namespace vnect {
namespace {

bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
bool Probability(double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }

// One frame's random draws for one joint, always drawn in full and in this order, so that the
// same seed gives the same noise whatever the rates are (raising outlier_rate adds outliers but
// does not reshuffle the Gaussian noise of the other joints).
struct JointDraws {
  Eigen::Vector2d gauss_2d;
  Eigen::Vector3d gauss_3d;
  double outlier_u, missing_u, confidence_u;
  double outlier_angle_rad, outlier_px_u;
  Eigen::Vector3d outlier_dir_3d;
  double outlier_mm_u;
};

JointDraws Draw(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  JointDraws d;
  d.gauss_2d = {normal(rng), normal(rng)};
  d.gauss_3d = {normal(rng), normal(rng), normal(rng)};
  d.outlier_u = uniform(rng);
  d.missing_u = uniform(rng);
  d.confidence_u = uniform(rng);
  d.outlier_angle_rad = 2.0 * M_PI * uniform(rng);
  d.outlier_px_u = uniform(rng);
  d.outlier_dir_3d = {normal(rng), normal(rng), normal(rng)};
  d.outlier_mm_u = uniform(rng);
  return d;
}

// The left/right pairs a swap exchanges: a leg below the hip, an arm below the shoulder.
struct LimbPair {
  std::array<Joint, 3> right, left;
};
constexpr std::array<LimbPair, 2> kSwapPairs = {{
    {{kRightKnee, kRightAnkle, kRightToe}, {kLeftKnee, kLeftAnkle, kLeftToe}},
    {{kRightElbow, kRightWrist, kRightHand}, {kLeftElbow, kLeftWrist, kLeftHand}},
}};

// Swaps draw from their own stream (seeded from the seed and this tag), one uniform per pair and
// frame, so that they do not move the draws of the joints' noise above.
constexpr uint64_t kSwapStreamTag = 0x5357'4150;  // "SWAP".

// An event that, once started, lasts `run_frames` frames (overlapping runs merge). It starts in
// a frame with probability 1 − (1 − rate)^(1/run_frames), so that a frame is inside a run (one
// started in the last run_frames frames) with probability `rate`: the rate keeps its meaning
// whatever the run length, and a run of 1 is the plain per-frame event (start probability = rate
// exactly, so the uniform draws decide as they always have).
class RunEvent {
 public:
  RunEvent(double rate, int run_frames)
      : start_probability_(run_frames == 1 ? rate
                                           : 1.0 - std::pow(1.0 - rate, 1.0 / run_frames)),
        run_frames_(run_frames) {}

  // Whether frame k is inside a run, given the frame's uniform draw u in [0, 1).
  bool Active(int64_t k, double u) {
    if (u < start_probability_) until_ = std::max(until_, k + run_frames_);
    return k < until_;
  }

 private:
  double start_probability_;
  int run_frames_;
  int64_t until_ = 0;  // First frame after the current run.
};

}  // namespace

std::span<const NamedSynthNoise> SynthNoiseSettings() {
  static const std::vector<NamedSynthNoise> settings = [] {
    const SynthNoiseOptions base;
    // Every noise level (σs, outlier and missing rates) times `factor`.
    const auto scaled = [&base](double factor) {
      SynthNoiseOptions o = base;
      o.keypoint_sigma_px *= factor;
      o.joint_sigma_xy_mm *= factor;
      o.joint_sigma_z_mm *= factor;
      o.outlier_rate *= factor;
      o.missing_rate *= factor;
      return o;
    };
    SynthNoiseOptions correlated = base;
    correlated.temporal_correlation = 0.9;
    SynthNoiseOptions outliers = base;
    outliers.outlier_rate = 0.10;
    outliers.swap_rate = 0.05;
    outliers.swap_run_frames = 3;
    SynthNoiseOptions small = base, large = base;
    small.p_l_scale = 0.9;
    large.p_l_scale = 1.1;
    SynthNoiseOptions missing = base;
    missing.missing_rate = 0.10;
    missing.missing_run_frames = 8;
    return std::vector<NamedSynthNoise>{
        {"default", "the documented defaults", base},
        {"half", "every σ and rate ×0.5 (2 px, 12.5/25 mm, 1.5 % outliers, 1 % missing)",
         scaled(0.5)},
        {"double", "every σ and rate ×2 (8 px, 50/100 mm, 6 % outliers, 4 % missing)",
         scaled(2.0)},
        {"correlated", "AR(1) correlation 0.9 instead of 0.5 (slowly drifting errors)",
         correlated},
        {"outliers", "10 % outliers; legs and arms each swapped in 5 % of frames, runs of 3",
         outliers},
        {"scale-0.9", "P^L 10 % too small", small},
        {"scale-1.1", "P^L 10 % too large", large},
        {"missing", "10 % of joints missing, in runs of 8 frames (occlusion)", missing},
    };
  }();
  return settings;
}

StatusOr<SynthNoiseOptions> SynthNoiseByName(std::string_view name) {
  std::string names;
  for (const NamedSynthNoise& setting : SynthNoiseSettings()) {
    if (setting.name == name) return setting.options;
    names += (names.empty() ? "" : ", ") + std::string(setting.name);
  }
  return NotFoundError("no noise setting '" + std::string(name) + "' (there are: " + names + ")");
}

Status SynthCameraOptions::Validate() const {
  if (!(vertical_fov_deg > 0 && vertical_fov_deg < 180)) {
    return InvalidArgumentError("vertical field of view must be in (0, 180) degrees, got " +
                                std::to_string(vertical_fov_deg));
  }
  if (width <= 0 || height <= 0) {
    return InvalidArgumentError("image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!std::isfinite(azimuth_deg)) return InvalidArgumentError("azimuth must be finite");
  if (!(margin_fraction >= 0 && margin_fraction < 0.5)) {
    return InvalidArgumentError("margin fraction must be in [0, 0.5)");
  }
  return OkStatus();
}

Status SynthNoiseOptions::Validate() const {
  if (!NonNegative(keypoint_sigma_px) || !NonNegative(joint_sigma_xy_mm) ||
      !NonNegative(joint_sigma_z_mm)) {
    return InvalidArgumentError("noise σ values must be finite and >= 0");
  }
  if (!(temporal_correlation >= 0 && temporal_correlation < 1)) {
    return InvalidArgumentError("temporal correlation must be in [0, 1), got " +
                                std::to_string(temporal_correlation));
  }
  if (!Probability(outlier_rate) || !Probability(missing_rate)) {
    return InvalidArgumentError("outlier and missing rates must be in [0, 1]");
  }
  if (missing_run_frames < 1 || swap_run_frames < 1) {
    return InvalidArgumentError("missing and swap run lengths must be >= 1 frame");
  }
  if (!Probability(swap_rate)) return InvalidArgumentError("swap rate must be in [0, 1]");
  if (!(p_l_scale >= 0.5 && p_l_scale <= 2.0)) {
    return InvalidArgumentError("P^L scale must be in [0.5, 2], got " + std::to_string(p_l_scale));
  }
  if (!NonNegative(outlier_min_px) || !(outlier_max_px >= outlier_min_px) ||
      !NonNegative(outlier_min_mm) || !(outlier_max_mm >= outlier_min_mm)) {
    return InvalidArgumentError("outlier displacement ranges must satisfy 0 <= min <= max");
  }
  return OkStatus();
}

Status SynthOptions::Validate() const {
  VNECT_RETURN_IF_ERROR(camera.Validate());
  VNECT_RETURN_IF_ERROR(noise.Validate());
  if (!NonNegative(fps)) return InvalidArgumentError("fps must be >= 0 (0 = the clip's rate)");
  return OkStatus();
}

StatusOr<CameraPlacement> PlaceCamera(const std::vector<Joints3D>& frames_world_mm,
                                      const PinholeCamera& camera,
                                      const SynthCameraOptions& options) {
  if (frames_world_mm.empty()) return InvalidArgumentError("the clip has no frames");
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  // The person faces (left hip − right hip) × up in a right-handed Y-up world.
  const Joints3D& first = frames_world_mm.front();
  Eigen::Vector3d facing = (first[kLeftHip] - first[kRightHip]).cross(up);
  facing.y() = 0.0;
  facing = facing.norm() > 1e-6 ? facing.normalized() : Eigen::Vector3d::UnitZ();
  facing = Eigen::AngleAxisd(options.azimuth_deg * M_PI / 180.0, up) * facing;

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Joints3D& p : frames_world_mm) {
    for (const Eigen::Vector3d& x : p) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  const Eigen::Vector3d center = 0.5 * (lo + hi);

  // Camera axes (OpenCV): z along the view (towards the person), y down, x = y × z.
  const Eigen::Vector3d z_cam = -facing;
  const Eigen::Vector3d y_cam = -up;
  const Eigen::Vector3d x_cam = y_cam.cross(z_cam);
  CameraPlacement placement;
  placement.cam_from_world_rotation.row(0) = x_cam.transpose();
  placement.cam_from_world_rotation.row(1) = y_cam.transpose();
  placement.cam_from_world_rotation.row(2) = z_cam.transpose();

  // With the camera at center − d·z_cam, a point at (x, y, z0) relative to center in camera axes
  // has depth d + z0 and is inside the margin iff fx·|x| / (d + z0) <= cx − margin (and likewise
  // for y), so the smallest d is a maximum over all points.
  const double half_w = std::min(camera.cx(), camera.width() - camera.cx()) -
                        options.margin_fraction * camera.width();
  const double half_h = std::min(camera.cy(), camera.height() - camera.cy()) -
                        options.margin_fraction * camera.height();
  constexpr double kMinDepthMm = 500.0;  // Never closer than half a metre.
  double distance_mm = 0.0;
  for (const Joints3D& p : frames_world_mm) {
    for (const Eigen::Vector3d& x : p) {
      const Eigen::Vector3d rel = placement.cam_from_world_rotation * (x - center);
      distance_mm = std::max({distance_mm, kMinDepthMm - rel.z(),
                              camera.fx() * std::abs(rel.x()) / half_w - rel.z(),
                              camera.fy() * std::abs(rel.y()) / half_h - rel.z()});
    }
  }
  placement.camera_in_world_mm = center - distance_mm * z_cam;
  return placement;
}

StatusOr<SyntheticSequence> Synthesize(const MocapClip& clip, const SynthOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (clip.frames_mm.empty()) return InvalidArgumentError(clip.path + ": the clip has no frames");
  if (!(clip.frame_time_s > 0)) return InvalidArgumentError(clip.path + ": frame time must be > 0");
  VNECT_ASSIGN_OR_RETURN(PinholeCamera camera, PinholeCamera::FromVerticalFov(
                                                   options.camera.vertical_fov_deg,
                                                   options.camera.width, options.camera.height));
  VNECT_ASSIGN_OR_RETURN(const CameraPlacement placement,
                         PlaceCamera(clip.frames_mm, camera, options.camera));

  VNECT_ASSIGN_OR_RETURN(const double floor_y_mm, MocapFloorHeightMm(clip));
  const Eigen::Vector3d up_in_world = Eigen::Vector3d::UnitY();
  // World points at height floor_y_mm, p_cam = R (p_world − c): n = R·up, d = c_y − floor_y.
  GroundPlane floor;
  floor.normal = placement.cam_from_world_rotation * up_in_world;
  floor.offset_mm = placement.camera_in_world_mm.y() - floor_y_mm;

  const double clip_fps = 1.0 / clip.frame_time_s;
  const double fps = options.fps > 0 ? std::min(options.fps, clip_fps) : clip_fps;

  const SynthNoiseOptions& noise = options.noise;
  std::mt19937_64 rng(noise.seed);
  const double rho = noise.temporal_correlation;
  const double innovation = std::sqrt(1.0 - rho * rho);
  const Eigen::Vector3d sigma_3d(noise.joint_sigma_xy_mm, noise.joint_sigma_xy_mm,
                                 noise.joint_sigma_z_mm);
  std::array<Eigen::Vector2d, kNumJoints> error_2d;  // AR(1) states, px.
  std::array<Eigen::Vector3d, kNumJoints> error_3d;  // mm.
  std::vector<RunEvent> missing(kNumJoints, RunEvent(noise.missing_rate, noise.missing_run_frames));
  std::seed_seq swap_seed{noise.seed, kSwapStreamTag};
  std::mt19937_64 swap_rng(swap_seed);
  std::uniform_real_distribution<double> swap_uniform;
  std::vector<RunEvent> swaps(kSwapPairs.size(), RunEvent(noise.swap_rate, noise.swap_run_frames));

  SyntheticSequence out{camera, fps, {}, {}, floor, floor_y_mm, 0.0};
  for (int64_t k = 0;; ++k) {
    const int64_t source = std::llround(static_cast<double>(k) * clip_fps / fps);
    if (source >= static_cast<int64_t>(clip.frames_mm.size())) break;
    const int64_t timestamp_us =
        std::llround(static_cast<double>(source) * clip.frame_time_s * 1e6);

    SkeletonPose truth;
    truth.frame = k;
    truth.timestamp_us = timestamp_us;
    truth.state = TrackingState::kTracked;
    for (int j = 0; j < kNumJoints; ++j) {
      truth.joints_3d_global_mm[j] = placement.cam_from_world_rotation *
                                     (clip.frames_mm[source][j] - placement.camera_in_world_mm);
    }
    truth.root_mm = truth.joints_3d_global_mm[kRootJoint];
    truth.ground = GroundEstimate{GroundState::kGiven, floor};
    for (int j = 0; j < kNumJoints; ++j) {
      truth.joints_3d_mm[j] = truth.joints_3d_global_mm[j] - truth.root_mm;
      truth.joint_rotations[j].setIdentity();
    }

    Observation obs;
    obs.frame = k;
    obs.timestamp_us = timestamp_us;
    obs.image_size = {camera.width(), camera.height()};
    for (int j = 0; j < kNumJoints; ++j) {
      const JointDraws d = Draw(rng);
      if (k == 0) {
        error_2d[j] = noise.keypoint_sigma_px * d.gauss_2d;
        error_3d[j] = sigma_3d.cwiseProduct(d.gauss_3d);
      } else {
        error_2d[j] = rho * error_2d[j] + innovation * noise.keypoint_sigma_px * d.gauss_2d;
        error_3d[j] = rho * error_3d[j] + innovation * sigma_3d.cwiseProduct(d.gauss_3d);
      }
      Keypoint2D& kp = obs.keypoints_2d[j];
      Eigen::Vector3d& p3 = obs.joints_3d_mm[j];
      if (missing[j].Active(k, d.missing_u)) {
        kp = {Eigen::Vector2d::Zero(), 0.0};
        p3.setZero();
        continue;
      }
      kp.px = camera.Project(truth.joints_3d_global_mm[j]) + error_2d[j];
      p3 = noise.p_l_scale * truth.joints_3d_mm[j] + error_3d[j];
      kp.confidence = 0.7 + 0.3 * d.confidence_u;
      if (d.outlier_u < noise.outlier_rate) {
        const double px =
            noise.outlier_min_px + (noise.outlier_max_px - noise.outlier_min_px) * d.outlier_px_u;
        kp.px += px * Eigen::Vector2d(std::cos(d.outlier_angle_rad), std::sin(d.outlier_angle_rad));
        const double mm =
            noise.outlier_min_mm + (noise.outlier_max_mm - noise.outlier_min_mm) * d.outlier_mm_u;
        const Eigen::Vector3d dir = d.outlier_dir_3d.norm() > 1e-9 ? d.outlier_dir_3d.normalized()
                                                                   : Eigen::Vector3d::UnitX();
        p3 += mm * dir;
        kp.confidence = 0.2 + 0.4 * d.confidence_u;
      }
      if (j == kRootJoint) p3.setZero();  // P^L is root-relative by definition.
    }
    for (size_t pair = 0; pair < kSwapPairs.size(); ++pair) {
      if (!swaps[pair].Active(k, swap_uniform(swap_rng))) continue;
      for (size_t i = 0; i < kSwapPairs[pair].right.size(); ++i) {
        const Joint r = kSwapPairs[pair].right[i], l = kSwapPairs[pair].left[i];
        std::swap(obs.keypoints_2d[r], obs.keypoints_2d[l]);
        std::swap(obs.joints_3d_mm[r], obs.joints_3d_mm[l]);
      }
    }
    out.observations.push_back(obs);
    out.truth.push_back(truth);
  }
  std::vector<Joints3D> truth_root_relative;
  for (const SkeletonPose& pose : out.truth) truth_root_relative.push_back(pose.joints_3d_mm);
  VNECT_ASSIGN_OR_RETURN(out.stature_mm, StatureMm(truth_root_relative));
  return out;
}

}  // namespace vnect
