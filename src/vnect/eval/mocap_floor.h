#pragma once

#include "vnect/core/status.h"
#include "vnect/io/mocap_clip.h"

namespace vnect {

// How the true floor of a motion-capture clip is found.
struct MocapFloorOptions {
  // A toe joint slower than this between consecutive clip frames is planted, mm/s (10 mm per
  // frame at 30 fps, the contact rule of WHAM and GVHMR; DESIGN.md); > 0.
  double planted_speed_mm_per_s = 300.0;
  // The floor is this quantile of the planted toes' heights, (0, 1): a low one, because a planted
  // toe is lowest with the foot flat and rises as the heel lifts (CMU toes span 40–70 mm above
  // their lowest planted height over a walk), and a foot on a step or a box is above the floor.
  double quantile = 0.10;

  Status Validate() const;
};

// The clip's floor as a height in its Y-up world (MocapClip), mm: the height that planted toe
// joints stand at (core/ground.h: a skeleton has no soles, so the floor of a pose is where its
// planted toes are), the `quantile` of the toe heights over the samples (each toe, each frame but
// the last) whose speed to the next frame is below planted_speed_mm_per_s. Not y = 0: the toe
// joints of the shared clips stand 5–230 mm above their files' origin, and a few below it
// (docs/data_formats.md lists them). Fails if no toe is ever planted.
StatusOr<double> MocapFloorHeightMm(const MocapClip& clip, const MocapFloorOptions& options = {});

}  // namespace vnect
