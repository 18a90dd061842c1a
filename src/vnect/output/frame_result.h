#pragma once

#include <cstdint>
#include <memory>

#include "vnect/core/pose.h"
#include "vnect/geometry/camera.h"
#include "vnect/regressor/pose_regressor.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/video/frame.h"

namespace vnect {

// Wall time of each stage for one frame, µs.
struct StageTimes {
  int64_t decode_us = 0;     // FrameSource::Next(): decoding (and, live, waiting for the camera).
  int64_t regressor_us = 0;  // PoseRegressor::Process(): person localisation + CNN.
  int64_t back_end_us = 0;   // PoseBackEnd::Process(): filters, retarget, fit, filter.
  // The sinks' output writing, and the time from the start of decoding to the end of it. Known only
  // once every sink has written the frame: sinks see 0; the pipeline's observer and summary see
  // the real values.
  int64_t sink_us = 0;
  int64_t latency_us = 0;
};

// Everything the pipeline knows about one frame, handed to every sink (docs/architecture.md, "The
// data model"). A sink takes what it needs from here, never from a stage.
struct FrameResult {
  Frame frame;
  PoseEstimate estimate;  // The regressor's raw per-frame output (K_t, P^L_t).
  SkeletonPose pose;      // The back end's output; state kUntracked when nobody was found.
  // The skeleton `pose` was fitted with, as the back end holds it after this frame (calibration
  // replaces the default proportions once). A new object exactly when it changed, so a sink can
  // compare pointers. Set in every frame the pipeline hands out.
  std::shared_ptr<const Skeleton> skeleton;
  // The camera of the fit (intrinsics and lens distortion). Set in every frame likewise.
  std::shared_ptr<const PinholeCamera> camera;
  StageTimes times;
};

}  // namespace vnect
