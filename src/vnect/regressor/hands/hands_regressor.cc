#include "vnect/regressor/hands/hands_regressor.h"

#include <chrono>

#include "vnect/core/parallel_runner.h"

namespace vnect::hands {

StatusOr<std::vector<PersonEstimate>> HandsRegressor::Process(const cv::Mat& bgr_image,
                                                              int64_t timestamp_us) {
  SequentialRunner sequential;
  return ProcessWith(bgr_image, timestamp_us, sequential);
}

StatusOr<std::vector<PersonEstimate>> HandsRegressor::ProcessWith(const cv::Mat& bgr_image,
                                                                  int64_t timestamp_us,
                                                                  ParallelRunner& runner) {
  VNECT_ASSIGN_OR_RETURN(std::vector<PersonEstimate> people,
                         ProcessUnrefined(bgr_image, timestamp_us, runner));
  VNECT_RETURN_IF_ERROR(Refine(bgr_image, timestamp_us, people, runner));
  return people;
}

StatusOr<std::vector<PersonEstimate>> HandsRegressor::ProcessUnrefined(const cv::Mat& bgr_image,
                                                                       int64_t timestamp_us,
                                                                       ParallelRunner& runner) {
  return body_->ProcessWith(bgr_image, timestamp_us, runner);
}

Status HandsRegressor::Refine(const cv::Mat& bgr_image, int64_t timestamp_us,
                              std::vector<PersonEstimate>& people, ParallelRunner& runner) {
  (void)timestamp_us;  // Hand regions are tracked from frame to frame, not in time.
  const auto start = std::chrono::steady_clock::now();
  std::vector<HandTracker::Person> owners;  // Whose hands are looked for.
  std::vector<int> present;
  for (const PersonEstimate& person : people) {
    owners.push_back({person.track_id, &person.landmarks, nullptr});
    present.push_back(person.track_id);
  }
  VNECT_ASSIGN_OR_RETURN(std::vector<Hands> hands, tracker_->Process(bgr_image, owners, runner));
  for (size_t i = 0; i < people.size(); ++i) people[i].hands = std::move(hands[i]);
  tracker_->KeepOnly(present);
  last_hands_us_ = std::chrono::duration_cast<std::chrono::microseconds>(
                       std::chrono::steady_clock::now() - start)
                       .count();
  return OkStatus();
}

void HandsRegressor::Reset() {
  last_hands_us_ = 0;
  body_->Reset();
  tracker_->Reset();
}

}  // namespace vnect::hands
