#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "vnect/core/status.h"

namespace vnect {

// Writes frames to a video file atomically: frames go to a temporary file beside `path` that
// Finish() renames onto `path`; a writer destroyed without Finish() (an error, Ctrl-C unwinding)
// removes the temporary, so a file at `path` is always complete. Codec by extension: .mp4/.mov →
// MPEG-4 part 2 ('mp4v'), .avi → Motion JPEG, .mkv → 'mp4v' too. Frames of another size are
// resized to the first frame's. Thread-compatible.
class VideoFileWriter {
 public:
  // Checks that `path`'s folder exists and is writable and that the container/codec opens, so
  // that a bad --overlay fails before any work. `fps` > 0.
  static StatusOr<std::unique_ptr<VideoFileWriter>> Open(const std::string& path, double fps,
                                                         cv::Size frame_size);
  ~VideoFileWriter();

  Status Write(const cv::Mat& bgr);
  // Closes the file and moves it to its final path.
  Status Finish();

  int64_t frames_written() const { return frames_written_; }

 private:
  VideoFileWriter(std::string path, std::string temp_path, cv::Size size)
      : path_(std::move(path)), temp_path_(std::move(temp_path)), size_(size) {}

  std::string path_;
  std::string temp_path_;
  cv::Size size_;
  cv::VideoWriter writer_;
  cv::Mat resized_;
  int64_t frames_written_ = 0;
  bool finished_ = false;
};

}  // namespace vnect
