#pragma once

#include <optional>

#include "vnect/core/observation.h"
#include "vnect/core/status.h"

namespace vnect::tracking {

struct BoxTrackerOptions {
  // Buffer added to the keypoints' bounding box, as a fraction of its height, split evenly above
  // and below (paper §4.1: "0.2× the height vertically"). >= 0.
  double vertical_margin = 0.2;
  // The same horizontally, as a fraction of its width, split left and right (§4.1: "0.4× the
  // width horizontally"). >= 0.
  double horizontal_margin = 0.4;
  // Weight of the previous frame's box in the corner average (§4.1: "momentum of 0.75"); 0 follows
  // the keypoints at once. In [0, 1).
  double momentum = 0.75;
  // Keypoints less confident than this do not count (neither for the box nor as "seen"). [0, 1].
  double min_confidence = 0.1;
  // Fewer confident keypoints than this means the person is lost: the tracker restarts with a
  // full-image search. >= 2 (a box needs two points).
  int min_keypoints = 4;
  // Frames searched on the full image after a start or a loss before switching to the tracked
  // box (§4.1: "multi-scale predictions on the full image for the first few frames"). >= 1.
  int search_frames = 3;
  // A box narrower or lower than this (px) is grown to it, so a degenerate pose still gives a
  // usable crop. > 0.
  double min_box_size_px = 16.0;

  Status Validate() const;
};

// The paper's bounding-box tracker (§4.1): the box for frame t comes from the keypoints K_{t-1}.
// The smallest rectangle around the confident keypoints is grown by the margins, shifted
// horizontally so that its centre is the keypoints' centroid, and its corners are averaged with
// the previous box (momentum). Until `search_frames` frames have been seen since a start or a loss,
// searching() is true and the caller looks at the whole image. Plain state, no threads.
class BoxTracker {
 public:
  explicit BoxTracker(const BoxTrackerOptions& options);  // CHECKs options.Validate().

  // True while the next frame should be a full-image search.
  bool searching() const { return box_ == std::nullopt || frames_seen_ < options_.search_frames; }

  // The tracked box in image pixels (none before the first successful Update or after a loss).
  const std::optional<BoundingBox>& box() const { return box_; }

  // Feeds the keypoints found in the current frame (image pixels). Returns false, and forgets the
  // box, when fewer than min_keypoints are confident (the person is lost).
  bool Update(const Keypoints2D& keypoints);

  // Forgets everything: the next frame is a full-image search.
  void Reset();

  const BoxTrackerOptions& options() const { return options_; }

 private:
  BoxTrackerOptions options_;
  std::optional<BoundingBox> box_;
  int frames_seen_ = 0;
};

// The box around K before momentum (§4.1's rectangle, margins, centroid shift); nullopt if fewer
// than options.min_keypoints keypoints are confident.
std::optional<BoundingBox> BoxAroundKeypoints(const Keypoints2D& keypoints,
                                              const BoxTrackerOptions& options);

// The region with the aspect ratio `width_over_height` that is centred on `box` and just contains
// it: the part of the frame that is resized to the network input (§4.1 resizes the box to 368×368;
// growing the shorter side instead of stretching keeps the person's proportions).
BoundingBox RegionAround(const BoundingBox& box, double width_over_height);

}  // namespace vnect::tracking
