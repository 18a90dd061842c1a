#include "vnect/regressor/hands/hand_tracker.h"

#include <algorithm>
#include <cmath>
#include <future>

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
  return OkStatus();
}

StatusOr<std::unique_ptr<HandTracker>> HandTracker::Create(const HandModelOptions& models,
                                                           const HandTrackerOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  VNECT_ASSIGN_OR_RETURN(auto left, HandLandmarker::Create(models));
  VNECT_ASSIGN_OR_RETURN(auto right, HandLandmarker::Create(models));
  return std::unique_ptr<HandTracker>(new HandTracker(std::move(left), std::move(right), options));
}

StatusOr<Hands> HandTracker::Process(const cv::Mat& bgr, int track_id,
                                     const std::vector<NetworkLandmark>& body, HandSteps* steps) {
  if (body.size() != static_cast<size_t>(kNumBodyLandmarks)) {
    return InvalidArgumentError("the hand path needs BlazePose's 33 body landmarks, got " +
                                std::to_string(body.size()));
  }
  HandSteps local;
  HandSteps& out = steps != nullptr ? *steps : local;
  out = HandSteps();
  PreviousHands& previous = previous_[track_id];
  auto right_side = [&] {
    return ProcessSide(bgr, body, false, *right_models_, previous.right, out.right);
  };
  std::future<StatusOr<std::optional<HandObservation>>> right;
  if (options_.parallel_sides) right = std::async(std::launch::async, right_side);
  StatusOr<std::optional<HandObservation>> left =
      ProcessSide(bgr, body, true, *left_models_, previous.left, out.left);
  StatusOr<std::optional<HandObservation>> right_result =
      options_.parallel_sides ? right.get() : right_side();
  if (!left.ok()) return left.status();
  if (!right_result.ok()) return right_result.status();
  return Hands{*std::move(left), *std::move(right_result)};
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
