#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "vnect/core/ground.h"

namespace vnect {

// What a run's summary says of the floor (docs/fitting.md, "Grounding"): from which frame it was
// known and where the camera stands over it, in the flags that give that floor to another run
// (--camera-height-mm, --camera-pitch-deg). Fed one pose's ground at a time, in frame order.
class FloorSummary {
 public:
  // Notes a tracked pose's ground (unset: its back end has no grounding). Returns whether the
  // floor was known (estimated or given) in it.
  bool Note(int64_t frame, const std::optional<GroundEstimate>& ground);

  // One line ending in '\n', or "" when no pose had a ground at all:
  //   floor: estimated from frame 29: the camera 1267 mm above it, pitched down 8.3°, rolled
  //   -0.9° (--camera-height-mm 1267 --camera-pitch-deg 8.3 gives it to another run)
  // or "floor: given: …", or "floor: never estimated …".
  std::string Line() const;

  const std::optional<int64_t>& known_from_frame() const { return known_from_frame_; }

 private:
  bool grounded_ = false;
  std::optional<int64_t> known_from_frame_;
  std::optional<GroundEstimate> last_known_;
};

}  // namespace vnect
