#pragma once

#include <memory>
#include <string>

#include "vnect/io/bvh_writer.h"
#include "vnect/output/frame_sink.h"

namespace vnect {

// The motion as BVH (io/bvh_writer.h), one frame per frame of the stream at its frame rate,
// streamed to disk as frames come (bounded memory). The hierarchy is the skeleton of the last frame
// (the calibrated one, with --calibration-frames). Each frame is written in BvhFromCamera()
// (geometry/output_frames.h); that one call is where a floor frame's per-frame transform goes.
class BvhSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<BvhSink>> Open(const std::string& path, const StreamInfo& stream);

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;

 private:
  explicit BvhSink(std::unique_ptr<BvhFileWriter> writer) : writer_(std::move(writer)) {}

  std::unique_ptr<BvhFileWriter> writer_;
  std::shared_ptr<const Skeleton> skeleton_;  // The latest frame's.
  bool committed_ = false;
};

}  // namespace vnect
