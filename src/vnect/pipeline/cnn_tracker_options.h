#pragma once

#include <string>

#include "vnect/core/status.h"
#include "vnect/fitting/skeleton_tracker.h"

namespace vnect {

// How much `vnect run` smooths a pose network's output (--smoothing).
enum class Smoothing {
  // The default: jitter at least 3x below the raw network output on the shared video, for about
  // 1.6 frames of lag at the wrists and ankles (docs/run.md, "Jitter").
  kSmooth,
  // SkeletonTracker's own defaults (tuned on mocap, where they follow even a back flip): about
  // 0.6 frames of lag, but only about 2x steadier than the raw output. For live uses where
  // latency matters more than steadiness (avatars, games).
  kResponsive,
};

// "smooth" | "responsive"; anything else is kInvalidArgument.
StatusOr<Smoothing> ParseSmoothing(const std::string& name);

// SkeletonTracker's settings for a pose network's per-frame output, as `vnect run` feeds it.
// SkeletonTracker's own defaults were tuned on `vnect synth` observations, whose noise is white;
// a network's errors are temporally correlated, and its root depth comes only from the person's
// apparent size, so with those defaults the fitted skeleton kept much of the network's
// frame-to-frame jitter (docs/run.md, "Jitter"). kSmooth changes, against the defaults:
// * the 1-Euro on the root-relative fitted pose P^G − d (20 Hz, 0.4 per m/s: close to a
//   pass-through at 25–30 frames/s) to (3 Hz, 2 per m/s): the fit pulls the limbs onto the
//   barely filtered 2D keypoints, and this filter is what removes their jitter again;
// * the P^L and K_t filters' speed estimates (derivative cutoffs 2 and 1 Hz, P^L β 2 per m/s),
//   as tuned together on network output;
// * the RootFilter's measurement noise to (50, 1500) mm (x/y, depth): the network's root
//   scatters more than the synthetic one.
// Tuned on BlazePose full and lite on the shared walking video (docs/run.md: jitter 3.4–3.8x
// below the raw network output). kResponsive returns the tracker's defaults unchanged.
SkeletonTrackerOptions CnnTrackerOptions(Smoothing smoothing = Smoothing::kSmooth);

// The default skeleton at `person_height_mm` with its head and shoulders shaped like BlazePose's
// landmarks, which the joint mapping turns into the neck (the shoulders' midpoint) and the head
// (the ears' midpoint): the head 190 mm above the shoulder line and the crown 115 mm above that,
// as BlazePose's own world landmarks place them on every shared clip (191 and 115 mm), against
// the default's 135 and 130 mm with the neck 25 mm above the shoulders. The default's shape put
// the fitted head and neck 8-11 px off their keypoints on the full-body video, and a webcam
// close-up's ~70 px off (docs/fitting.md, "Partial views"). Fails for heights Skeleton rejects.
StatusOr<Skeleton> BlazePoseSkeleton(double person_height_mm);

}  // namespace vnect
