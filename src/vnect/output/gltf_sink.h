#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vnect/io/animation_file.h"
#include "vnect/output/frame_sink.h"

namespace vnect {

// The motion as a glTF-based animation file (io/animation_file.h: `--gltf` the skinned mannequin,
// `--vrma` VRM Animation), one key per frame of the stream at its frame rate, in the floor frame
// once it is known (the frames before it in the first floor frame, as the BVH). The rest pose is
// the skeleton of the last frame (the calibrated one, with --calibration-frames), as the BVH's
// hierarchy. Single-person (output/single_person.h). Keeps ~500 bytes a frame until Finish().
class GltfSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<GltfSink>> Open(const std::string& path, AnimationFormat format,
                                                  const StreamInfo& stream);

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;

 private:
  explicit GltfSink(std::unique_ptr<AnimationFile> file) : file_(std::move(file)) {}

  std::unique_ptr<AnimationFile> file_;
  std::shared_ptr<const Skeleton> skeleton_;  // The latest frame's.
  bool committed_ = false;
};

}  // namespace vnect
