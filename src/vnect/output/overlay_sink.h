#pragma once

#include <memory>
#include <string>

#include "vnect/output/frame_sink.h"
#include "vnect/video/overlay.h"
#include "vnect/video/video_writer.h"

namespace vnect {

// The overlay (video/overlay.h: the 2D skeleton, the fitted skeleton projected through the frame's
// camera, a 3D view) of every frame, encoded to a video file (VideoFileWriter, atomic); with
// several_people everyone in their own colour with their id (DrawPeopleOverlay).
class OverlayVideoSink : public FrameSink {
 public:
  static StatusOr<std::unique_ptr<OverlayVideoSink>> Open(const std::string& path,
                                                          const StreamInfo& stream,
                                                          const OverlayOptions& options,
                                                          bool several_people = false);

  Status Write(const FrameResult& result) override;
  Status Finish() override;
  std::vector<std::string> files() const override;

 private:
  OverlayVideoSink(std::string path, std::unique_ptr<VideoFileWriter> writer,
                   const OverlayOptions& options, bool several_people)
      : path_(std::move(path)),
        writer_(std::move(writer)),
        options_(options),
        several_people_(several_people) {}

  std::string path_;
  std::unique_ptr<VideoFileWriter> writer_;
  OverlayOptions options_;
  bool several_people_;
  bool finished_ = false;
};

// Checks that a display is reachable for a highgui window, before any window is opened (Qt
// aborts the process without one).
Status CheckDisplayAvailable();

// The same overlay shown live in a window (q, Esc or closing the window asks the run to stop).
class WindowSink : public FrameSink {
 public:
  // Fails (kFailedPrecondition) without a graphical session. The window opens with the first frame.
  static StatusOr<std::unique_ptr<WindowSink>> Open(const std::string& title,
                                                    const OverlayOptions& options,
                                                    bool several_people = false);
  ~WindowSink() override;

  Status Write(const FrameResult& result) override;
  Status Finish() override { return OkStatus(); }
  bool quit_requested() const override { return quit_requested_; }

 private:
  WindowSink(std::string title, const OverlayOptions& options, bool several_people)
      : title_(std::move(title)), options_(options), several_people_(several_people) {}

  std::string title_;
  OverlayOptions options_;
  bool several_people_;
  bool window_open_ = false;
  bool quit_requested_ = false;
};

}  // namespace vnect
