#pragma once

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "vnect/core/status.h"
#include "vnect/io/atomic_output_file.h"
#include "vnect/pipeline/pipeline.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/stream/vmc_sender.h"
#include "vnect/stream/websocket_server.h"
#include "vnect/video/overlay.h"
#include "vnect/video/video_writer.h"

namespace vnect {

struct RunOutputsOptions {
  // Pose lines (docs/data_formats.md), one per frame; empty = none.
  std::string json_path;
  // Overlay video (.mp4/.mov/.mkv/.avi): the frame with the 2D skeleton and a 3D view; empty = none.
  std::string overlay_path;
  // Show the overlay in a window (needs a display).
  bool display = false;
  // Window title for `display`.
  std::string window_title = "vnect";
  OverlayOptions overlay;
  // Stream every pose to a VMC receiver (OSC over UDP); unset = none.
  std::optional<VmcSenderOptions> vmc;
  // Serve every pose line to WebSocket clients; unset = none.
  std::optional<WebSocketServerOptions> websocket;
  // Height of the person, mm: the VMC stream's rest hip height and bone offsets come from the
  // default skeleton of this height.
  double person_height_mm = Skeleton::kDefaultPersonHeightMm;

  Status Validate() const;
};

// Checks that a display is reachable for a highgui window, before any window is opened (Qt
// aborts the process without one).
Status CheckDisplayAvailable();

// The file and window outputs of `vnect run`, fed one FrameResult at a time (the Pipeline's sink).
// Open() creates every output file (as a temporary) up front, so that an unwritable path fails
// before any frame is processed; Finish() commits them all; without Finish() nothing is left.
// Thread-compatible.
class RunOutputs {
 public:
  // `fps` and `frame_size` are the source's; `camera_matrix` (3×3, the project's pixel convention)
  // lets the overlay draw the fitted skeleton's projection.
  static StatusOr<std::unique_ptr<RunOutputs>> Open(const RunOutputsOptions& options, double fps,
                                                    cv::Size frame_size,
                                                    const cv::Matx33d& camera_matrix);
  ~RunOutputs();

  Status Write(const FrameResult& result);
  // Commits every file. After an error nothing is committed and the temporaries are removed.
  Status Finish();

  // True once the user closed the window or pressed q / Esc in it.
  bool quit_requested() const { return quit_requested_; }

 private:
  RunOutputs() = default;

  RunOutputsOptions options_;
  cv::Matx33d camera_matrix_;
  std::optional<AtomicOutputFile> json_;
  std::unique_ptr<VideoFileWriter> overlay_;
  std::unique_ptr<VmcSender> vmc_;
  std::unique_ptr<WebSocketServer> websocket_;
  bool window_open_ = false;
  bool quit_requested_ = false;
};

}  // namespace vnect
