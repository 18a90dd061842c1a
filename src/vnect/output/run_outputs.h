#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vnect/core/status.h"
#include "vnect/output/frame_sink.h"
#include "vnect/output/sink_list.h"
#include "vnect/stream/vmc_sender.h"
#include "vnect/stream/websocket_server.h"
#include "vnect/video/overlay.h"

namespace vnect {

// The outputs of `vnect run` (docs/run.md, "Outputs"); any combination.
struct RunOutputsOptions {
  // Pose lines (docs/data_formats.md), one per frame; empty = none.
  std::string json_path;
  // The skeleton's motion as BVH; empty = none.
  std::string bvh_path;
  // Write the BVH in the floor frame once the floor is known (--bvh-frame world, the default), or
  // in the camera's frame (--bvh-frame camera).
  bool bvh_floor_frame = true;
  // The motion as binary glTF with the skinned mannequin, and as VRM Animation
  // (docs/animation_formats.md); empty = none.
  std::string gltf_path;
  std::string vrma_path;
  // Overlay video (.mp4/.mov/.mkv/.avi): the frame with the 2D skeleton and a 3D view; empty = none.
  std::string overlay_path;
  // Show the overlay in a window (needs a display).
  bool display = false;
  // Window title for `display`.
  std::string window_title = "vnect";
  OverlayOptions overlay;
  // Stream every pose to a VMC receiver (OSC over UDP); unset = none.
  std::optional<VmcSenderOptions> vmc;
  // Send VMC's root in the floor frame once the floor is known (--vmc-frame world, the default), or
  // in the camera's frame (--vmc-frame camera).
  bool vmc_floor_frame = true;
  // Serve every pose line to WebSocket clients; unset = none.
  std::optional<WebSocketServerOptions> websocket;
  // People followed at once (--max-people). Above 1 every output takes its several-people form
  // (docs/data_formats.md): people lines, one BVH per person (out.<id>.bvh), everyone drawn.
  int max_people = 1;
  // The person VMC streams when several are followed (--vmc-person); unset = the lowest id in view.
  std::optional<int> vmc_person;

  Status Validate() const;
  bool HasOutput() const {
    return !json_path.empty() || !bvh_path.empty() || !gltf_path.empty() || !vrma_path.empty() ||
           !overlay_path.empty() || display ||
           vmc.has_value() || websocket.has_value();
  }
};

// Opens every output `options` asks for as one SinkList: files as temporaries, the window's display
// checked, sockets bound; the first that fails is returned and nothing is left behind.
StatusOr<std::unique_ptr<SinkList>> OpenRunOutputs(const RunOutputsOptions& options,
                                                   const StreamInfo& stream);

}  // namespace vnect
