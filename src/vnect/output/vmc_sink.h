#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vnect/geometry/output_frames.h"
#include "vnect/output/frame_sink.h"
#include "vnect/stream/vmc_sender.h"

namespace vnect {

// Every frame to a VMC receiver (stream/vmc_sender.h), with the bone offsets of the frame's own
// skeleton (the calibrated one once calibration is done). With `floor_frame` the root is sent in
// the frame's floor frame (UnityFromWorld() · world_from_camera, geometry/output_frames.h: the
// avatar stands on Unity's ground, upright whatever the camera's pitch) once the floor is known;
// until then, or without `floor_frame`, in UnityFromCamera(). A live stream cannot hold frames
// back as the BVH sink does, so the avatar moves once, from the camera's frame to the floor's, when
// the floor becomes known. Of several people it sends one: the one with `person_id`, else the one
// in view with the lowest id.
class VmcSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<VmcSink>> Open(const VmcSenderOptions& options, bool floor_frame,
                                                 std::optional<int> person_id = std::nullopt);

  Status Write(const FrameResult& result) override;
  Status Finish() override { return OkStatus(); }
  // Frames sent, and sends that failed (counted, not fatal: UDP has no receiver to wait for).
  std::vector<std::string> report() const override {
    return {"vmc: " + std::to_string(sender_->frames_sent()) + " frames sent, " +
            std::to_string(sender_->send_failures()) + " failed sends"};
  }

 private:
  VmcSink(std::unique_ptr<VmcSender> sender, bool floor_frame, std::optional<int> person_id)
      : sender_(std::move(sender)), floor_frame_(floor_frame), person_id_(person_id) {}

  std::unique_ptr<VmcSender> sender_;
  bool floor_frame_;
  std::optional<int> person_id_;
  FrameTransform unity_from_camera_ = UnityFromCamera();  // The last tracked frame's.
};

}  // namespace vnect
