#pragma once

#include "vnect/core/observation.h"
#include "vnect/core/pose.h"
#include "vnect/core/status.h"

namespace vnect {

// The stages after the CNN as the pipeline drives them (paper §4.2: filters, retargeting,
// skeleton fit, global filter): one observation in, the frame's skeleton out. The production
// implementation wraps SkeletonTracker (skeleton_tracker_back_end.h); the interface exists so the
// pipeline's scheduling can be tested without a fitter.
class PoseBackEnd {
 public:
  virtual ~PoseBackEnd() = default;
  // `observation` is of a frame where the regressor found the person.
  virtual StatusOr<SkeletonPose> Process(const Observation& observation) = 0;
  // Forgets all temporal state (filters, warm start): the next Process() initialises afresh.
  // Called when the person is lost.
  virtual void Reset() = 0;
};

}  // namespace vnect
