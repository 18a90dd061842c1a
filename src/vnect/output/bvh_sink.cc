#include "vnect/output/bvh_sink.h"

#include "vnect/geometry/output_frames.h"

namespace vnect {

StatusOr<std::unique_ptr<BvhSink>> BvhSink::Open(const std::string& path,
                                                 const StreamInfo& stream) {
  BvhWriterOptions options;
  options.frame_time_s = 1.0 / stream.fps;
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<BvhFileWriter> writer,
                         BvhFileWriter::Open(path, options));
  return std::unique_ptr<BvhSink>(new BvhSink(std::move(writer)));
}

Status BvhSink::Write(const FrameResult& result) {
  CHECK(result.skeleton != nullptr) << "a frame result without its skeleton";
  skeleton_ = result.skeleton;
  Status status = writer_->WriteFrame(result.pose, BvhFromCamera());
  if (!status.ok()) return status.WithContext("--bvh " + writer_->path());
  return OkStatus();
}

Status BvhSink::Finish() {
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
