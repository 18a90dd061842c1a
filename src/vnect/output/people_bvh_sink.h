#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vnect/output/bvh_sink.h"
#include "vnect/output/frame_sink.h"

namespace vnect {

// One BVH per person (BvhSink each, so each file is what a single-person run of that person would
// write): `out.bvh` becomes out.<id>.bvh. A person's file opens with the frame they first appear
// in and gets every frame from there on (frames they are out of view hold their last pose, as
// BvhSink writes untracked frames). A run in which nobody appeared fails at Finish() rather than
// leaving no file unexplained.
class PeopleBvhSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<PeopleBvhSink>> Open(const std::string& path,
                                                       const StreamInfo& stream, bool floor_frame);

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;

 private:
  PeopleBvhSink(std::string path, const StreamInfo& stream, bool floor_frame)
      : path_(std::move(path)), stream_(stream), floor_frame_(floor_frame) {}

  std::string path_;
  StreamInfo stream_;
  bool floor_frame_;
  std::map<int, std::unique_ptr<BvhSink>> people_;  // By id.
};

// `path` with the person's id before its extension: out.bvh → out.3.bvh.
std::string PersonPath(const std::string& path, int id);

}  // namespace vnect
