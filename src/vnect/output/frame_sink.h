#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/core/status.h"
#include "vnect/output/frame_result.h"
#include "vnect/skeleton/skeleton_topology.h"

namespace vnect {

// What an output needs to know about the stream before its first frame.
struct StreamInfo {
  double fps = 30.0;     // The source's frame rate (BVH frame time, overlay video rate).
  cv::Size frame_size;   // Pixels.
  // The joints of every person's skeleton: the body, or (--hands) the body with both hands
  // (skeleton/hand_topology.h). What the BVH's hierarchy holds.
  std::shared_ptr<const SkeletonTopology> topology = SkeletonTopology::Body();
};

// One output of a run: a file, a window or a network stream (docs/architecture.md, "Sinks").
// Open: each sink's static Open(options, StreamInfo) creates its files (as temporaries) and sockets
// up front, so a bad path or a port in use fails before any frame is processed. Write: every frame
// of the run, in order, untracked ones too. Finish: after the last frame, also when the run stopped
// on an error elsewhere (the output then holds the frames written), files are committed; a sink
// destroyed without Finish() leaves no file. Thread-compatible: the pipeline calls it from one
// thread.
class FrameSink {
 public:
  virtual ~FrameSink() = default;

  // An error stops the run.
  virtual Status Write(const FrameResult& result) = 0;
  // Call once, after the last Write().
  virtual Status Finish() = 0;

  // The files it committed (none for windows and network streams).
  virtual std::vector<std::string> files() const { return {}; }
  // True once the user asked, through this output, to stop (a window's q, Esc or close button).
  virtual bool quit_requested() const { return false; }
  // Lines for the run's summary, for outputs with something to say (what a network output sent
  // and dropped); none for files.
  virtual std::vector<std::string> report() const { return {}; }
};

}  // namespace vnect
