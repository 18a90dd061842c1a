#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vnect/core/hands.h"
#include "vnect/core/parallel_runner.h"
#include "vnect/core/status.h"
#include "vnect/regressor/hands/hand_landmarker.h"
#include "vnect/regressor/hands/hand_regions.h"
#include "vnect/regressor/person_estimate.h"

namespace vnect::hands {

struct HandTrackerOptions {
  // Video: the hand landmark network may run on the region from the previous frame's hand
  // landmarks (MediaPipe's hand tracking); false places every region from this frame's re-crop.
  bool tracking = true;
  float min_presence = 0.5f;         // Hand flag at which a hand is found (MediaPipe: 0.5).
  float min_wrist_visibility = 0.1f;  // A hand is looked for only above this body wrist visibility.
  // Copies of the two networks, one per worker of the ParallelRunner that Process() is given:
  // every hand of a frame (two per person) is a task of its own, side by side on the workers, so
  // on two cores a person's hands take about one hand's time. >= 1.
  int workers = 1;
  Status Validate() const;
};

// What one hand's path did in one frame (MediaPipe's intermediate streams, for tests and drawing).
struct HandStep {
  bool attempted = false;  // The body's wrist was visible enough to look for the hand.
  NormalizedRect roi_from_pose;       // The region hand_recrop ran on.
  std::array<Point2f, 2> recrop_keypoints{};  // hand_recrop's keypoints, normalised.
  NormalizedRect roi_from_recrop;     // The region made from them.
  NormalizedRect tracking_roi;        // The region the hand landmark network ran on.
  bool from_previous_frame = false;   // tracking_roi came from the previous frame's landmarks.
  HandLandmarks network;              // The hand network's output on tracking_roi.
};

// Both hands of one frame, as steps.
struct HandSteps {
  HandStep left, right;
};

// MediaPipe Holistic's hand path for the people of a frame (docs/hands.md): per person and side,
// the hand region from the body's wrist, pinky and index landmarks → hand_recrop → region from its
// keypoints (or, when tracking allows, the region from the previous frame's hand landmarks) → hand
// landmarks, given when the hand flag reaches min_presence. The person's left hand comes from
// BlazePose landmarks 15/17/19, the right from 16/18/20. Tracking state is kept per track id.
class HandTracker {
 public:
  static StatusOr<std::unique_ptr<HandTracker>> Create(const HandModelOptions& models,
                                                       const HandTrackerOptions& options);

  // One person whose hands are looked for.
  struct Person {
    int track_id = 0;                                  // Unique among a frame's people.
    const std::vector<NetworkLandmark>* body = nullptr;  // BlazePose's 33 landmarks, pixels.
    HandSteps* steps = nullptr;  // If not null, receives what each side's path did.
  };

  // The hands of `people`, in their order. Each hand is one task on `runner`, whose workers must
  // be at most HandTrackerOptions::workers.
  StatusOr<std::vector<Hands>> Process(const cv::Mat& bgr, const std::vector<Person>& people,
                                       ParallelRunner& runner);
  // One person's hands, on the caller's thread.
  StatusOr<Hands> Process(const cv::Mat& bgr, int track_id,
                          const std::vector<NetworkLandmark>& body, HandSteps* steps = nullptr);

  // Forgets the tracks not in `present` (they were not seen this frame).
  void KeepOnly(const std::vector<int>& present);
  void Reset() { previous_.clear(); }

  HandLandmarkModel landmark_model() const { return landmark_model_; }

 private:
  // The previous frame's landmarks of one hand (normalised), if it was found.
  using PreviousHand = std::optional<std::array<Point2f, kNumHandLandmarks>>;
  struct PreviousHands {
    PreviousHand left, right;
  };

  HandTracker(std::vector<std::unique_ptr<HandLandmarker>> models,
              HandLandmarkModel landmark_model, const HandTrackerOptions& options)
      : models_(std::move(models)), landmark_model_(landmark_model), options_(options) {}
  // One side's path; touches only its own arguments and the options, so every hand of a frame
  // may run at once (on a worker's own `models`).
  StatusOr<std::optional<HandObservation>> ProcessSide(const cv::Mat& bgr,
                                                       const std::vector<NetworkLandmark>& body,
                                                       bool left, HandLandmarker& models,
                                                       PreviousHand& previous,
                                                       HandStep& step) const;

  std::vector<std::unique_ptr<HandLandmarker>> models_;  // One copy per worker.
  HandLandmarkModel landmark_model_;
  HandTrackerOptions options_;
  std::map<int, PreviousHands> previous_;  // By track id.
};

}  // namespace vnect::hands
