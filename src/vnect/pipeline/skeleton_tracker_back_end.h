#pragma once

#include <memory>

#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/pipeline/pose_back_end.h"

namespace vnect {

// The production back end: SkeletonTracker (paper §4.2) behind the pipeline's PoseBackEnd.
// `camera` is the one the tracker was created with.
class SkeletonTrackerBackEnd : public PoseBackEnd {
 public:
  SkeletonTrackerBackEnd(std::unique_ptr<SkeletonTracker> tracker, const PinholeCamera& camera)
      : tracker_(std::move(tracker)), camera_(camera) {}

  StatusOr<SkeletonPose> Process(const Observation& observation) override {
    return tracker_->Process(observation);
  }
  void Reset() override { tracker_->Reset(); }
  const Skeleton& skeleton() const override { return tracker_->skeleton(); }
  const PinholeCamera& camera() const override { return camera_; }

 private:
  std::unique_ptr<SkeletonTracker> tracker_;
  PinholeCamera camera_;
};

}  // namespace vnect
