// `vnect synth --bvh clip.bvh --out obs.jsonl --truth truth.jsonl [--noise NAME]`: turns real motion capture into
// what a per-frame CNN would give (docs/data_formats.md, "vnect synth").
#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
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
  std::string bvh_path, out_path, truth_path, info_path, image_size = "1280x720";
  std::string noise_name = "default";
  SynthOptions options;
  MocapClipOptions clip_options;
  double bvh_fps = 0.0;
  bool noise_free = false;
  // Each noise flag overrides one field of the --noise setting.
  std::optional<double> sigma_2d_px, sigma_xy_mm, sigma_z_mm, correlation, outlier_rate,
      missing_rate, p_l_scale, swap_rate;
  std::optional<int> missing_run_frames, swap_run_frames;
  app.add_option("--bvh", bvh_path, "input BVH clip")->required();
  app.add_option("--out", out_path, "observations to write (JSON Lines)")->required();
  app.add_option("--truth", truth_path, "exact poses to write (JSON Lines pose lines)")->required();
  app.add_option("--info", info_path,
                 "also write the clip's facts as JSON: stature_mm, fps, frames, floor");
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
  std::string noise_help = "named noise setting, the flags below change single fields of it:";
  for (const NamedSynthNoise& setting : SynthNoiseSettings()) {
    noise_help += "\n  " + std::string(setting.name) + ": " + std::string(setting.description);
  }
  app.add_option("--noise", noise_name, noise_help)->capture_default_str();
  app.add_flag_callback(
      "--list-noise",
      [] {
        for (const NamedSynthNoise& setting : SynthNoiseSettings()) {
          std::printf("%s\n", std::string(setting.name).c_str());
        }
        throw CLI::Success();  // CLI11's way to stop after an informational flag (as --help).
      },
      "print the names of the noise settings, one per line, and exit");
  app.add_option("--sigma-2d-px", sigma_2d_px, "2D noise σ per axis, px");
  app.add_option("--sigma-3d-xy-mm", sigma_xy_mm, "3D noise σ in x and y, mm");
  app.add_option("--sigma-3d-z-mm", sigma_z_mm, "3D noise σ in depth, mm");
  app.add_option("--correlation", correlation,
                 "frame-to-frame correlation of the Gaussian noise, [0, 1)");
  app.add_option("--outlier-rate", outlier_rate, "probability of a gross outlier per joint and frame");
  app.add_option("--missing-rate", missing_rate,
                 "fraction of joint-frames missing (confidence 0)");
  app.add_option("--missing-run-frames", missing_run_frames,
                 "a missing joint stays missing this many frames");
  app.add_option("--scale", p_l_scale, "factor on the root-relative 3D (P^L), [0.5, 2]");
  app.add_option("--swap-rate", swap_rate,
                 "fraction of frames in which the legs (and, separately, the arms) are swapped");
  app.add_option("--swap-run-frames", swap_run_frames, "a swap lasts this many frames");
  app.add_flag("--noise-free", noise_free, "exact projections: all noise, outliers and misses off");
  CLI11_PARSE(app, argc, argv);

  if (!ParseImageSize(image_size, &options.camera.width, &options.camera.height)) {
    return Fail(InvalidArgumentError("--image-size: expected WIDTHxHEIGHT such as 1280x720, got '" +
                                     image_size + "'"));
  }
  if (bvh_fps < 0) return Fail(InvalidArgumentError("--bvh-fps must be >= 0"));
  if (bvh_fps > 0) clip_options.frame_time_s = 1.0 / bvh_fps;
  StatusOr<SynthNoiseOptions> named = SynthNoiseByName(noise_name);
  if (!named.ok()) return Fail(named.status().WithContext("--noise"));
  const uint64_t seed = options.noise.seed;
  options.noise = *named;
  options.noise.seed = seed;
  SynthNoiseOptions& noise = options.noise;
  noise.keypoint_sigma_px = sigma_2d_px.value_or(noise.keypoint_sigma_px);
  noise.joint_sigma_xy_mm = sigma_xy_mm.value_or(noise.joint_sigma_xy_mm);
  noise.joint_sigma_z_mm = sigma_z_mm.value_or(noise.joint_sigma_z_mm);
  noise.temporal_correlation = correlation.value_or(noise.temporal_correlation);
  noise.outlier_rate = outlier_rate.value_or(noise.outlier_rate);
  noise.missing_rate = missing_rate.value_or(noise.missing_rate);
  noise.missing_run_frames = missing_run_frames.value_or(noise.missing_run_frames);
  noise.p_l_scale = p_l_scale.value_or(noise.p_l_scale);
  noise.swap_rate = swap_rate.value_or(noise.swap_rate);
  noise.swap_run_frames = swap_run_frames.value_or(noise.swap_run_frames);
  if (noise_free) {
    noise.keypoint_sigma_px = noise.joint_sigma_xy_mm = noise.joint_sigma_z_mm = 0;
    noise.outlier_rate = noise.missing_rate = noise.swap_rate = 0;
    noise.p_l_scale = 1;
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
  std::optional<AtomicOutputFile> info;
  if (!info_path.empty()) {
    StatusOr<AtomicOutputFile> opened = AtomicOutputFile::Open(info_path);
    if (!opened.ok()) return Fail(opened.status());
    info.emplace(*std::move(opened));
    const nlohmann::json facts = {
        {"stature_mm", seq->stature_mm},
        {"fps", seq->fps},
        {"frames", seq->truth.size()},
        {"floor",
         {{"normal", {seq->floor_in_cam.normal.x(), seq->floor_in_cam.normal.y(),
                      seq->floor_in_cam.normal.z()}},
          {"offset_mm", seq->floor_in_cam.offset_mm},
          {"world_y_mm", seq->floor_in_world_y_mm}}},
    };
    info->stream() << facts.dump() << "\n";
  }
  if (Status s = out->Commit(); !s.ok()) return Fail(s);
  if (Status s = truth->Commit(); !s.ok()) return Fail(s);
  if (info.has_value()) {
    if (Status s = info->Commit(); !s.ok()) return Fail(s);
  }

  const SkeletonPose& first = seq->truth.front();
  std::fprintf(stderr,
               "vnect synth: %s: rig %s, unit %s, %zu frames at %.3g Hz (clip %.3g Hz); camera "
               "fx %.1f px, %dx%d, pelvis %.0f mm away at frame 0; stature %.0f mm, floor at "
               "world y %.0f mm\n",
               bvh_path.c_str(), clip->rig.c_str(), clip->unit_name.c_str(), seq->truth.size(),
               seq->fps, 1.0 / clip->frame_time_s, seq->camera.fx(), seq->camera.width(),
               seq->camera.height(), first.root_mm.norm(), seq->stature_mm,
               seq->floor_in_world_y_mm);
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("synth", "make CNN-like observations and exact truth from a BVH clip",
                       RunSynth);

}  // namespace vnect::app
