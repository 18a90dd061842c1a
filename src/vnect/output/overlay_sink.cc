#include "vnect/output/overlay_sink.h"

#include <cstdlib>

#include <opencv2/highgui.hpp>

#include "vnect/output/single_person.h"

namespace vnect {
namespace {

// The frame as both overlay sinks draw it: the single-person overlay, or everyone's.
cv::Mat DrawFrame(const FrameResult& result, const OverlayOptions& options, bool several_people) {
  if (!several_people) {
    return DrawOverlay(result.frame.bgr, SinglePersonPose(result), result.camera.get(), options);
  }
  std::vector<OverlayPerson> people;
  for (const PersonResult& person : result.people) {
    people.push_back(OverlayPerson{.id = person.track_id, .pose = &person.pose});
  }
  return DrawPeopleOverlay(result.frame.bgr, result.frame.index, people, result.camera.get(),
                           options);
}

}  // namespace

StatusOr<std::unique_ptr<OverlayVideoSink>> OverlayVideoSink::Open(const std::string& path,
                                                                   const StreamInfo& stream,
                                                                   const OverlayOptions& options,
                                                                   bool several_people) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  VNECT_ASSIGN_OR_RETURN(std::unique_ptr<VideoFileWriter> writer,
                         VideoFileWriter::Open(path, stream.fps, stream.frame_size));
  return std::unique_ptr<OverlayVideoSink>(
      new OverlayVideoSink(path, std::move(writer), options, several_people));
}

Status OverlayVideoSink::Write(const FrameResult& result) {
  return writer_->Write(DrawFrame(result, options_, several_people_));
}

Status OverlayVideoSink::Finish() {
  VNECT_RETURN_IF_ERROR(writer_->Finish());
  finished_ = true;
  return OkStatus();
}

std::vector<std::string> OverlayVideoSink::files() const {
  if (!finished_) return {};
  return {path_};
}

Status CheckDisplayAvailable() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 == nullptr || *x11 == '\0') && (wayland == nullptr || *wayland == '\0')) {
    return FailedPreconditionError(
        "--display needs a graphical session, but neither DISPLAY nor WAYLAND_DISPLAY is set "
        "(over ssh use `ssh -X`; or write --overlay out.mp4 instead)");
  }
  return OkStatus();
}

StatusOr<std::unique_ptr<WindowSink>> WindowSink::Open(const std::string& title,
                                                       const OverlayOptions& options,
                                                       bool several_people) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  VNECT_RETURN_IF_ERROR(CheckDisplayAvailable());
  return std::unique_ptr<WindowSink>(new WindowSink(title, options, several_people));
}

WindowSink::~WindowSink() {
  if (window_open_) cv::destroyWindow(title_);
}

Status WindowSink::Write(const FrameResult& result) {
  const cv::Mat picture = DrawFrame(result, options_, several_people_);
  if (!window_open_) {
    cv::namedWindow(title_, cv::WINDOW_AUTOSIZE);
    window_open_ = true;
  }
  cv::imshow(title_, picture);
  const int key = cv::waitKey(1);
  if (key == 'q' || key == 27 || cv::getWindowProperty(title_, cv::WND_PROP_VISIBLE) < 1) {
    quit_requested_ = true;
  }
  return OkStatus();
}

}  // namespace vnect
