#include "vnect/output/vmc_sink.h"

#include "vnect/geometry/output_frames.h"
#include "vnect/output/single_person.h"

namespace vnect {

StatusOr<std::unique_ptr<VmcSink>> VmcSink::Open(const VmcSenderOptions& options) {
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<VmcSender> sender, VmcSender::Create(options));
  return std::unique_ptr<VmcSink>(new VmcSink(std::move(sender)));
}

Status VmcSink::Write(const FrameResult& result) {
  const PersonResult* person = SinglePerson(result);
  const Skeleton* skeleton = person ? person->skeleton.get() : result.new_person_skeleton.get();
  CHECK(skeleton != nullptr) << "a frame result without its skeleton";
  sender_->Send(SinglePersonPose(result), *skeleton, UnityFromCamera());
  return OkStatus();
}

}  // namespace vnect
