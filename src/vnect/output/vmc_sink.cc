#include "vnect/output/vmc_sink.h"

#include "vnect/output/single_person.h"

namespace vnect {

StatusOr<std::unique_ptr<VmcSink>> VmcSink::Open(const VmcSenderOptions& options,
                                                 bool floor_frame, std::optional<int> person_id) {
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<VmcSender> sender, VmcSender::Create(options));
  return std::unique_ptr<VmcSink>(new VmcSink(std::move(sender), floor_frame, person_id));
}

Status VmcSink::Write(const FrameResult& result) {
  const PersonResult* person =
      person_id_ ? PersonWithId(result, *person_id_) : LowestIdPerson(result);
  const Skeleton* skeleton = person ? person->skeleton.get() : result.new_person_skeleton.get();
  CHECK(skeleton != nullptr) << "a frame result without its skeleton";
  const SkeletonPose pose = PoseOrUntracked(result, person);
  if (floor_frame_ && pose.state != TrackingState::kUntracked && pose.world_from_camera) {
    unity_from_camera_ = UnityFromWorld() * WorldFromCamera(*pose.world_from_camera);
  }
  sender_->Send(pose, *skeleton, unity_from_camera_);
  return OkStatus();
}

}  // namespace vnect
