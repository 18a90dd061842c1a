#include "vnect/io/animation_file.h"

#include <cmath>
#include <utility>

#include "vnect/io/gltf_writer.h"
#include "vnect/io/vrm_animation_writer.h"
#include "vnect/io/vrm_humanoid.h"

namespace vnect {
namespace {

const char* FlagOf(AnimationFormat format) {
  return format == AnimationFormat::kGltf ? "--gltf" : "--vrma";
}

}  // namespace

StatusOr<std::unique_ptr<AnimationFile>> AnimationFile::Open(
    const std::string& path, AnimationFormat format, double frame_time_s,
    std::shared_ptr<const SkeletonTopology> topology) {
  const std::string flag = std::string(FlagOf(format)) + " " + path;
  if (!(frame_time_s > 0.0) || !std::isfinite(frame_time_s)) {
    return InvalidArgumentError(flag + ": the frame time must be > 0 s");
  }
  if (topology == nullptr) return InvalidArgumentError(flag + ": no skeleton topology");
  if (format == AnimationFormat::kVrma) {
    Status bones = VrmHumanoidOf(*topology).status();
    if (!bones.ok()) return bones.WithContext(flag);
  }
  StatusOr<AtomicOutputFile> out = AtomicOutputFile::Open(path);
  if (!out.ok()) return out.status().WithContext(FlagOf(format));
  return std::unique_ptr<AnimationFile>(
      new AnimationFile(*std::move(out), format, frame_time_s, std::move(topology)));
}

const char* AnimationFile::flag() const { return FlagOf(format_); }

Status AnimationFile::Add(const SkeletonPose& pose) {
  Status status = recorder_.Add(pose);
  if (!status.ok()) return status.WithContext(std::string(flag()) + " " + path());
  return OkStatus();
}

Status AnimationFile::Finish(const Skeleton& skeleton) {
  const std::string context = std::string(flag()) + " " + path();
  const SkeletalAnimation animation = recorder_.Build();
  Status status = format_ == AnimationFormat::kGltf
                      ? WriteGltfAnimation(skeleton, animation, out_.stream())
                      : WriteVrmAnimation(skeleton, animation, out_.stream());
  if (status.ok()) status = out_.Commit();
  if (!status.ok()) return status.WithContext(context);
  return OkStatus();
}

}  // namespace vnect
