#include "vnect/output/gltf_sink.h"

#include "vnect/output/single_person.h"

namespace vnect {

StatusOr<std::unique_ptr<GltfSink>> GltfSink::Open(const std::string& path, AnimationFormat format,
                                                   const StreamInfo& stream) {
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<AnimationFile> file,
                         AnimationFile::Open(path, format, 1.0 / stream.fps, stream.topology));
  return std::unique_ptr<GltfSink>(new GltfSink(std::move(file)));
}

Status GltfSink::Write(const FrameResult& result) {
  // The rest pose is the person's skeleton as it ended; a frame with nobody keeps the last one.
  const PersonResult* person = SinglePerson(result);
  if (person != nullptr) {
    skeleton_ = person->skeleton;
  } else if (skeleton_ == nullptr) {
    skeleton_ = result.new_person_skeleton;
  }
  CHECK(skeleton_ != nullptr) << "a frame result without its skeleton";
  return file_->Add(SinglePersonPose(result));
}

Status GltfSink::Finish() {
  if (skeleton_ == nullptr) {
    return FailedPreconditionError(std::string(file_->flag()) + " " + file_->path() +
                                   ": no frame was written");
  }
  VNECT_RETURN_IF_ERROR(file_->Finish(*skeleton_));
  committed_ = true;
  return OkStatus();
}

std::vector<std::string> GltfSink::files() const {
  if (!committed_) return {};
  return {file_->path()};
}

}  // namespace vnect
