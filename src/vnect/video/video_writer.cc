#include "vnect/video/video_writer.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <opencv2/imgproc.hpp>

namespace vnect {
namespace {

namespace fs = std::filesystem;

StatusOr<int> FourccFor(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".mp4" || ext == ".mov" || ext == ".m4v" || ext == ".mkv") {
    return cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  }
  if (ext == ".avi") return cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  return InvalidArgumentError("video output '" + path.string() +
                              "': unknown extension (use .mp4, .mov, .mkv or .avi)");
}

// True when `path` opens as a video with `frames` frames (within one).
bool HoldsFrames(const std::string& path, int64_t frames) {
  cv::VideoCapture written(path, cv::CAP_FFMPEG);
  if (!written.isOpened()) return false;
  const double count = written.get(cv::CAP_PROP_FRAME_COUNT);
  return std::isfinite(count) && std::abs(count - static_cast<double>(frames)) <= 1.0;
}

}  // namespace

StatusOr<std::unique_ptr<VideoFileWriter>> VideoFileWriter::Open(const std::string& path,
                                                                 double fps, cv::Size frame_size) {
  if (!(fps > 0)) return InvalidArgumentError("video output '" + path + "': fps must be positive");
  if (frame_size.empty()) {
    return InvalidArgumentError("video output '" + path + "': empty frame size");
  }
  fs::path target(path);
  VNECT_ASSIGN_OR_RETURN(int fourcc, FourccFor(target));
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return NotFoundError("cannot write '" + path + "': folder '" + dir.string() +
                         "' does not exist");
  }
  if (fs::is_directory(target, ec)) {
    return InvalidArgumentError("cannot write '" + path + "': it is a folder");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    return FailedPreconditionError("cannot write '" + path + "': folder '" + dir.string() +
                                   "' is not writable");
  }
  // Same folder (so the rename is atomic), same extension (FFmpeg picks the container by it).
  fs::path temp = dir / ("." + target.stem().string() + ".partial-" + std::to_string(::getpid()) +
                         target.extension().string());
  std::unique_ptr<VideoFileWriter> writer(new VideoFileWriter(path, temp.string(), frame_size));
  if (!writer->writer_.open(temp.string(), cv::CAP_FFMPEG, fourcc, fps, frame_size, true)) {
    return UnavailableError("cannot open a video encoder for '" + path + "'");
  }
  return writer;
}

VideoFileWriter::~VideoFileWriter() {
  if (!finished_) {
    writer_.release();
    std::error_code ec;
    fs::remove(temp_path_, ec);
  }
}

Status VideoFileWriter::Write(const cv::Mat& bgr) {
  CHECK(!finished_) << "Write() after Finish()";
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    return InvalidArgumentError("video output '" + path_ + "': frame must be 8-bit BGR");
  }
  if (bgr.size() != size_) {
    cv::resize(bgr, resized_, size_, 0, 0, cv::INTER_AREA);
    writer_.write(resized_);
  } else {
    writer_.write(bgr);
  }
  ++frames_written_;
  return OkStatus();
}

Status VideoFileWriter::Finish() {
  CHECK(!finished_) << "Finish() called twice";
  writer_.release();
  std::error_code ec;
  // cv::VideoWriter reports no write error; a full disk shows in the file it left: an MP4 whose
  // index could not be written does not open, another container counts fewer frames (a count
  // estimated from the duration, as in MKV, may be one off).
  if (!HoldsFrames(temp_path_, frames_written_)) {
    fs::remove(temp_path_, ec);
    return DataLossError("writing the video '" + temp_path_ + "' failed (disk full, or over the " +
                         "file size limit?); '" + path_ + "' was not written");
  }
  fs::rename(temp_path_, path_, ec);
  if (ec) {
    fs::remove(temp_path_, ec);
    return InternalError("cannot move the finished video onto '" + path_ + "': " + ec.message());
  }
  finished_ = true;
  return OkStatus();
}

}  // namespace vnect
