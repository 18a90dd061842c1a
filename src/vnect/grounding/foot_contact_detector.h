#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <utility>

#include "vnect/core/ground.h"
#include "vnect/core/observation.h"
#include "vnect/core/status.h"

namespace vnect {

struct FootContactOptions {
  // The speed of each foot point: the distance between the means of its last speed_window
  // positions and of the speed_window before them, over the time between the two means. A fitted
  // planted foot jitters by 20-30 mm a frame on noisy input (as much as a third of a swinging
  // foot's motion), so frame-to-frame speeds cannot tell them apart; means of 3 cut that noise
  // at a lag of about 1.5 frames. >= 1.
  int speed_window = 3;
  // A contact starts when a foot point is at most its on-height above the floor (the toe-joint
  // plane) and slower than on_speed_mm_per_s for on_frames frames in a row; it ends as soon as
  // the point is higher than its off-height or faster than off_speed_mm_per_s (hysteresis: noise
  // near one threshold does not flicker the contact). DESIGN.md's labelling rule (toe < 4 cm,
  // ankle < 8 cm, speed < ~0.15 m/s) is for exact mocap; the speeds here allow for the fitted
  // feet's noise (planted: median 0.55 m/s, moving: 10th percentile 1.0-1.4 m/s, measured on
  // `vnect synth` data, docs/fitting.md). Ankle heights are absolute, not relative to the
  // ankle's standing height: a heel rising at toe-off moves slowly, and only a low ceiling keeps
  // it from being held once it is 10 cm up. mm, mm/s; 0 < on < off.
  double toe_on_height_mm = 40.0;
  double toe_off_height_mm = 70.0;
  double ankle_on_height_mm = 65.0;
  double ankle_off_height_mm = 80.0;
  double on_speed_mm_per_s = 900.0;
  double off_speed_mm_per_s = 1200.0;
  int on_frames = 2;  // >= 1.

  Status Validate() const;
};

// Per-frame foot contact (planted or not) for the four foot points of kFootJoints, from their
// height above the floor and their speed, causal, with hysteresis (DESIGN.md "Contact labels").
// Fed the filtered pose before any foot locking, so that a locked (still) foot cannot keep its own
// contact alive. Thread-compatible.
class FootContactDetector {
 public:
  explicit FootContactDetector(const FootContactOptions& options);  // CHECKs Validate().

  // Updates the speeds from this frame's pose (camera space, mm); returns them, mm/s (infinite
  // until 2 · speed_window frames were seen, so nothing is still before it is measured).
  const std::array<double, kNumFootPoints>& UpdateSpeeds(const Joints3D& pose_in_cam,
                                                         int64_t timestamp_us);
  // This frame's contacts against `floor`. Call after UpdateSpeeds for the same frame.
  const FootContacts& Classify(const Joints3D& pose_in_cam, const GroundPlane& floor);
  // Ends every contact now (e.g. the foot lock found a planted point drifting away).
  void Release(int foot_point);

  const std::array<double, kNumFootPoints>& speeds_mm_per_s() const { return speeds_; }
  const FootContacts& contacts() const { return contacts_; }
  void Reset();

 private:
  FootContactOptions options_;
  // The last 2 · speed_window frames, oldest first.
  std::deque<std::pair<int64_t, std::array<Eigen::Vector3d, kNumFootPoints>>> history_;
  std::array<double, kNumFootPoints> speeds_{};
  std::array<int, kNumFootPoints> frames_meeting_on_{};
  FootContacts contacts_{};
};

}  // namespace vnect
