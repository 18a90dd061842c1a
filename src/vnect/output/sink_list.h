#pragma once

#include <memory>
#include <vector>

#include "vnect/output/frame_sink.h"

namespace vnect {

// Several sinks as one: each frame goes to every sink in order. A sink whose Write() failed gets no
// more frames and is not finished (so its file is not left); Finish() finishes all the others and
// returns the first error.
class SinkList : public FrameSink {
 public:
  void Add(std::unique_ptr<FrameSink> sink) { sinks_.push_back(std::move(sink)); }
  bool empty() const { return sinks_.empty(); }

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;
  bool quit_requested() const override;
  std::vector<std::string> report() const override;

 private:
  std::vector<std::unique_ptr<FrameSink>> sinks_;
  std::vector<bool> failed_;  // Per sink; sized on the first Write().
};

}  // namespace vnect
