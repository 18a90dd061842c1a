#include "vnect/pipeline/run_outputs.h"

#include <cstdlib>
#include <filesystem>

#include <opencv2/highgui.hpp>

#include "vnect/io/pose_jsonl.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

Status CheckNotAFolder(const std::string& path, const char* flag) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    return InvalidArgumentError(std::string(flag) + " '" + path +
                                "' is a folder; give a file name");
  }
  return OkStatus();
}

}  // namespace

Status RunOutputsOptions::Validate() const {
  if (!json_path.empty()) VNECT_RETURN_IF_ERROR(CheckNotAFolder(json_path, "--json"));
  if (!overlay_path.empty()) VNECT_RETURN_IF_ERROR(CheckNotAFolder(overlay_path, "--overlay"));
  if (vmc) VNECT_RETURN_IF_ERROR(vmc->Validate());
  if (websocket) VNECT_RETURN_IF_ERROR(websocket->Validate());
  return overlay.Validate();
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

StatusOr<std::unique_ptr<RunOutputs>> RunOutputs::Open(const RunOutputsOptions& options,
                                                       double fps, cv::Size frame_size,
                                                       const cv::Matx33d& camera_matrix) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  if (options.display) VNECT_RETURN_IF_ERROR(CheckDisplayAvailable());
  std::unique_ptr<RunOutputs> outputs(new RunOutputs());
  outputs->options_ = options;
  outputs->camera_matrix_ = camera_matrix;
  if (!options.json_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(AtomicOutputFile json, AtomicOutputFile::Open(options.json_path));
    outputs->json_.emplace(std::move(json));
  }
  if (!options.overlay_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(outputs->overlay_,
                           VideoFileWriter::Open(options.overlay_path, fps, frame_size));
  }
  if (options.vmc) {
    VNECT_ASSIGN_OR_RETURN(const Skeleton skeleton, Skeleton::Default(options.person_height_mm));
    VNECT_ASSIGN_OR_RETURN(outputs->vmc_, VmcSender::Create(*options.vmc, skeleton));
  }
  if (options.websocket) {
    VNECT_ASSIGN_OR_RETURN(outputs->websocket_, WebSocketServer::Create(*options.websocket));
  }
  return outputs;
}

RunOutputs::~RunOutputs() {
  if (window_open_) cv::destroyWindow(options_.window_title);
}

Status RunOutputs::Write(const FrameResult& result) {
  if (json_) WritePoseLine(result.pose, json_->stream());
  if (vmc_) vmc_->Send(result.pose);
  if (websocket_) websocket_->Broadcast(result.pose);
  if (overlay_ || options_.display) {
    cv::Mat picture = DrawOverlay(result.frame.bgr, result.pose, camera_matrix_, options_.overlay);
    if (overlay_) VNECT_RETURN_IF_ERROR(overlay_->Write(picture));
    if (options_.display) {
      if (!window_open_) {
        cv::namedWindow(options_.window_title, cv::WINDOW_AUTOSIZE);
        window_open_ = true;
      }
      cv::imshow(options_.window_title, picture);
      int key = cv::waitKey(1);
      if (key == 'q' || key == 27 ||
          cv::getWindowProperty(options_.window_title, cv::WND_PROP_VISIBLE) < 1) {
        quit_requested_ = true;
      }
    }
  }
  return OkStatus();
}

Status RunOutputs::Finish() {
  if (json_) {
    VNECT_RETURN_IF_ERROR(json_->Commit());
    json_.reset();
  }
  if (overlay_) {
    VNECT_RETURN_IF_ERROR(overlay_->Finish());
    overlay_.reset();
  }
  return OkStatus();
}

}  // namespace vnect
