#include "vnect/fitting/hand_observations.h"

#include <algorithm>

namespace vnect::fitting {
namespace {

constexpr int kWristLandmark = 0, kMiddleMcp = 9;
constexpr double kSameHandFraction = 0.5;

}  // namespace

double HandImageLengthPx(const HandObservation& hand) {
  return (hand.landmarks_px[kMiddleMcp] - hand.landmarks_px[kWristLandmark]).head<2>().norm();
}

bool FoundTwice(const HandObservation& a, const HandObservation& b) {
  double apart_px = 0.0;
  for (int k = 0; k < kNumHandLandmarks; ++k) {
    apart_px += (a.landmarks_px[k] - b.landmarks_px[k]).head<2>().norm() / kNumHandLandmarks;
  }
  return apart_px < kSameHandFraction * std::max(HandImageLengthPx(a), HandImageLengthPx(b));
}

}  // namespace vnect::fitting
