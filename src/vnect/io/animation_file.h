#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/io/atomic_output_file.h"
#include "vnect/io/skeletal_animation.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/skeleton/skeleton_topology.h"

namespace vnect {

// The glTF-based animation files (docs/animation_formats.md).
enum class AnimationFormat {
  kGltf,  // `--gltf`: the skinned mannequin and its motion (io/gltf_writer.h).
  kVrma,  // `--vrma`: VRM Animation 1.0 (io/vrm_animation_writer.h).
};

// One animation file being recorded: opened (as a temporary, io/atomic_output_file.h) before the
// first frame, so a path that cannot be written, or for kVrma a topology without the humanoid
// bones VRM requires, fails before any work; fed every frame; written and committed by Finish().
// Without Finish() no file is left. Thread-compatible.
class AnimationFile {
 public:
  // `frame_time_s` > 0: the stream's frame interval. `topology`: the joints of the poses.
  static StatusOr<std::unique_ptr<AnimationFile>> Open(
      const std::string& path, AnimationFormat format, double frame_time_s,
      std::shared_ptr<const SkeletonTopology> topology = SkeletonTopology::Body());

  // Appends one frame (io/skeletal_animation.h: untracked frames hold the last pose).
  Status Add(const SkeletonPose& pose);
  // Writes the frames so far with `skeleton` (the one they were fitted with, of the file's
  // topology) as the rest pose, and commits the file. Fails with no frame. Call once.
  Status Finish(const Skeleton& skeleton);

  const std::string& path() const { return out_.path(); }
  // The command-line flag of the format ("--gltf", "--vrma"), for messages.
  const char* flag() const;

 private:
  AnimationFile(AtomicOutputFile out, AnimationFormat format, double frame_time_s,
                std::shared_ptr<const SkeletonTopology> topology)
      : out_(std::move(out)), format_(format), recorder_(std::move(topology), frame_time_s) {}

  AtomicOutputFile out_;
  AnimationFormat format_;
  SkeletalAnimationRecorder recorder_;
};

}  // namespace vnect
