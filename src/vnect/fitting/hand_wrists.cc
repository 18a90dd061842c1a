#include "vnect/fitting/hand_wrists.h"

#include <array>
#include <optional>

#include "vnect/fitting/hand_observations.h"

namespace vnect::fitting {
namespace {

constexpr int kWristLandmark = 0, kIndexMcp = 5, kPinkyMcp = 17;

struct Arm {
  const std::optional<HandObservation>* hand;
  int wrist, knuckles;  // The body's joints.
};

Eigen::Vector2d Pixel(const HandObservation& hand, int landmark) {
  return hand.landmarks_px[landmark].head<2>();
}

}  // namespace

Observation WithWristsFromHands(const Observation& observation, double min_score,
                                double max_offset) {
  const std::array<Arm, 2> arms = {{{&observation.hands.right, kRightWrist, kRightHand},
                                    {&observation.hands.left, kLeftWrist, kLeftHand}}};
  std::array<const HandObservation*, 2> seen{};
  std::array<double, 2> offset_px{};
  for (int a = 0; a < 2; ++a) {
    const std::optional<HandObservation>& hand = *arms[a].hand;
    if (!hand.has_value() || !hand->tracked || hand->score < min_score) continue;
    offset_px[a] =
        (Pixel(*hand, kWristLandmark) - observation.keypoints_2d[arms[a].wrist].px).norm();
    if (offset_px[a] <= max_offset * HandImageLengthPx(*hand)) seen[a] = &*hand;
  }
  if (seen[0] != nullptr && seen[1] != nullptr && FoundTwice(*seen[0], *seen[1])) {
    seen[offset_px[0] <= offset_px[1] ? 1 : 0] = nullptr;  // One hand found as both.
  }
  Observation out = observation;
  for (int a = 0; a < 2; ++a) {
    if (seen[a] == nullptr) continue;
    const HandObservation& hand = *seen[a];
    out.keypoints_2d[arms[a].wrist] = {Pixel(hand, kWristLandmark), hand.score};
    out.keypoints_2d[arms[a].knuckles] = {
        0.5 * (Pixel(hand, kIndexMcp) + Pixel(hand, kPinkyMcp)), hand.score};
  }
  return out;
}

}  // namespace vnect::fitting
