#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vnect/io/atomic_output_file.h"
#include "vnect/output/frame_sink.h"

namespace vnect {

// Pose lines (docs/data_formats.md), one per frame, to `path` (atomically: AtomicOutputFile): the
// single-person line, or with `several_people` the several-people line (people_line.h).
class JsonlSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<JsonlSink>> Open(const std::string& path,
                                                   bool several_people = false);

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;

 private:
  JsonlSink(AtomicOutputFile file, bool several_people)
      : file_(std::move(file)), several_people_(several_people) {}

  AtomicOutputFile file_;
  bool several_people_;
  bool committed_ = false;
};

}  // namespace vnect
