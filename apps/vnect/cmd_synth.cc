// `vnect synth --bvh clip.bvh --out obs.jsonl --truth truth.jsonl`: turns real motion capture into
// what a per-frame CNN would give (docs/data_formats.md, "vnect synth").
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "command_registry.h"
#include "vnect/eval/synthetic_observations.h"
#include "vnect/io/atomic_output_file.h"
#include "vnect/io/mocap_clip.h"
#include "vnect/io/observation_jsonl.h"
#include "vnect/io/pose_jsonl.h"

namespace vnect::app {
namespace {

int Fail(const Status& status) {
  std::fprintf(stderr, "vnect synth: %s\n", status.ToString().c_str());
  return 1;
}

// Parses "1280x720".
bool ParseImageSize(const std::string& text, int* width, int* height) {
  char x = 0;
  char rest = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", width, &x, height, &rest) == 3 && x == 'x' &&
         *width > 0 && *height > 0;
}

int RunSynth(int argc, char** argv) {
  CLI::App app(
      "Make CNN-like observations (and the exact truth) from a BVH clip, seen by a virtual "
      "pinhole camera that keeps the whole person in view.");
  std::string bvh_path, out_path, truth_path, image_size = "1280x720";
  SynthOptions options;
  MocapClipOptions clip_options;
  double bvh_fps = 0.0;
  bool noise_free = false;
  app.add_option("--bvh", bvh_path, "input BVH clip")->required();
  app.add_option("--out", out_path, "observations to write (JSON Lines)")->required();
  app.add_option("--truth", truth_path, "exact poses to write (JSON Lines pose lines)")->required();
  app.add_option("--seed", options.noise.seed, "noise seed (same seed, same output)")
      ->capture_default_str();
  app.add_option("--fov-deg", options.camera.vertical_fov_deg, "vertical field of view, degrees")
      ->capture_default_str();
  app.add_option("--image-size", image_size, "image WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--azimuth-deg", options.camera.azimuth_deg,
                 "camera position around the person (0 = in front at the first frame)")
      ->capture_default_str();
  app.add_option("--fps", options.fps, "output rate, Hz (0 or above the clip's rate = the clip's)")
      ->capture_default_str();
  app.add_option("--bvh-fps", bvh_fps, "override the BVH file's frame rate, Hz (0 = the file's)");
  app.add_option("--unit-mm", clip_options.unit_mm, "millimetres per BVH unit (0 = detect)");
  app.add_option("--sigma-2d-px", options.noise.keypoint_sigma_px, "2D noise σ per axis, px")
      ->capture_default_str();
  app.add_option("--sigma-3d-xy-mm", options.noise.joint_sigma_xy_mm, "3D noise σ in x and y, mm")
      ->capture_default_str();
  app.add_option("--sigma-3d-z-mm", options.noise.joint_sigma_z_mm, "3D noise σ in depth, mm")
      ->capture_default_str();
  app.add_option("--correlation", options.noise.temporal_correlation,
                 "frame-to-frame correlation of the Gaussian noise, [0, 1)")
      ->capture_default_str();
  app.add_option("--outlier-rate", options.noise.outlier_rate,
                 "probability of a gross outlier per joint and frame")
      ->capture_default_str();
  app.add_option("--missing-rate", options.noise.missing_rate,
                 "probability of a missing joint (confidence 0) per joint and frame")
      ->capture_default_str();
  app.add_flag("--noise-free", noise_free, "exact projections: all noise, outliers and misses off");
  CLI11_PARSE(app, argc, argv);

  if (!ParseImageSize(image_size, &options.camera.width, &options.camera.height)) {
    return Fail(InvalidArgumentError("--image-size: expected WIDTHxHEIGHT such as 1280x720, got '" +
                                     image_size + "'"));
  }
  if (bvh_fps < 0) return Fail(InvalidArgumentError("--bvh-fps must be >= 0"));
  if (bvh_fps > 0) clip_options.frame_time_s = 1.0 / bvh_fps;
  if (noise_free) {
    options.noise.keypoint_sigma_px = options.noise.joint_sigma_xy_mm = 0;
    options.noise.joint_sigma_z_mm = options.noise.outlier_rate = options.noise.missing_rate = 0;
  }

  StatusOr<MocapClip> clip = LoadMocapClip(bvh_path, clip_options);
  if (!clip.ok()) return Fail(clip.status());
  StatusOr<SyntheticSequence> seq = Synthesize(*clip, options);
  if (!seq.ok()) return Fail(seq.status().WithContext(bvh_path));

  StatusOr<AtomicOutputFile> out = AtomicOutputFile::Open(out_path);
  if (!out.ok()) return Fail(out.status());
  StatusOr<AtomicOutputFile> truth = AtomicOutputFile::Open(truth_path);
  if (!truth.ok()) return Fail(truth.status());
  for (const Observation& obs : seq->observations) WriteObservationLine(obs, out->stream());
  for (const SkeletonPose& pose : seq->truth) {
    WritePoseLine(pose, truth->stream(), {.rotations = false, .fit = false});
  }
  if (Status s = out->Commit(); !s.ok()) return Fail(s);
  if (Status s = truth->Commit(); !s.ok()) return Fail(s);

  const SkeletonPose& first = seq->truth.front();
  std::fprintf(stderr,
               "vnect synth: %s: rig %s, unit %s, %zu frames at %.3g Hz (clip %.3g Hz); camera "
               "fx %.1f px, %dx%d, pelvis %.0f mm away at frame 0\n",
               bvh_path.c_str(), clip->rig.c_str(), clip->unit_name.c_str(), seq->truth.size(),
               seq->fps, 1.0 / clip->frame_time_s, seq->camera.fx(), seq->camera.width(),
               seq->camera.height(), first.root_mm.norm());
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("synth", "make CNN-like observations and exact truth from a BVH clip",
                       RunSynth);

}  // namespace vnect::app
