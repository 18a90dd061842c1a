#include "vnect/video/frame_source.h"

#include <glob.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace vnect {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 10> kImageExtensions = {
    ".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".ppm", ".pgm", ".pnm"};

bool HasImageExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(kImageExtensions.begin(), kImageExtensions.end(), ext) != kImageExtensions.end();
}

bool IsAllDigits(const std::string& s) {
  return !s.empty() && s.size() < 6 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Converts whatever OpenCV decoded (grey, BGRA, 16-bit) to 8-bit BGR.
cv::Mat ToBgr8(const cv::Mat& image) {
  cv::Mat bgr = image;
  if (bgr.depth() != CV_8U) {
    double scale = bgr.depth() == CV_16U ? 1.0 / 257.0 : 1.0;
    bgr.convertTo(bgr, CV_8U, scale);
  }
  if (bgr.channels() == 1) cv::cvtColor(bgr, bgr, cv::COLOR_GRAY2BGR);
  if (bgr.channels() == 4) cv::cvtColor(bgr, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

// Scales `image` to fit `size` keeping its aspect ratio, centred on black: a sequence of photos
// of different sizes becomes a stream of one size, as a camera would give.
cv::Mat Letterbox(const cv::Mat& image, cv::Size size) {
  const double scale = std::min(static_cast<double>(size.width) / image.cols,
                                static_cast<double>(size.height) / image.rows);
  cv::Size scaled(std::max(1, static_cast<int>(std::lround(image.cols * scale))),
                  std::max(1, static_cast<int>(std::lround(image.rows * scale))));
  scaled.width = std::min(scaled.width, size.width);
  scaled.height = std::min(scaled.height, size.height);
  cv::Mat canvas(size, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Rect target((size.width - scaled.width) / 2, (size.height - scaled.height) / 2, scaled.width,
                  scaled.height);
  cv::resize(image, canvas(target), scaled, 0, 0, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
  return canvas;
}

int64_t SteadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// How long a stream may go without a packet before it counts as stalled (OpenCV's default is
// 30 s, long enough for a user to think the program hung), and how long connecting may take.
constexpr int kStreamReadTimeoutMs = 5000;
constexpr int kStreamOpenTimeoutMs = 10000;

// Pauses between reconnection attempts: from the first, doubling up to the last.
constexpr std::chrono::milliseconds kFirstReconnectPause{250};
constexpr std::chrono::milliseconds kLongestReconnectPause{8000};

// Opens a video file, camera or URL; the errors say what to check.
StatusOr<cv::VideoCapture> OpenCaptureDevice(InputKind kind, const std::string& input) {
  cv::VideoCapture capture;
  if (kind == InputKind::kCamera) {
    std::string device = "/dev/video" + input;
    if (!fs::exists(device)) {
      return NotFoundError("camera " + input + " not found: " + device +
                           " does not exist (is a camera plugged in? `ls /dev/video*`)");
    }
    if (!capture.open(std::stoi(input), cv::CAP_V4L2)) {
      return UnavailableError("camera " + input + " (" + device +
                              ") cannot be opened: in use, or no permission (group 'video')");
    }
  } else if (kind == InputKind::kStream) {
    const std::vector<int> params = {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, kStreamOpenTimeoutMs,
                                     cv::CAP_PROP_READ_TIMEOUT_MSEC, kStreamReadTimeoutMs};
    if (!capture.open(input, cv::CAP_FFMPEG, params)) {
      return UnavailableError("cannot open stream '" + input +
                              "': the server does not answer or the URL is wrong");
    }
  } else {
    std::error_code ec;
    if (!fs::exists(input, ec)) return NotFoundError("input '" + input + "' does not exist");
    if (!fs::is_regular_file(input, ec)) {
      return InvalidArgumentError("input '" + input + "' is not a regular file");
    }
    if (!capture.open(input, cv::CAP_FFMPEG)) {
      return InvalidArgumentError("'" + input +
                                  "' is not a video OpenCV can decode (nor an image file)");
    }
  }
  return capture;
}

// A video file, camera or URL through cv::VideoCapture.
class CaptureSource : public FrameSource {
 public:
  CaptureSource(InputKind kind, std::string description, const FrameSourceOptions& options,
                cv::VideoCapture capture)
      : FrameSource(kind, std::move(description), options), capture_(std::move(capture)) {
    frame_size_ = cv::Size(static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                           static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT)));
    double fps = capture_.get(cv::CAP_PROP_FPS);
    fps_ = (std::isfinite(fps) && fps > 0.5 && fps < 1000.0) ? fps : options.fallback_fps;
  }

  // Frames the container says it holds; -1 when it does not say (cameras, streams).
  int64_t ContainerFrames() {
    if (captures_live()) return -1;
    double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    return std::isfinite(n) && n > 0 ? static_cast<int64_t>(n) : -1;
  }

 protected:
  StatusOr<bool> Decode(cv::Mat& bgr, std::optional<int64_t>& source_timestamp_us) override {
    cv::Mat image;
    // The end of a file (FrameSource checks it against the container's count); for a camera or
    // stream, the device or server stopped (unplugged, the sender quit, the network dropped or
    // stalled for kStreamReadTimeoutMs).
    bool got = capture_.read(image) && !image.empty();
    while (!got && captures_live() && options_.reconnect && Reconnect()) {
      got = capture_.read(image) && !image.empty();
    }
    if (!got) return false;
    if (captures_live()) {
      // Cameras and streams: the time the frame arrived, on the steady clock.
      if (!clock_origin_us_) clock_origin_us_ = SteadyMicros();
      source_timestamp_us = SteadyMicros() - *clock_origin_us_;
    } else {
      // Files: the frame's presentation time as the container says it.
      double msec = capture_.get(cv::CAP_PROP_POS_MSEC);
      if (std::isfinite(msec) && msec >= 0) source_timestamp_us = std::llround(msec * 1000.0);
    }
    bgr = ToBgr8(image);
    return true;
  }

  StatusOr<bool> Skip() override { return capture_.grab(); }

 private:
  // Pauses (growing with each failed attempt), then reopens the device or URL. False once
  // Cancel() was called; true when it opened (its first read may still fail: then call again).
  bool Reconnect() {
    capture_.release();
    while (!cancelled()) {
      LOG(WARNING) << description_ << " stopped delivering frames; reconnecting in "
                   << reconnect_pause_.count() << " ms";
      if (!SleepUnlessCancelled(reconnect_pause_)) return false;
      reconnect_pause_ = std::min(reconnect_pause_ * 2, kLongestReconnectPause);
      StatusOr<cv::VideoCapture> reopened = OpenCaptureDevice(kind_, description_);
      if (reopened.ok()) {
        capture_ = std::move(*reopened);
        reconnect_pause_ = kFirstReconnectPause;
        ++reconnects_;
        LOG(WARNING) << description_ << " reconnected";
        return true;
      }
    }
    return false;
  }

  // False when Cancel() cut the pause short.
  bool SleepUnlessCancelled(std::chrono::milliseconds pause) {
    constexpr std::chrono::milliseconds kPoll{50};
    for (auto slept = std::chrono::milliseconds(0); slept < pause; slept += kPoll) {
      if (cancelled()) return false;
      std::this_thread::sleep_for(kPoll);
    }
    return !cancelled();
  }

  cv::VideoCapture capture_;
  std::optional<int64_t> clock_origin_us_;
  std::chrono::milliseconds reconnect_pause_ = kFirstReconnectPause;
};

// Still images from a folder, a glob or a single file, timestamped at options.fallback_fps.
class ImageSequenceSource : public FrameSource {
 public:
  ImageSequenceSource(InputKind kind, std::string description, const FrameSourceOptions& options,
                      std::vector<std::string> paths)
      : FrameSource(kind, std::move(description), options), paths_(std::move(paths)) {
    fps_ = options.fallback_fps;
  }

  int64_t size() const { return static_cast<int64_t>(paths_.size()); }

 protected:
  StatusOr<bool> Decode(cv::Mat& bgr, std::optional<int64_t>& /*source_timestamp_us*/) override {
    if (next_ >= paths_.size()) return false;
    const std::string& path = paths_[next_++];
    cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    if (image.empty()) {
      return InvalidArgumentError("cannot decode image '" + path + "' (" + description_ + ")");
    }
    bgr = ToBgr8(image);
    if (frame_size_.empty()) frame_size_ = bgr.size();
    if (bgr.size() != frame_size_) bgr = Letterbox(bgr, frame_size_);
    return true;
  }

  StatusOr<bool> Skip() override {
    if (next_ >= paths_.size()) return false;
    ++next_;
    return true;
  }

 private:
  std::vector<std::string> paths_;
  size_t next_ = 0;
};

StatusOr<std::vector<std::string>> ListImageFolder(const std::string& dir) {
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && HasImageExtension(entry.path())) {
      paths.push_back(entry.path().string());
    }
  }
  if (ec) return NotFoundError("cannot list folder '" + dir + "': " + ec.message());
  if (paths.empty()) {
    return NotFoundError("folder '" + dir +
                         "' holds no image files (.jpg, .png, .bmp, .tif, .webp, .ppm)");
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

StatusOr<std::vector<std::string>> ExpandGlob(const std::string& pattern) {
  glob_t matches{};
  int rc = ::glob(pattern.c_str(), 0, nullptr, &matches);
  std::vector<std::string> paths;
  if (rc == 0) {
    for (size_t i = 0; i < matches.gl_pathc; ++i) {
      fs::path path(matches.gl_pathv[i]);
      if (fs::is_regular_file(path) && HasImageExtension(path)) paths.push_back(path.string());
    }
  }
  globfree(&matches);
  if (paths.empty()) return NotFoundError("no image files match '" + pattern + "'");
  std::sort(paths.begin(), paths.end());
  return paths;
}

StatusOr<std::unique_ptr<FrameSource>> OpenCapture(InputKind kind, const std::string& input,
                                                    const FrameSourceOptions& options,
                                                    int64_t* container_frames) {
  VNECT_ASSIGN_OR_RETURN(cv::VideoCapture capture, OpenCaptureDevice(kind, input));
  auto source = std::make_unique<CaptureSource>(kind, input, options, std::move(capture));
  *container_frames = source->ContainerFrames();
  return std::unique_ptr<FrameSource>(std::move(source));
}

}  // namespace

const char* InputKindName(InputKind kind) {
  switch (kind) {
    case InputKind::kVideoFile: return "video file";
    case InputKind::kCamera: return "camera";
    case InputKind::kImageFolder: return "image folder";
    case InputKind::kImageGlob: return "image glob";
    case InputKind::kImageFile: return "image file";
    case InputKind::kStream: return "stream";
  }
  return "?";
}

InputKind ClassifyInput(const std::string& input) {
  if (IsAllDigits(input)) return InputKind::kCamera;
  if (input.find("://") != std::string::npos) return InputKind::kStream;
  std::error_code ec;
  if (fs::is_directory(input, ec)) return InputKind::kImageFolder;
  if (!fs::exists(input, ec) && input.find_first_of("*?[") != std::string::npos) {
    return InputKind::kImageGlob;
  }
  if (HasImageExtension(input) && fs::is_regular_file(input, ec)) return InputKind::kImageFile;
  return InputKind::kVideoFile;
}

Status FrameSourceOptions::Validate() const {
  if (start_frame < 0) return InvalidArgumentError("--start must be >= 0");
  if (max_frames < -1 || max_frames == 0) {
    return InvalidArgumentError("--max-frames must be positive (or -1 for all frames)");
  }
  if (!(fallback_fps > 0.0 && fallback_fps <= 1000.0)) {
    return InvalidArgumentError("--fps must be in (0, 1000]");
  }
  return OkStatus();
}

StatusOr<std::optional<Frame>> FrameSource::DecodeFrame() {
  Frame frame;
  std::optional<int64_t> source_timestamp_us;
  VNECT_ASSIGN_OR_RETURN(bool got, Decode(frame.bgr, source_timestamp_us));
  if (!got) {
    VNECT_RETURN_IF_ERROR(CheckEndOfStream());
    return std::optional<Frame>();
  }
  frame.index = next_index_++;
  const double period_us = 1e6 / fps_;
  int64_t timestamp_us = source_timestamp_us.value_or(std::llround(frame.index * period_us));
  // Containers with broken or repeated timestamps (and --start on a stream) must not produce a
  // non-increasing clock: downstream filters divide by the time step.
  if (timestamp_us <= last_timestamp_us_) {
    timestamp_us = last_timestamp_us_ + std::max<int64_t>(1, std::llround(period_us));
  }
  last_timestamp_us_ = timestamp_us;
  frame.timestamp_us = timestamp_us;
  return std::optional<Frame>(std::move(frame));
}

Status FrameSource::CheckEndOfStream() const {
  // Before the first frame Prime() says the source has none; Cancel() asked for the end.
  if (next_index_ == 0 || cancelled()) return OkStatus();
  if (kind_ == InputKind::kCamera) {
    return UnavailableError("camera " + description_ + " stopped delivering frames at frame " +
                            std::to_string(next_index_) +
                            " (unplugged?); --reconnect waits for it to come back");
  }
  if (kind_ == InputKind::kStream) {
    return UnavailableError("stream '" + description_ + "' stopped delivering frames at frame " +
                            std::to_string(next_index_) + " (the sender stopped, or the network " +
                            "dropped or stalled); --reconnect waits for it to come back");
  }
  // A container's count is exact when it states one (MP4, MOV) and estimated from the duration
  // otherwise (MKV, WebM), where it may overshoot by a frame.
  constexpr int64_t kEstimatedCountSlack = 1;
  const std::string frames_read =
      "frames " + std::to_string(options_.start_frame) + "-" + std::to_string(next_index_ - 1);
  if (kind_ == InputKind::kVideoFile && container_frames_ > 0 &&
      next_index_ + kEstimatedCountSlack < container_frames_) {
    return DataLossError("'" + description_ + "' cannot be decoded from frame " +
                         std::to_string(next_index_) + " on, though its container states " +
                         std::to_string(container_frames_) +
                         " frames: the file is truncated or corrupt there (" + frames_read +
                         " were read)");
  }
  return OkStatus();
}

Status FrameSource::Prime(int64_t source_frames) {
  container_frames_ = source_frames;
  for (int64_t i = 0; i < options_.start_frame; ++i) {
    VNECT_ASSIGN_OR_RETURN(bool skipped, Skip());
    if (!skipped) {
      return OutOfRangeError("'" + description_ + "' has only " + std::to_string(i) +
                             " frames, fewer than --start " + std::to_string(options_.start_frame));
    }
    ++next_index_;
  }
  VNECT_ASSIGN_OR_RETURN(primed_, DecodeFrame());
  if (!primed_) {
    if (options_.start_frame > 0) {
      return OutOfRangeError("'" + description_ + "' has no frames after --start " +
                             std::to_string(options_.start_frame));
    }
    return OutOfRangeError("'" + description_ + "' has no frames");
  }
  if (frame_size_.empty() || frame_size_ != primed_->bgr.size()) frame_size_ = primed_->bgr.size();
  if (source_frames >= 0) {
    expected_frames_ = std::max<int64_t>(1, source_frames - options_.start_frame);
    if (options_.max_frames > 0) expected_frames_ = std::min(expected_frames_, options_.max_frames);
  }
  return OkStatus();
}

StatusOr<std::optional<Frame>> FrameSource::Next() {
  if (options_.max_frames > 0 && returned_ >= options_.max_frames) return std::optional<Frame>();
  std::optional<Frame> frame;
  if (primed_) {
    frame = std::move(primed_);
    primed_.reset();
  } else {
    VNECT_ASSIGN_OR_RETURN(frame, DecodeFrame());
  }
  if (frame) {
    ++returned_;
    if (options_.realtime && !captures_live()) WaitUntilDue(frame->timestamp_us);
  }
  return frame;
}

void FrameSource::WaitUntilDue(int64_t timestamp_us) {
  if (!realtime_origin_us_) {
    realtime_origin_us_.emplace(SteadyMicros(), timestamp_us);
    return;
  }
  const auto [origin_clock_us, origin_timestamp_us] = *realtime_origin_us_;
  const int64_t due_us = origin_clock_us + (timestamp_us - origin_timestamp_us);
  const int64_t wait_us = due_us - SteadyMicros();
  if (wait_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(wait_us));
}

StatusOr<std::unique_ptr<FrameSource>> OpenFrameSource(const std::string& input,
                                                       const FrameSourceOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (input.empty()) return InvalidArgumentError("--input is empty");
  InputKind kind = ClassifyInput(input);
  std::unique_ptr<FrameSource> source;
  int64_t source_frames = -1;
  switch (kind) {
    case InputKind::kImageFolder:
    case InputKind::kImageGlob:
    case InputKind::kImageFile: {
      std::vector<std::string> paths;
      if (kind == InputKind::kImageFolder) {
        VNECT_ASSIGN_OR_RETURN(paths, ListImageFolder(input));
      } else if (kind == InputKind::kImageGlob) {
        VNECT_ASSIGN_OR_RETURN(paths, ExpandGlob(input));
      } else {
        paths = {input};
      }
      auto sequence =
          std::make_unique<ImageSequenceSource>(kind, input, options, std::move(paths));
      source_frames = sequence->size();
      source = std::move(sequence);
      break;
    }
    case InputKind::kVideoFile:
    case InputKind::kCamera:
    case InputKind::kStream: {
      VNECT_ASSIGN_OR_RETURN(source, OpenCapture(kind, input, options, &source_frames));
      break;
    }
  }
  VNECT_RETURN_IF_ERROR(source->Prime(source_frames));
  return source;
}

}  // namespace vnect
