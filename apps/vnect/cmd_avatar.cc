// `vnect avatar --out mannequin.vrm [--height-mm H | --skeleton-of run.vrma]`: the project's
// mannequin as a VRM 1.0 model.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "command_registry.h"
#include "vnect/io/atomic_output_file.h"
#include "vnect/io/gltf_rest_skeleton.h"
#include "vnect/io/vrm_avatar_writer.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::app {
namespace {

int Fail(const Status& status) {
  std::fprintf(stderr, "vnect avatar: %s\n", status.ToString().c_str());
  return 1;
}

int RunAvatar(int argc, char** argv) {
  CLI::App app(
      "Write the mannequin of `vnect run --gltf` (capsules on the default skeleton, or on the "
      "skeleton of --skeleton-of; T-pose) as a VRM 1.0 avatar, which plays any VRM Animation "
      "(`--vrma`) and the live viewer shows.");
  std::string out_path, skeleton_of;
  double height_mm = Skeleton::kDefaultPersonHeightMm;
  app.add_option("--out", out_path, "output .vrm file")->required();
  auto* height = app.add_option("--height-mm", height_mm, "the mannequin's standing height, mm")
                     ->capture_default_str();
  app.add_option("--skeleton-of", skeleton_of,
                 "the skeleton (proportions, fingers) of a .vrma / .glb that vnect wrote, e.g. a "
                 "run's --vrma: its rigid groups (hips, shoulders) then move as the run's")
      ->excludes(height);
  CLI11_PARSE(app, argc, argv);

  StatusOr<Skeleton> skeleton = skeleton_of.empty() ? Skeleton::Default(height_mm)
                                                    : ReadGltfRestSkeleton(skeleton_of);
  if (!skeleton.ok()) {
    return Fail(skeleton.status().WithContext(skeleton_of.empty() ? "--height-mm" : "--skeleton-of"));
  }
  StatusOr<AtomicOutputFile> out = AtomicOutputFile::Open(out_path);
  if (!out.ok()) return Fail(out.status().WithContext("--out"));
  Status status = WriteVrmAvatar(*skeleton, out->stream());
  if (status.ok()) status = out->Commit();
  if (!status.ok()) return Fail(status.WithContext(out_path));
  std::fprintf(stderr, "vnect avatar: %.0f mm mannequin of %d joints -> %s\n", skeleton->HeightMm(),
               skeleton->num_joints(), out_path.c_str());
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("avatar", "write the mannequin as a VRM 1.0 avatar", RunAvatar);

}  // namespace vnect::app
