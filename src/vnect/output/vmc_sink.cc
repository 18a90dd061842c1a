#include "vnect/output/vmc_sink.h"

#include "vnect/geometry/output_frames.h"

namespace vnect {

StatusOr<std::unique_ptr<VmcSink>> VmcSink::Open(const VmcSenderOptions& options) {
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<VmcSender> sender, VmcSender::Create(options));
  return std::unique_ptr<VmcSink>(new VmcSink(std::move(sender)));
}

Status VmcSink::Write(const FrameResult& result) {
  CHECK(result.skeleton != nullptr) << "a frame result without its skeleton";
  sender_->Send(result.pose, *result.skeleton, UnityFromCamera());
  return OkStatus();
}

}  // namespace vnect
