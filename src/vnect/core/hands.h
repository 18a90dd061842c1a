#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

namespace vnect {

// MediaPipe's 21 hand landmarks: 0 wrist, 1-4 thumb (CMC, MCP, IP, tip), then index, middle, ring
// and pinky, each MCP, PIP, DIP, tip (5-8, 9-12, 13-16, 17-20).
inline constexpr int kNumHandLandmarks = 21;

// One hand as the hand landmark network sees it in one frame (issue 9): what the regressor gives
// and what the back end fits the fingers to.
struct HandObservation {
  // Pixels of the full frame (x, y) and the network's relative depth z (about the wrist, on the
  // scale of x in pixels; MediaPipe's z scaled from x_norm to pixels).
  std::array<Eigen::Vector3d, kNumHandLandmarks> landmarks_px{};
  // The network's metric 3D landmarks, camera-aligned axes (x right, y down, z away from the
  // camera), origin near the hand's centre, mm.
  std::array<Eigen::Vector3d, kNumHandLandmarks> world_landmarks_mm{};
  double score = 0.0;    // The network's hand presence flag, in [0, 1].
  bool tracked = false;  // The landmarks are this frame's; false: the hand was looked for, not found.
};

// A person's two hands, filed by the person's own left and right (not the image's, not the hand
// network's handedness label). Empty when the hand was not looked for (hands off, or the body's
// wrist not visible).
struct Hands {
  std::optional<HandObservation> left;
  std::optional<HandObservation> right;
};

}  // namespace vnect
