#include "vnect/output/run_outputs.h"

#include <filesystem>

#include "vnect/output/bvh_sink.h"
#include "vnect/output/gltf_sink.h"
#include "vnect/output/jsonl_sink.h"
#include "vnect/output/overlay_sink.h"
#include "vnect/output/people_bvh_sink.h"
#include "vnect/output/vmc_sink.h"
#include "vnect/output/websocket_sink.h"

namespace vnect {
namespace {

Status CheckNotAFolder(const std::string& path, const char* flag) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return InvalidArgumentError(std::string(flag) + " '" + path +
                                "' is a folder; give a file name");
  }
  return OkStatus();
}

}  // namespace

Status RunOutputsOptions::Validate() const {
  if (!json_path.empty()) VNECT_RETURN_IF_ERROR(CheckNotAFolder(json_path, "--json"));
  if (!bvh_path.empty()) VNECT_RETURN_IF_ERROR(CheckNotAFolder(bvh_path, "--bvh"));
  if (!gltf_path.empty()) VNECT_RETURN_IF_ERROR(CheckNotAFolder(gltf_path, "--gltf"));
  if (!vrma_path.empty()) VNECT_RETURN_IF_ERROR(CheckNotAFolder(vrma_path, "--vrma"));
  if (!overlay_path.empty()) VNECT_RETURN_IF_ERROR(CheckNotAFolder(overlay_path, "--overlay"));
  if (vmc) VNECT_RETURN_IF_ERROR(vmc->Validate());
  if (websocket) VNECT_RETURN_IF_ERROR(websocket->Validate());
  if (max_people < 1) return InvalidArgumentError("--max-people must be >= 1");
  if (vmc_person && *vmc_person < 0) return InvalidArgumentError("--vmc-person must be an id >= 0");
  return overlay.Validate();
}

StatusOr<std::unique_ptr<SinkList>> OpenRunOutputs(const RunOutputsOptions& options,
                                                   const StreamInfo& stream) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  const bool several = options.max_people > 1;
  auto sinks = std::make_unique<SinkList>();
  // The window first: without a display it fails before any file is created.
  if (options.display) {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<WindowSink> window,
                           WindowSink::Open(options.window_title, options.overlay, several));
    sinks->Add(std::move(window));
  }
  if (!options.json_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<JsonlSink> json, JsonlSink::Open(options.json_path, several));
    sinks->Add(std::move(json));
  }
  if (!options.bvh_path.empty() && several) {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<PeopleBvhSink> bvh,
                           PeopleBvhSink::Open(options.bvh_path, stream, options.bvh_floor_frame));
    sinks->Add(std::move(bvh));
  } else if (!options.bvh_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<BvhSink> bvh, BvhSink::Open(options.bvh_path, stream,
                                                                      options.bvh_floor_frame));
    sinks->Add(std::move(bvh));
  }
  for (const auto& [path, format] : {std::pair{options.gltf_path, AnimationFormat::kGltf},
                                     std::pair{options.vrma_path, AnimationFormat::kVrma}}) {
    if (path.empty()) continue;
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<GltfSink> animation, GltfSink::Open(path, format, stream));
    sinks->Add(std::move(animation));
  }
  if (!options.overlay_path.empty()) {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<OverlayVideoSink> overlay,
                           OverlayVideoSink::Open(options.overlay_path, stream, options.overlay, several));
    sinks->Add(std::move(overlay));
  }
  if (options.vmc) {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<VmcSink> vmc,
                           VmcSink::Open(*options.vmc, options.vmc_floor_frame, options.vmc_person));
    sinks->Add(std::move(vmc));
  }
  if (options.websocket) {
    VNECT_ASSIGN_OR_RETURN(std::unique_ptr<WebSocketSink> websocket,
                           WebSocketSink::Open(*options.websocket, several));
    sinks->Add(std::move(websocket));
  }
  return sinks;
}

}  // namespace vnect
