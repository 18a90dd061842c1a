#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vnect/io/atomic_output_file.h"
#include "vnect/output/frame_sink.h"

namespace vnect {

// Pose lines (docs/data_formats.md), one per frame, to `path` (atomically: AtomicOutputFile).
class JsonlSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<JsonlSink>> Open(const std::string& path);

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;

 private:
  explicit JsonlSink(AtomicOutputFile file) : file_(std::move(file)) {}

  AtomicOutputFile file_;
  bool committed_ = false;
};

}  // namespace vnect
