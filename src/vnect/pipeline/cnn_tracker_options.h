#pragma once

#include "vnect/fitting/skeleton_tracker.h"

namespace vnect {

// SkeletonTracker's settings for a pose network's per-frame output, as `vnect run` feeds it.
// SkeletonTracker's own defaults were tuned on `vnect synth` observations, whose noise is white;
// a network's errors are temporally correlated, and its root depth comes only from the person's
// apparent size, so with those defaults the fitted skeleton kept most of the network's
// frame-to-frame jitter (docs/run.md, "Jitter"). Against the defaults this changes:
// * the 1-Euro on the root-relative fitted pose P^G − d (20 Hz, 0.4 per m/s: close to a
//   pass-through at 25–30 frames/s) to (3 Hz, 2 per m/s): the fit pulls the limbs onto the
//   barely filtered 2D keypoints, and this filter is what removes their jitter again;
// * the P^L filter's derivative cutoff from 1 to 2 Hz: its speed estimate reacts sooner, so the
//   speed term opens the cutoff earlier in a step, which buys back part of the lag the P^G filter
//   adds;
// * the RootFilter's measurement noise from (20, 500) mm to (50, 1500) mm (x/y, depth): the
//   network's root scatters more than the synthetic one.
// Tuned on BlazePose full and lite on the shared walking video (docs/run.md: jitter 3.4–3.8x
// below the raw network output, about half a frame more lag than the defaults). Every filter
// parameter is set explicitly, so re-tuning the tracker's defaults does not change `vnect run`;
// the fitter's weights are the fitter's defaults.
SkeletonTrackerOptions CnnTrackerOptions();

}  // namespace vnect
