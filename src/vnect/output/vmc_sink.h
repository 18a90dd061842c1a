#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vnect/output/frame_sink.h"
#include "vnect/stream/vmc_sender.h"

namespace vnect {

// Every frame to a VMC receiver (stream/vmc_sender.h), with the bone offsets of the frame's own
// skeleton (the calibrated one once calibration is done), in UnityFromCamera()
// (geometry/output_frames.h); that one call is where a floor frame's per-frame transform goes.
class VmcSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<VmcSink>> Open(const VmcSenderOptions& options);

  Status Write(const FrameResult& result) override;
  Status Finish() override { return OkStatus(); }
  // Frames sent, and sends that failed (counted, not fatal: UDP has no receiver to wait for).
  std::vector<std::string> report() const override {
    return {"vmc: " + std::to_string(sender_->frames_sent()) + " frames sent, " +
            std::to_string(sender_->send_failures()) + " failed sends"};
  }

 private:
  explicit VmcSink(std::unique_ptr<VmcSender> sender) : sender_(std::move(sender)) {}

  std::unique_ptr<VmcSender> sender_;
};

}  // namespace vnect
