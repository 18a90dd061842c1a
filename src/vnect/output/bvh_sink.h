#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vnect/geometry/output_frames.h"
#include "vnect/io/bvh_writer.h"
#include "vnect/output/frame_sink.h"

namespace vnect {

// The motion as BVH (io/bvh_writer.h), one frame per frame of the stream at its frame rate,
// streamed to disk as frames come (bounded memory). The hierarchy is the skeleton of the last frame
// (the calibrated one, with --calibration-frames). Frames are written in their floor frame
// (io/bvh_writer.h, BvhFromCameraFor) once the floor is known; the frames before it are held back
// (at most max_pending_s of them) and written in the first floor frame, so the whole file stands
// on one grid. If the floor is not known by then, or with floor_frame false, every frame is
// written in BvhFromCamera() (geometry/output_frames.h).
class BvhSink : public FrameSink {
 public:
  // Frames held back waiting for the floor, s of the stream.
  static constexpr double kMaxPendingS = 30.0;

  static StatusOr<std::unique_ptr<BvhSink>> Open(const std::string& path, const StreamInfo& stream,
                                                 bool floor_frame);

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;

 private:
  BvhSink(std::unique_ptr<BvhFileWriter> writer, bool floor_frame, size_t max_pending)
      : writer_(std::move(writer)), floor_frame_(floor_frame), max_pending_(max_pending) {}
  Status WritePending(const FrameTransform& bvh_from_camera);

  std::unique_ptr<BvhFileWriter> writer_;
  bool floor_frame_;
  size_t max_pending_;
  bool floor_known_ = false;
  std::vector<SkeletonPose> pending_;  // Waiting for the floor (2D parts dropped).
  FrameTransform held_ = BvhFromCamera();  // The last tracked frame's transform.
  std::shared_ptr<const Skeleton> skeleton_;  // The latest frame's.
  bool committed_ = false;
};

}  // namespace vnect
