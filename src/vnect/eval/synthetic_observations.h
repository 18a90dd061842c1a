#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "vnect/core/ground.h"
#include "vnect/core/observation.h"
#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/geometry/camera.h"
#include "vnect/io/mocap_clip.h"

namespace vnect {

// The virtual camera of `vnect synth`: a pinhole with the paper's default field of view, on a
// horizontal optical axis through the centre of the clip's bounding box, in front of the person
// (as they face in the first frame), as close as it can be while every joint of every frame
// stays inside the image margin.
struct SynthCameraOptions {
  double vertical_fov_deg = PinholeCamera::kDefaultVerticalFovDeg;  // (0, 180).
  int width = 1280;                                                 // Image size, pixels.
  int height = 720;
  double azimuth_deg = 0.0;       // Camera position around the person; 0 = in front, 90 = left.
  double margin_fraction = 0.05;  // Keep every joint this fraction of the image size inside.

  Status Validate() const;
};

// The noise that turns exact projections into what a per-frame CNN gives. Defaults, and why:
// * 2D: a heatmap CNN at stride 8 on a 368 px crop of a 300–500 px tall person is good to a few
//   pixels (quantisation alone is ~2–3 px): σ = 4 px per axis.
// * 3D (root-relative, camera-aligned): VNect's P^L has ~80–120 mm MPJPE on MPI-INF-3DHP and most
//   of its error along the viewing ray (monocular depth ambiguity): σ = 25 mm in x and y, 50 mm
//   in z (≈ 60 mm mean error per joint before outliers).
// * Errors of a CNN on consecutive video frames are correlated (similar images give similar
//   errors): each Gaussian term is an AR(1) process with correlation 0.5 from frame to frame and
//   the stationary σ above.
// * Gross outliers (a joint detected on the wrong limb or on the background), 3 % of joints per
//   frame: 2D moved 40–120 px and 3D 150–400 mm in a uniformly random direction, confidence
//   drawn from [0.2, 0.6].
// * Missing joints (occlusion, out of the crop), 2 % of joints per frame: confidence 0; their
//   numbers are written as 0 and carry no information. The pelvis's 3D stays 0 (root-relative).
// * Confidence of a normal joint: uniform in [0.7, 1.0].
// Off by default (the settings of SynthNoiseSettings() turn them on):
// * Missing joints in runs (occlusion lasts): a missing joint stays missing for
//   missing_run_frames frames; missing_rate stays the fraction of joint-frames missing.
// * A systematic scale error of P^L: real networks' root-relative 3D is too small or too large
//   for a person unlike their training subjects (height-normalised training data, §4.1).
// * Left/right swaps: in a frame, the observed 2D, 3D and confidence of a left/right limb pair
//   (the legs below the hips: knee, ankle, toe; the arms below the shoulders: elbow, wrist, hand)
//   are exchanged, as networks confuse the limbs of a person seen from the side. The hips and
//   shoulders stay: the torso anchors the network's left and right.
struct SynthNoiseOptions {
  double keypoint_sigma_px = 4.0;     // 2D Gaussian σ per axis, px; >= 0.
  double joint_sigma_xy_mm = 25.0;    // 3D Gaussian σ along camera x and y, mm; >= 0.
  double joint_sigma_z_mm = 50.0;     // 3D Gaussian σ along camera z (depth), mm; >= 0.
  double temporal_correlation = 0.5;  // AR(1) coefficient of the Gaussian terms, [0, 1).
  double outlier_rate = 0.03;         // Probability per joint and frame, [0, 1].
  double outlier_min_px = 40.0, outlier_max_px = 120.0;   // 2D outlier displacement range.
  double outlier_min_mm = 150.0, outlier_max_mm = 400.0;  // 3D outlier displacement range.
  double missing_rate = 0.02;  // Fraction of joint-frames missing, [0, 1].
  int missing_run_frames = 1;  // Each missing joint stays missing this many frames, >= 1.
  double p_l_scale = 1.0;      // P^L multiplied by this before its noise, [0.5, 2].
  double swap_rate = 0.0;      // Fraction of frames with a pair swapped, per pair (legs, arms), [0, 1].
  int swap_run_frames = 1;     // Each swap lasts this many frames, >= 1.
  uint64_t seed = 1;           // Same seed, same options, same clip: same output.

  Status Validate() const;
};

// A named noise setting of `vnect synth --noise NAME` (docs/data_formats.md lists them): the
// evaluation holds the back end to all of them so that it is not tuned to one noise model.
struct NamedSynthNoise {
  std::string_view name;
  std::string_view description;  // One line: what differs from "default".
  SynthNoiseOptions options;     // Seed 1; callers set their own.
};

// Every named setting, "default" first.
std::span<const NamedSynthNoise> SynthNoiseSettings();
// The setting called `name`; NotFound lists the names.
StatusOr<SynthNoiseOptions> SynthNoiseByName(std::string_view name);

struct SynthOptions {
  SynthCameraOptions camera;
  SynthNoiseOptions noise;
  // Output rate, Hz; 0 = the clip's. A rate above the clip's is lowered to the clip's: frames are
  // taken from the clip (nearest frame to each output time), never interpolated, so the truth
  // stays exact mocap.
  double fps = 30.0;

  Status Validate() const;
};

struct SyntheticSequence {
  PinholeCamera camera;
  double fps = 0.0;                       // The output rate used.
  std::vector<Observation> observations;  // What `vnect fit` reads.
  // Exact poses: joints_3d_global_mm (camera space), root_mm, joints_3d_mm, ground (the true
  // floor, state "given"); rotations identity.
  std::vector<SkeletonPose> truth;
  GroundPlane floor_in_cam;  // The true floor (eval/mocap_floor.h) in camera space.
  double floor_in_world_y_mm = 0.0;  // The same floor as a height in the clip's Y-up world.
  double stature_mm = 0.0;  // The clip's stature (eval/stature.h): what --person-height-mm means.
};

// Places the camera for a clip (exposed for tests): camera space from the clip's world.
struct CameraPlacement {
  Eigen::Matrix3d cam_from_world_rotation;
  Eigen::Vector3d camera_in_world_mm;
};
StatusOr<CameraPlacement> PlaceCamera(const std::vector<Joints3D>& frames_world_mm,
                                      const PinholeCamera& camera,
                                      const SynthCameraOptions& options);

StatusOr<SyntheticSequence> Synthesize(const MocapClip& clip, const SynthOptions& options);

}  // namespace vnect
