#pragma once

#include <memory>

#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/pipeline/pose_back_end.h"

namespace vnect {

// The production back end: SkeletonTracker (paper §4.2) behind the pipeline's PoseBackEnd.
class SkeletonTrackerBackEnd : public PoseBackEnd {
 public:
  explicit SkeletonTrackerBackEnd(std::unique_ptr<SkeletonTracker> tracker)
      : tracker_(std::move(tracker)) {}

  StatusOr<SkeletonPose> Process(const Observation& observation) override {
    return tracker_->Process(observation);
  }
  void Reset() override { tracker_->Reset(); }

  const SkeletonTracker& tracker() const { return *tracker_; }

 private:
  std::unique_ptr<SkeletonTracker> tracker_;
};

}  // namespace vnect
