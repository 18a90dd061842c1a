#pragma once

#include <functional>
#include <memory>

#include "vnect/core/observation.h"
#include "vnect/core/pose.h"
#include "vnect/core/status.h"
#include "vnect/geometry/camera.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// The stages after the CNN as the pipeline drives them (paper §4.2: filters, retargeting,
// skeleton fit, global filter) for one person: one observation in, the frame's skeleton out.
// Each tracked person has their own (FrameProcessor). The production
// implementation wraps SkeletonTracker (skeleton_tracker_back_end.h); the interface exists so the
// pipeline's scheduling can be tested without a fitter.
class PoseBackEnd {
 public:
  virtual ~PoseBackEnd() = default;
  // `observation` is of a frame where the regressor found the person. The pose's state is
  // kTracked (a skeleton) or kUntracked (too little to fit); the frame processor decides
  // kDetected.
  virtual StatusOr<SkeletonPose> Process(const Observation& observation) = 0;
  // Forgets all temporal state (filters, warm start): the next Process() initialises afresh.
  // Called when the person is lost. Keeps the skeleton (their calibration).
  virtual void Reset() = 0;
  // The skeleton the poses are fitted with, as it is after the last Process() (calibration
  // replaces the default proportions once).
  virtual const Skeleton& skeleton() const = 0;
  // The camera of the fit.
  virtual const PinholeCamera& camera() const = 0;
};

// Makes the back end of a person who appears; an error (bad options) fails the run.
using BackEndFactory = std::function<StatusOr<std::unique_ptr<PoseBackEnd>>()>;

}  // namespace vnect
