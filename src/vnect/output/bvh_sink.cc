#include "vnect/output/bvh_sink.h"

#include "vnect/output/single_person.h"


namespace vnect {

StatusOr<std::unique_ptr<BvhSink>> BvhSink::Open(const std::string& path,
                                                 const StreamInfo& stream, bool floor_frame) {
  BvhWriterOptions options;
  options.frame_time_s = 1.0 / stream.fps;
  options.floor_frame = floor_frame;
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<BvhFileWriter> writer,
                         BvhFileWriter::Open(path, options, stream.topology));
  const size_t max_pending = static_cast<size_t>(kMaxPendingS * stream.fps) + 1;
  return std::unique_ptr<BvhSink>(new BvhSink(std::move(writer), floor_frame, max_pending));
}

Status BvhSink::WritePending(const FrameTransform& bvh_from_camera) {
  for (const SkeletonPose& pose : pending_) {
    VNECT_RETURN_IF_ERROR(writer_->WriteFrame(pose, bvh_from_camera));
  }
  pending_.clear();
  pending_.shrink_to_fit();
  return OkStatus();
}

Status BvhSink::Write(const FrameResult& result) {
  // The hierarchy is the person's skeleton as it ended; a frame with nobody keeps the last one.
  const PersonResult* person = SinglePerson(result);
  if (person != nullptr) {
    skeleton_ = person->skeleton;
  } else if (skeleton_ == nullptr) {
    skeleton_ = result.new_person_skeleton;
  }
  CHECK(skeleton_ != nullptr) << "a frame result without its skeleton";
  const SkeletonPose pose = SinglePersonPose(result);
  Status status;
  if (floor_frame_ && !floor_known_) {
    if (!pose.world_from_camera.has_value()) {
      if (pending_.size() < max_pending_) {
        SkeletonPose& kept = pending_.emplace_back(pose);
        kept.keypoints_2d.reset();
        kept.box.reset();
        return OkStatus();
      }
      floor_frame_ = false;  // No floor in time: the whole file in the camera's frame.
    } else {
      floor_known_ = true;
      held_ = BvhFromCameraFor(pose, true, BvhFromCamera());
    }
    status = WritePending(held_);
  }
  if (status.ok()) {
    if (floor_frame_ && pose.state != TrackingState::kUntracked) {
      held_ = BvhFromCameraFor(pose, true, held_);
    }
    status = writer_->WriteFrame(pose, held_);
  }
  if (!status.ok()) return status.WithContext("--bvh " + writer_->path());
  return OkStatus();
}

Status BvhSink::Finish() {
  Status status = WritePending(BvhFromCamera());  // The floor was never known.
  if (!status.ok()) return status.WithContext("--bvh " + writer_->path());
  if (skeleton_ == nullptr) {
    return FailedPreconditionError("--bvh " + writer_->path() + ": no frame was written");
  }
  VNECT_RETURN_IF_ERROR(writer_->Finish(*skeleton_).WithContext("--bvh " + writer_->path()));
  committed_ = true;
  return OkStatus();
}

std::vector<std::string> BvhSink::files() const {
  if (!committed_) return {};
  return {writer_->path()};
}

}  // namespace vnect
