#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "vnect/core/pose.h"
#include "vnect/geometry/camera.h"
#include "vnect/regressor/person_estimate.h"
#include "vnect/skeleton/skeleton.h"
#include "vnect/video/frame.h"

namespace vnect {

// Wall time of each stage for one frame, µs.
struct StageTimes {
  int64_t decode_us = 0;     // FrameSource::Next(): decoding (and, live, waiting for the camera).
  int64_t regressor_us = 0;  // PoseRegressor::Process(): person localisation + CNN.
  int64_t hands_us = 0;      // Of regressor_us: the hand path (--hands), everyone's hands.
  int64_t back_end_us = 0;   // PoseBackEnd::Process(): filters, retarget, fit, filter; everyone's.
  // The sinks' output writing, and the time from the start of decoding to the end of it. Known only
  // once every sink has written the frame: sinks see 0; the pipeline's observer and summary see
  // the real values.
  int64_t sink_us = 0;
  int64_t latency_us = 0;
};

// One person in one frame: what the regressor found and what their back end fitted.
struct PersonResult {
  int track_id = 0;        // The regressor's id for the person (PersonEstimate::track_id).
  PersonEstimate estimate;  // The regressor's raw output for them (K_t, P^L_t, all landmarks).
  // Their back end's output: kDetected or kTracked, or kUntracked when it had too little to fit.
  SkeletonPose pose;
  // The skeleton `pose` was fitted with, as the person's back end holds it after this frame
  // (calibration replaces the default proportions once). A new object exactly when it changed,
  // so a sink can compare pointers.
  std::shared_ptr<const Skeleton> skeleton;
};

// Everything the pipeline knows about one frame, handed to every sink (docs/architecture.md, "The
// data model"). A sink takes what it needs from here, never from a stage.
struct FrameResult {
  Frame frame;
  // Every person in view this frame, in the regressor's order; empty when nobody is.
  std::vector<PersonResult> people;
  // The skeleton a person who appears starts with (the back ends' default proportions): what an
  // output that needs a skeleton uses while nobody has been in view. Set in every frame.
  std::shared_ptr<const Skeleton> new_person_skeleton;
  // The camera of the fit (intrinsics and lens distortion), shared by everyone. Set in every frame.
  std::shared_ptr<const PinholeCamera> camera;
  // The regressor ran the hand path (--hands): every person's estimate.hands is as it found them.
  bool hand_path = false;
  StageTimes times;
};

}  // namespace vnect
