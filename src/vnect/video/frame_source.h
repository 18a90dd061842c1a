#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <opencv2/core.hpp>

#include "vnect/core/status.h"
#include "vnect/video/frame.h"

namespace vnect {

// What an input string names (see ClassifyInput).
enum class InputKind {
  kVideoFile,      // A file OpenCV's FFmpeg backend decodes.
  kCamera,         // A V4L2 camera index ("0" = /dev/video0).
  kImageFolder,    // A directory: its image files in name order.
  kImageGlob,      // A pattern with * ? or [: the matching image files in name order.
  kImageFile,      // A single image: a one-frame stream.
  kStream,         // An rtsp://, http:// ... URL.
};

const char* InputKindName(InputKind kind);

// Decides what `input` names, without opening it (a missing path is still a kVideoFile: opening
// it reports it missing).
InputKind ClassifyInput(const std::string& input);

struct FrameSourceOptions {
  // Frames of the source skipped before the first one returned (--start).
  int64_t start_frame = 0;
  // Most frames returned; -1 = until the source ends (--max-frames).
  int64_t max_frames = -1;
  // Frame rate that timestamps image sequences, and videos whose container says none, frames/s.
  double fallback_fps = 30.0;
  // Plays files and image sequences at their own frame rate (--realtime): Next() waits until each
  // frame's timestamp has come on the steady clock, and the source counts as live, so a consumer
  // that falls behind drops frames as with a camera. For replaying a recording into live outputs
  // (VMC, WebSocket) as if it were filmed now. Cameras and streams are live anyway.
  bool realtime = false;
  // Cameras and streams: when the device or server stops delivering frames (unplugged, the sender
  // quit, the network dropped or stalled), reopen it with a growing pause (0.25 s doubling to 8 s)
  // until it answers again or Cancel() is called (--reconnect). Without it that loss ends the
  // stream with an error.
  bool reconnect = false;

  Status Validate() const;
};

// A stream of frames from a video file, camera, image sequence or URL, through OpenCV.
// Opening checks the input fully (exists, decodes, has at least one frame) so that callers fail
// before doing any work. Thread-compatible.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  // The next frame, std::nullopt at the end of the stream (after max_frames, at a file's end, or
  // after Cancel()), or an error naming the frame: an image of a sequence that does not decode; a
  // video that ends before the frame count its container states (truncated, or corrupt from
  // there: kDataLoss); a camera or stream that stopped delivering, without `reconnect`
  // (kUnavailable).
  StatusOr<std::optional<Frame>> Next();

  // Thread-safe and async-signal-safe: a source waiting to reconnect gives up, and the stream ends
  // (Next() returns std::nullopt) instead of reporting the loss.
  void Cancel() { cancelled_.store(true); }
  // Times a camera or stream was reopened after it stopped delivering (with `reconnect`).
  int64_t reconnects() const { return reconnects_; }

  // Live sources (cameras, URLs, and files played with `realtime`) produce frames on their own
  // clock: a consumer that falls behind must drop frames. Other files and image sequences wait
  // for the consumer.
  bool live() const { return captures_live() || options_.realtime; }
  InputKind kind() const { return kind_; }
  cv::Size frame_size() const { return frame_size_; }
  // Frames per second the source states (or the fallback).
  double fps() const { return fps_; }
  // Frames Next() will return, when known in advance (files, sequences); -1 otherwise.
  int64_t expected_frames() const { return expected_frames_; }
  // The input as the user gave it, for messages.
  const std::string& description() const { return description_; }

 protected:
  FrameSource(InputKind kind, std::string description, const FrameSourceOptions& options)
      : kind_(kind), description_(std::move(description)), options_(options) {}

  // Decodes the source's next frame into `bgr` and says its timestamp if the source knows one
  // (std::nullopt: derive from the frame rate). Returns false at the end of the stream.
  virtual StatusOr<bool> Decode(cv::Mat& bgr, std::optional<int64_t>& source_timestamp_us) = 0;
  // Moves past the next frame without decoding it fully; false at the end of the stream.
  virtual StatusOr<bool> Skip() = 0;

  // Called by Open(): skips options_.start_frame frames and decodes the first one, so that an
  // empty stream or a start past the end fails at open time.
  Status Prime(int64_t source_frames);

  // Cameras and streams: frames arrive on the device's clock and are timestamped on arrival.
  bool captures_live() const { return kind_ == InputKind::kCamera || kind_ == InputKind::kStream; }
  bool cancelled() const { return cancelled_.load(); }

  InputKind kind_;
  std::string description_;
  FrameSourceOptions options_;
  cv::Size frame_size_;
  double fps_ = 0.0;
  int64_t expected_frames_ = -1;
  int64_t reconnects_ = 0;

 private:
  friend StatusOr<std::unique_ptr<FrameSource>> OpenFrameSource(const std::string&,
                                                               const FrameSourceOptions&);
  std::optional<Frame> primed_;  // The first frame, decoded by Prime().
  int64_t next_index_ = 0;       // Source index of the next frame Decode() gives.
  int64_t returned_ = 0;         // Frames Next() has returned.
  int64_t last_timestamp_us_ = -1;
  std::optional<int64_t> first_source_timestamp_us_;
  // Frames the file's container states (Prime()'s source_frames), -1 when unknown.
  int64_t container_frames_ = -1;
  std::atomic<bool> cancelled_{false};

  // For `realtime`: the steady-clock time (µs) at which the first frame was returned, and its
  // timestamp.
  std::optional<std::pair<int64_t, int64_t>> realtime_origin_us_;

  StatusOr<std::optional<Frame>> DecodeFrame();
  // Why Decode() ran out before the stream's end may be taken as normal: the error for a file
  // shorter than its container says, or a live source that stopped; OK for a normal end.
  Status CheckEndOfStream() const;
  // For `realtime`: sleeps until the frame with this timestamp is due.
  void WaitUntilDue(int64_t timestamp_us);
};

// Opens `input`: a video file, a camera index ("0"), a folder of images, a glob ("dir/*.png"),
// an image file, or a URL (rtsp://, http://, https://). Images of a sequence that differ in size
// from its first are letterboxed onto the first's size (a stream has one size). Errors: kNotFound (missing file or
// camera, glob matching nothing), kInvalidArgument (not a video or image), kOutOfRange (no frames,
// or --start past the end), kUnavailable (a URL that does not answer).
StatusOr<std::unique_ptr<FrameSource>> OpenFrameSource(const std::string& input,
                                                       const FrameSourceOptions& options);

}  // namespace vnect
