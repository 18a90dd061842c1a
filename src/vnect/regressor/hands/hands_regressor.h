#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vnect/regressor/hands/hand_tracker.h"
#include "vnect/regressor/pose_regressor.h"

namespace vnect::hands {

// A body regressor with MediaPipe Holistic's hand path on top (`--hands`): every person the body
// regressor returns gets their PersonEstimate::hands from their own BlazePose landmarks, hand
// regions tracked per track id. Thread-compatible.
class HandsRegressor : public PoseRegressor {
 public:
  HandsRegressor(std::unique_ptr<PoseRegressor> body, std::unique_ptr<HandTracker> tracker)
      : body_(std::move(body)), tracker_(std::move(tracker)) {}

  StatusOr<std::vector<PersonEstimate>> Process(const cv::Mat& bgr_image,
                                                int64_t timestamp_us) override;
  // The body regressor spreads its people over `runner` as it would alone; then every hand of
  // them is a task on `runner` (the tracker must hold a copy of the networks per worker).
  StatusOr<std::vector<PersonEstimate>> ProcessWith(const cv::Mat& bgr_image, int64_t timestamp_us,
                                                    ParallelRunner& runner) override;
  // The two stages of ProcessWith: the body regressor's people; then their hands.
  bool refines() const override { return true; }
  StatusOr<std::vector<PersonEstimate>> ProcessUnrefined(const cv::Mat& bgr_image,
                                                         int64_t timestamp_us,
                                                         ParallelRunner& runner) override;
  Status Refine(const cv::Mat& bgr_image, int64_t timestamp_us,
                std::vector<PersonEstimate>& people, ParallelRunner& runner) override;
  void Reset() override;
  // "+hands" for Holistic's hand network, "+hands-lite" for the lite one.
  std::string name() const override {
    return body_->name() +
           (tracker_->landmark_model() == HandLandmarkModel::kLite ? "+hands-lite" : "+hands");
  }
  std::optional<int64_t> last_hands_us() const override { return last_hands_us_; }

 private:
  std::unique_ptr<PoseRegressor> body_;
  std::unique_ptr<HandTracker> tracker_;
  int64_t last_hands_us_ = 0;
};

}  // namespace vnect::hands
