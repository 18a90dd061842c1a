#include "vnect/regressor/hands/hand_tracker.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace vnect::hands {
namespace {

// BlazePose's wrist, pinky and index landmarks of the person's left and right hands.
constexpr int kLeftWrist = 15, kLeftPinky = 17, kLeftIndex = 19;
constexpr int kRightWrist = 16, kRightPinky = 18, kRightIndex = 20;
constexpr int kNumBodyLandmarks = 33;

Point2f Normalised(const NetworkLandmark& landmark, const cv::Mat& image) {
  return {static_cast<float>(landmark.px.x() / image.cols),
          static_cast<float>(landmark.px.y() / image.rows)};
}

HandObservation ToObservation(const HandLandmarks& network, const cv::Mat& image,
                              bool tracked) {
  HandObservation hand;
  for (int i = 0; i < kNumHandLandmarks; ++i) {
    const Landmark& l = network.landmarks[i];
    hand.landmarks_px[i] = Eigen::Vector3d(double(l.x) * image.cols, double(l.y) * image.rows,
                                           double(l.z) * image.cols);
    const Landmark& w = network.world_landmarks[i];
    hand.world_landmarks_mm[i] = 1000.0 * Eigen::Vector3d(w.x, w.y, w.z);
  }
  hand.score = std::clamp(double(network.presence), 0.0, 1.0);
  hand.tracked = tracked;
  return hand;
}

}  // namespace

Status HandTrackerOptions::Validate() const {
  if (!(min_presence > 0.0f && min_presence < 1.0f)) {
    return InvalidArgumentError("the hand presence threshold must be in (0, 1)");
  }
  if (!(min_wrist_visibility >= 0.0f && min_wrist_visibility < 1.0f)) {
    return InvalidArgumentError("the wrist visibility threshold must be in [0, 1)");
  }
  if (workers < 1) return InvalidArgumentError("the hand path needs >= 1 worker");
  return OkStatus();
}

StatusOr<std::unique_ptr<HandTracker>> HandTracker::Create(const HandModelOptions& models,
                                                           const HandTrackerOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  std::vector<std::unique_ptr<HandLandmarker>> copies;
  for (int i = 0; i < options.workers; ++i) {
    VNECT_ASSIGN_OR_RETURN(auto copy, HandLandmarker::Create(models));
    copies.push_back(std::move(copy));
  }
  return std::unique_ptr<HandTracker>(
      new HandTracker(std::move(copies), models.landmark_model, options));
}

StatusOr<std::vector<Hands>> HandTracker::Process(const cv::Mat& bgr,
                                                  const std::vector<Person>& people,
                                                  ParallelRunner& runner) {
  if (runner.workers() > static_cast<int>(models_.size())) {
    return InternalError("the hand path holds " + std::to_string(models_.size()) +
                         " copies of its networks for " + std::to_string(runner.workers()) +
                         " workers");
  }
  std::set<int> track_ids;
  for (const Person& person : people) {
    if (person.body == nullptr || person.body->size() != static_cast<size_t>(kNumBodyLandmarks)) {
      return InvalidArgumentError(
          "the hand path needs BlazePose's 33 body landmarks, got " +
          std::to_string(person.body == nullptr ? 0 : person.body->size()));
    }
    if (!track_ids.insert(person.track_id).second) {
      return InvalidArgumentError("two people of one frame share track id " +
                                  std::to_string(person.track_id));
    }
  }
  // Every person's state and steps are found before the tasks start: each task then touches only
  // its own hand's.
  const int n = static_cast<int>(people.size());
  std::vector<PreviousHands*> previous(n);
  std::vector<HandSteps> local(n);
  std::vector<HandSteps*> steps(n);
  for (int i = 0; i < n; ++i) {
    previous[i] = &previous_[people[i].track_id];
    steps[i] = people[i].steps != nullptr ? people[i].steps : &local[i];
    *steps[i] = HandSteps();
  }
  // Task 2i is person i's left hand, 2i + 1 their right.
  std::vector<StatusOr<std::optional<HandObservation>>> sides(
      2 * n, std::optional<HandObservation>());
  runner.Run(2 * n, [&](int task, int worker) {
    const int i = task / 2;
    const bool left = task % 2 == 0;
    sides[task] = ProcessSide(bgr, *people[i].body, left, *models_[worker],
                              left ? previous[i]->left : previous[i]->right,
                              left ? steps[i]->left : steps[i]->right);
  });
  std::vector<Hands> hands(n);
  for (int i = 0; i < n; ++i) {
    for (int side = 0; side < 2; ++side) {
      StatusOr<std::optional<HandObservation>>& found = sides[2 * i + side];
      if (!found.ok()) return found.status();
      (side == 0 ? hands[i].left : hands[i].right) = *std::move(found);
    }
  }
  return hands;
}

StatusOr<Hands> HandTracker::Process(const cv::Mat& bgr, int track_id,
                                     const std::vector<NetworkLandmark>& body, HandSteps* steps) {
  SequentialRunner sequential;
  VNECT_ASSIGN_OR_RETURN(std::vector<Hands> hands,
                         Process(bgr, {Person{track_id, &body, steps}}, sequential));
  return hands.front();
}

StatusOr<std::optional<HandObservation>> HandTracker::ProcessSide(
    const cv::Mat& bgr, const std::vector<NetworkLandmark>& body, bool left,
    HandLandmarker& models, PreviousHand& previous, HandStep& step) const {
  const NetworkLandmark& wrist = body[left ? kLeftWrist : kRightWrist];
  // MediaPipe gates the whole hand path on the wrist: no region, no tracking, no landmarks.
  if (!(wrist.visibility > options_.min_wrist_visibility)) {
    previous.reset();
    return std::optional<HandObservation>();
  }
  step.attempted = true;
  const int w = bgr.cols, h = bgr.rows;
  step.roi_from_pose = RoiFromPose(Normalised(wrist, bgr),
                                   Normalised(body[left ? kLeftPinky : kRightPinky], bgr),
                                   Normalised(body[left ? kLeftIndex : kRightIndex], bgr), w, h);
  VNECT_ASSIGN_OR_RETURN(step.recrop_keypoints, models.Recrop(bgr, step.roi_from_pose));
  step.roi_from_recrop = RoiFromRecrop(step.recrop_keypoints, w, h);
  step.tracking_roi = step.roi_from_recrop;
  if (options_.tracking && previous) {
    const NormalizedRect from_landmarks = RoiFromHandLandmarks(*previous, w, h);
    if (KeepsTracking(from_landmarks, *previous, step.roi_from_recrop, w, h)) {
      step.tracking_roi = from_landmarks;
      step.from_previous_frame = true;
    }
  }
  VNECT_ASSIGN_OR_RETURN(step.network, models.Landmarks(bgr, step.tracking_roi));
  const bool found = step.network.presence >= options_.min_presence;
  if (found) {
    std::array<Point2f, kNumHandLandmarks> points;
    for (int i = 0; i < kNumHandLandmarks; ++i) {
      points[i] = {step.network.landmarks[i].x, step.network.landmarks[i].y};
    }
    previous = points;
  } else {
    previous.reset();
  }
  return std::optional<HandObservation>(ToObservation(step.network, bgr, found));
}

void HandTracker::KeepOnly(const std::vector<int>& present) {
  for (auto it = previous_.begin(); it != previous_.end();) {
    const bool seen = std::find(present.begin(), present.end(), it->first) != present.end();
    it = seen ? std::next(it) : previous_.erase(it);
  }
}

}  // namespace vnect::hands
