#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vnect/core/ground.h"
#include "vnect/core/status.h"
#include "vnect/fitting/foot_lock_solver.h"
#include "vnect/fitting/height_from_floor.h"
#include "vnect/grounding/foot_contact_detector.h"
#include "vnect/grounding/ground_plane_estimator.h"
#include "vnect/skeleton/kinematics.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::fitting {

struct GroundingOptions {
  // Off: the tracker publishes the filtered pose as it is, with no ground, contacts or world joints.
  bool enabled = true;
  // Off: the floor, contacts and world joints are still estimated and output, but the pose is
  // published as filtered, without the foot-lock solve.
  bool lock_feet = true;
  // With a given floor: measure the person's size from it (HeightFromFloor) on the still, lowest
  // toes (the floor estimator's sample rule: their heights over the given floor cannot say which
  // are planted while the size is wrong, a skeleton too small floats its feet); PersonScale().
  bool measure_person_scale = false;
  // On (`vnect run`): a foot point the network does not see (Process's `seen`) is neither a floor
  // sample nor ever in contact, so no lock holds it. Its place is the pose prior's guess (a leg
  // below the frame's edge): locking it held an invented foot on a floor estimated from invented
  // toes (the shared video cut to its top 300 rows: hidden legs 8.66 instead of 6.64 mm/frame²).
  // Off (`vnect fit`, whose tables were measured so): every foot point counts.
  bool only_seen_feet = false;
  // Off (`vnect fit`): a held point's anchor is where it was planted (put on the floor, averaged
  // over anchor_frames), so it stays still. On (`vnect run`): its anchor is, each frame, where the
  // filtered point's viewing ray meets the floor at its standing height, so the lock fixes the
  // point's height through its depth, which the image measures only weakly, and leaves where it
  // is in the image to the keypoints. On network output, holding a foot where it was planted
  // took the fit 0.1 px (shared video) to 1.6 px (taiji) farther from the confident keypoints,
  // as their 2D feet move while the contact holds (docs/fitting.md, "Grounding").
  bool anchors_on_rays = false;
  // With anchors_on_rays: the anchor moves towards that ray's point on the floor with this time
  // constant instead of jumping to it each frame, s; >= 0. Where a ray meets the floor at a
  // grazing angle, the keypoints' jitter moves that point along the floor several times as much
  // (shared video: all joints' jitter 9.3 instead of 7.5 mm/frame² unlocked).
  double ray_anchor_follow_s = 0.0;
  // On (`vnect fit`): the root correction each solve makes carries over to the next frame while
  // a foot is held, so planted feet set the person's depth. Off (`vnect run`, with a stiff root
  // σ): every solve starts from the filtered root and the legs bend to hold the feet. On network
  // output a carried correction ratchets: with a stiff root each frame's small push still adds
  // up (taiji: the fit 14 px off the keypoints instead of 7.8), and with the loose root the root
  // took every frame's leg noise (shared video: root jitter 13.9 vs 3.46 mm/frame² unlocked).
  bool feet_set_depth = true;
  // A known floor (the toe-joint plane, core/ground.h) instead of estimating one: from the camera's
  // height and pitch or the camera YAML. Unset: estimated from the feet.
  std::optional<GroundPlane> given_floor;
  GroundPlaneEstimatorOptions estimator;
  FootContactOptions contacts;
  FootLockSolverOptions solver;
  // A new lock's weight rises linearly over this, so that a foot is drawn to its anchor instead of
  // snapping there, s; >= 0.
  double blend_in_s = 0.1;
  // A new anchor is the mean of the planted point's first anchor_frames positions (each put on the
  // floor at its standing height), so that one noisy frame does not fix where a foot stays; >= 1.
  int anchor_frames = 30;
  // A lock whose anchor is farther than this from the unlocked (filtered) foot ends: the foot
  // was not planted, or the estimate moved on (DESIGN.md: ~0.2 m), mm; > 0.
  double release_distance_mm = 200.0;
  // When no foot is locked, the root's correction by the feet decays back to the filtered root
  // with this time constant, so that lifting the last foot (a jump, a step) does not pop, s; > 0.
  double root_correction_decay_s = 0.1;
  // A released foot point is not let go at once: its lock target moves from where it was held to
  // the filtered foot, along the floor with release_decay_s (and ends after three of them), along
  // the floor's normal with release_lift_decay_s, so the foot does not jump by the anchor's offset
  // in one frame, s; > 0. With 0.03 s along the floor too (about one frame at 30 fps) a release
  // still jumped: on `vnect synth` data the frames where the truth stays planted but the lock ends
  // moved the foot 82-105 mm (a tenth to a sixth of all foot skating); 51-62 mm now. Lifting is
  // quick: a foot that leaves the floor (a jump) follows the person up at once (0.1 s along the
  // normal too left a jumping foot 85 mm behind).
  double release_decay_s = 0.1;
  double release_lift_decay_s = 0.03;
  // E_floor's wall for an ankle, as a fraction of its standing height above the toes (an ankle
  // comes down to the floor only with the foot rolled onto its side); toes: 0. [0, 1].
  double ankle_floor_fraction = 0.5;
  // A foot point deeper below the floor than this (in the filtered pose) is not pushed up: the
  // one floor plane does not hold there (a step, a box, stairs: a clip that climbs onto higher
  // ground otherwise had its lower-level feet, and the whole body, lifted), mm; > 0.
  double max_floor_push_mm = 150.0;

  Status Validate() const;
};

// One frame of grounded output.
struct GroundedPose {
  JointRotations rotations;
  Eigen::Vector3d root_mm;
  Joints3D joints_3d_global_mm;
  GroundEstimate ground;
  FootContacts contacts{};
  // P^G in the floor frame (geometry/floor_frame.h), once the floor is estimated or given.
  std::optional<Joints3D> joints_3d_world_mm;
  std::optional<Eigen::Isometry3d> world_from_camera;
};

// Grounds the filtered pose (issue 13): estimates the floor from the feet (GroundPlaneEstimator)
// or takes a given one, detects foot contacts (FootContactDetector, on the filtered pose before
// any lock), anchors each newly planted foot point on the floor and holds it there with the
// foot-lock solve (FootLockSolver: E_lock, E_floor, the root loose in depth so planted feet set
// the person's depth), fading locks in and the root correction out. Before the floor is known the
// filtered pose passes through. Thread-compatible.
class GroundingStage {
 public:
  static StatusOr<std::unique_ptr<GroundingStage>> Create(const Skeleton& skeleton,
                                                          const GroundingOptions& options);

  // `seen`: which foot points (kFootJoints order) the network sees this frame; only read with
  // GroundingOptions::only_seen_feet.
  GroundedPose Process(const JointRotations& rotations, const Eigen::Vector3d& root_mm,
                       int64_t timestamp_us, const FootContacts& seen = {true, true, true, true});
  // Ends contacts, locks and the root correction (the person was lost); the floor is kept, since
  // the camera did not move.
  void Reset();
  // A new skeleton (calibration): standing heights change; contacts end.
  void SetSkeleton(const Skeleton& skeleton);
  // With measure_person_scale: the person's size over the skeleton's, once known (it is then no
  // longer measured).
  std::optional<double> PersonScale() const { return person_scale_; }

 private:
  GroundingStage(const Skeleton& skeleton, const GroundingOptions& options,
                 std::unique_ptr<FootLockSolver> solver);
  void UpdateStandingHeights();
  // The foot-lock solve on the filtered pose `out` (its contacts classified): anchors, blends,
  // releases, the root correction; replaces out's pose with the solve's.
  void HoldFeet(const Joints3D& filtered, const GroundPlane& floor, double dt_s, GroundedPose* out);
  GroundEstimate Ground() const;
  // HeightFromFloor on this frame's still, lowest toes over the given floor.
  void MeasurePersonScale(const Joints3D& filtered, const std::array<double, kNumFootPoints>& speeds,
                          int64_t timestamp_us);

  GroundingOptions options_;
  Skeleton skeleton_;
  std::unique_ptr<FootLockSolver> solver_;
  GroundPlaneEstimator estimator_;
  FootContactDetector detector_;
  std::array<double, kNumFootPoints> standing_height_mm_{};
  std::array<double, kNumFootPoints> min_height_mm_{};

  struct Lock {
    bool active = false;
    int frames = 0;              // Frames since the contact began.
    Eigen::Vector3d anchor_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    double held_s = 0.0;         // Time since the contact began.
    // After a contact: the published point's offset from the filtered one at release, and the
    // time since; releasing while release_s < 3 · release_decay_s.
    bool releasing = false;
    Eigen::Vector3d release_offset = Eigen::Vector3d::Zero();
    double release_s = 0.0;
  };
  std::array<Lock, kNumFootPoints> locks_;
  Joints3D last_published_{};
  Eigen::Vector3d root_correction_mm_ = Eigen::Vector3d::Zero();
  bool has_previous_ = false;
  int64_t previous_us_ = 0;
  std::optional<Eigen::Vector3d> world_origin_in_cam_;  // The first tracked pelvis.
  HeightFromFloor height_from_floor_;
  std::optional<double> person_scale_;
};

}  // namespace vnect::fitting
