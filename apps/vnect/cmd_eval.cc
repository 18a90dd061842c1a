// `vnect eval --pred poses.jsonl [--pred more.jsonl ...] --truth truth.jsonl [--json]`: pose accuracy and smoothness
// metrics (docs/data_formats.md, "vnect eval").
#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command_registry.h"
#include "vnect/eval/metrics.h"
#include "vnect/io/pose_jsonl.h"

namespace vnect::app {
namespace {

int Fail(const Status& status) {
  std::fprintf(stderr, "vnect eval: %s\n", status.ToString().c_str());
  return 1;
}

// The grounding fields; null where they cannot be measured (no truth floor; pred without
// contacts, floor or world joints), so that scripts see every key.
nlohmann::json GroundingJson(const std::optional<GroundingMetrics>& grounding) {
  const auto value_if = [](bool known, auto value) {
    return known ? nlohmann::json(value) : nlohmann::json(nullptr);
  };
  const GroundingMetrics g = grounding.value_or(GroundingMetrics{});
  const bool floor = grounding.has_value();
  return {
      {"contact_samples", value_if(floor, g.contact_samples)},
      {"foot_skating_mm_per_frame", value_if(floor && g.contact_samples > 0, g.foot_skating_mm_per_frame)},
      {"truth_foot_skating_mm_per_frame",
       value_if(floor && g.contact_samples > 0, g.truth_foot_skating_mm_per_frame)},
      {"planted_height_error_mm", value_if(floor && g.contact_samples > 0, g.planted_height_error_mm)},
      {"toe_penetration_fraction", value_if(floor, g.toe_penetration_fraction)},
      {"toe_penetration_frame_fraction", value_if(floor, g.toe_penetration_frame_fraction)},
      {"truth_on_floor_fraction", value_if(floor, g.truth_on_floor_fraction)},
      {"contact_flags", value_if(g.has_contacts, g.contact_flags)},
      {"airborne_contact_flags", value_if(g.has_contacts, g.airborne_contact_flags)},
      {"airborne_contact_fraction", value_if(g.has_contacts, g.airborne_contact_fraction)},
      {"floor_normal_error_deg", value_if(g.has_floor, g.floor_normal_error_deg)},
      {"floor_offset_error_mm", value_if(g.has_floor, g.floor_offset_error_mm)},
      {"floor_normal_max_movement_deg", value_if(g.has_floor, g.floor_normal_max_movement_deg)},
      {"world_frames", value_if(floor, g.world_frames)},
      {"world_on_floor_fraction", value_if(g.world_frames > 0, g.world_on_floor_fraction)},
  };
}

nlohmann::json ToJson(const SequenceMetrics& m, const EvalOptions& options) {
  nlohmann::json out = {
      {"truth_frames", m.truth_frames},
      {"matched_frames", m.matched_frames},
      {"missing_frames", m.missing_frames},
      {"missing_frame_numbers", m.missing_frame_numbers},
      {"extra_pred_frames", m.extra_pred_frames},
      {"mpjpe_mm", m.mpjpe_mm},
      {"root_relative_mpjpe_mm", m.root_relative_mpjpe_mm},
      {"pa_mpjpe_mm", m.pa_mpjpe_mm},
      {"pck", m.pck},
      {"pck_threshold_mm", options.pck_threshold_mm},
      {"auc", m.auc},
      {"accel_error_mm_per_frame2", m.accel_error_mm_per_frame2},
      {"accel_frames", m.accel_frames},
      {"bone_length_std_mean_mm", m.bone_length_std_mean_mm},
      {"bone_length_std_max_mm", m.bone_length_std_max_mm},
      {"root_depth_error_mm", m.root_depth_error_mm},
      {"size_ratio", m.size_ratio},
  };
  out.update(GroundingJson(m.grounding));
  return out;
}

void PrintTable(const SequenceMetrics& m, const EvalOptions& options) {
  std::printf("frames: %d truth, %d matched, %d missing in pred, %d extra in pred\n",
              m.truth_frames, m.matched_frames, m.missing_frames, m.extra_pred_frames);
  if (m.missing_frames > 0) {
    std::printf("missing frames:");
    for (size_t i = 0; i < m.missing_frame_numbers.size() && i < 20; ++i) {
      std::printf(" %lld", static_cast<long long>(m.missing_frame_numbers[i]));
    }
    std::printf(m.missing_frames > 20 ? " ...\n" : "\n");
  }
  std::printf("MPJPE (global, camera space)   %9.2f mm\n", m.mpjpe_mm);
  std::printf("MPJPE (root-relative)          %9.2f mm\n", m.root_relative_mpjpe_mm);
  std::printf("PA-MPJPE                       %9.2f mm\n", m.pa_mpjpe_mm);
  std::printf("3D PCK@%.0f mm                  %9.2f %%\n", options.pck_threshold_mm, 100 * m.pck);
  std::printf("AUC (0..150 mm)                %9.2f %%\n", 100 * m.auc);
  std::printf("acceleration error             %9.3f mm/frame^2 (%d frames)\n",
              m.accel_error_mm_per_frame2, m.accel_frames);
  std::printf("bone length std (mean / max)   %9.3f / %.3f mm\n", m.bone_length_std_mean_mm,
              m.bone_length_std_max_mm);
  std::printf("root depth error               %9.2f mm\n", m.root_depth_error_mm);
  std::printf("size (stature) pred / truth    %9.4f\n", m.size_ratio);
  if (!m.grounding.has_value()) {
    std::printf("grounding: the truth has no floor\n");
    return;
  }
  const GroundingMetrics& g = *m.grounding;
  std::printf("foot skating pred / truth      %9.2f / %.2f mm/frame (%d contact samples)\n",
              g.foot_skating_mm_per_frame, g.truth_foot_skating_mm_per_frame, g.contact_samples);
  std::printf("planted foot height error      %9.2f mm\n", g.planted_height_error_mm);
  std::printf("toes > %.0f mm below the floor  %9.2f %% of toes, %.2f %% of frames\n",
              options.penetration_depth_mm, 100 * g.toe_penetration_fraction,
              100 * g.toe_penetration_frame_fraction);
  if (g.has_contacts) {
    std::printf("contacts held while airborne   %9d of %d flags (%.2f %%)\n", g.airborne_contact_flags,
                g.contact_flags, 100 * g.airborne_contact_fraction);
  }
  if (g.has_floor) {
    std::printf("floor error (normal, offset)   %9.2f deg, %.1f mm; normal moved %.2f deg\n",
                g.floor_normal_error_deg, g.floor_offset_error_mm, g.floor_normal_max_movement_deg);
  }
  if (g.world_frames > 0) {
    std::printf("world feet on the floor        %9.2f %% of %d frames (truth %.2f %%)\n",
                100 * g.world_on_floor_fraction, g.world_frames, 100 * g.truth_on_floor_fraction);
  }
}

int RunEval(int argc, char** argv) {
  CLI::App app(
      "Compare predicted poses with the truth on the MPI-INF-3DHP 14-joint set: MPJPE (global, "
      "root-relative, Procrustes-aligned), 3D PCK and AUC, acceleration error, bone-length "
      "stability, root depth error, size; against the truth's floor: foot skating, toe "
      "penetration, planted-foot height, contacts held in the air, floor error, world feet.");
  std::vector<std::string> pred_paths;
  std::string truth_path;
  bool as_json = false;
  EvalOptions options;
  app.add_option("--pred", pred_paths,
                 "predicted poses (pose lines, e.g. from vnect fit); several: each against the "
                 "same truth, in order")
      ->required();
  app.add_option("--truth", truth_path, "true poses (pose lines, e.g. from vnect synth)")
      ->required();
  app.add_option("--pck-mm", options.pck_threshold_mm, "PCK threshold, mm")->capture_default_str();
  app.add_flag("--json", as_json, "print one JSON object (a line per --pred) instead of a table");
  CLI11_PARSE(app, argc, argv);

  StatusOr<std::vector<SkeletonPose>> truth = ReadPoses(truth_path);
  if (!truth.ok()) return Fail(truth.status());
  // Everything is evaluated before anything is printed: a bad file gives no partial output.
  std::vector<SequenceMetrics> metrics;
  for (const std::string& pred_path : pred_paths) {
    StatusOr<std::vector<SkeletonPose>> pred = ReadPoses(pred_path);
    if (!pred.ok()) return Fail(pred.status());
    StatusOr<SequenceMetrics> m = EvaluateSequence(*pred, *truth, options);
    if (!m.ok()) return Fail(m.status().WithContext(pred_path + " vs " + truth_path));
    metrics.push_back(*std::move(m));
  }
  for (size_t i = 0; i < metrics.size(); ++i) {
    if (as_json) {
      std::printf("%s\n", ToJson(metrics[i], options).dump().c_str());
      continue;
    }
    if (metrics.size() > 1) std::printf("%s== %s\n", i > 0 ? "\n" : "", pred_paths[i].c_str());
    PrintTable(metrics[i], options);
  }
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("eval", "pose accuracy and smoothness metrics against the truth", RunEval);

}  // namespace vnect::app
