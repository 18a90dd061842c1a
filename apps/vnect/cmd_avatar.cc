// `vnect avatar --out mannequin.vrm [--height-mm H]`: the project's mannequin as a VRM 1.0 model.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "command_registry.h"
#include "vnect/io/atomic_output_file.h"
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
      "Write the mannequin of `vnect run --gltf` (capsules on the default skeleton, T-pose) as a "
      "VRM 1.0 avatar, which plays any VRM Animation (`--vrma`) and the live viewer shows.");
  std::string out_path;
  double height_mm = Skeleton::kDefaultPersonHeightMm;
  app.add_option("--out", out_path, "output .vrm file")->required();
  app.add_option("--height-mm", height_mm, "the mannequin's standing height, mm")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  StatusOr<Skeleton> skeleton = Skeleton::Default(height_mm);
  if (!skeleton.ok()) return Fail(skeleton.status().WithContext("--height-mm"));
  StatusOr<AtomicOutputFile> out = AtomicOutputFile::Open(out_path);
  if (!out.ok()) return Fail(out.status().WithContext("--out"));
  Status status = WriteVrmAvatar(*skeleton, out->stream());
  if (status.ok()) status = out->Commit();
  if (!status.ok()) return Fail(status.WithContext(out_path));
  std::fprintf(stderr, "vnect avatar: %.0f mm mannequin -> %s\n", skeleton->HeightMm(),
               out_path.c_str());
  return 0;
}

}  // namespace

VNECT_REGISTER_COMMAND("avatar", "write the mannequin as a VRM 1.0 avatar", RunAvatar);

}  // namespace vnect::app
