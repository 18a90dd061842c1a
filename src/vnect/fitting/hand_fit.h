#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "vnect/core/hands.h"
#include "vnect/core/status.h"
#include "vnect/geometry/camera.h"
#include "vnect/skeleton/hand_topology.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect::fitting {

// One hand's finger fit of a frame (issue 9, item 3; docs/fitting.md, "Fingers"): Levenberg–
// Marquardt over the rotation of the body's wrist joint (it turns the whole hand: the wrist twist
// the body's keypoints cannot see) and the local rotations of the 15 finger joints, with the
// wrist's position and the forearm fixed by the body's fit. The energy, in the body's units
// (mm², px² and mm² per rad²):
//   E = ω_dir Σ_bones ‖(P_c − P_p) − L_c û_c‖²            the landmarks' bone directions û at
//                                                         the skeleton's bone lengths L;
//     + ω_proj Σ_k ‖(Π(P_k) − Π(P_wrist)) − (u_k − u_0)‖²  the 2D landmarks relative to the wrist's;
//     + ω_limit Σ_j ‖beyond(flexion, spread, twist)‖²      finger_limits.h's ranges;
//     + ω_rest Σ_j ‖ω_j − ω_relaxed,j‖² + ω_temporal ‖x − x_{t−1}‖²
//     + ω_near Σ_k max(0, z_near − z_k)²                  the body's near-plane barrier.
// The 2D term is relative to the hand's own wrist landmark, so that where the body's fitted wrist
// sits a few pixels off the hand network's, the fingers are not bent to make up for it. The
// barrier (near_plane_cost.h's 100 mm) is the body's: on a webcam close-up the body's wrist sits
// at it, and the fingers, pointing at the lens, would otherwise pass it and the camera (their
// projection then lands anywhere); the 2D term projects a joint nearer than z_near / 10 as if it
// were there, so that a start with joints behind the camera is still solved, not given up.

// The weights and solver settings of the finger fit.
struct HandFitWeights {
  // Per bone of the hand, mm². > 0.
  double direction_weight = 1.0;
  // Per landmark, px² (at about 1 m a pixel is 1.4 mm across a hand). >= 0.
  double projection_weight = 1.0;
  // The finger joint-limit prior (not in the paper: the body has none), mm² per rad² beyond a
  // joint's range. >= 0. Large: 0.1 rad beyond a range costs as much as a 30 mm bone error.
  double limit_weight = 1e5;
  // The pull of every finger rotation towards the relaxed hand, mm² per rad². >= 0. Small: it only
  // decides what the landmarks leave open (a phalanx's twist about itself).
  double rest_weight = 30.0;
  // The pull towards the previous frame's solution (a tracked hand), mm² per rad². >= 0.
  double temporal_weight = 300.0;
  // The near-plane barrier per hand joint, per mm² nearer than near_plane_cost.h's kNearPlaneMm
  // (the body's weight). >= 0.
  double near_weight = 1000.0;
  // LM iterations of a warm-started frame and of a hand's first frame (from closed form). > 0.
  int max_iterations = 6;
  int initial_iterations = 20;
  // A warm-started frame whose bones miss the landmarks' directions by more than this (RMS over
  // the bones, mm) is solved again from closed form, and the better fit is kept. > 0.
  double restart_bone_error_mm = 8.0;

  Status Validate() const;
};

// Where the hand hangs: the body's fitted wrist in camera space.
struct HandAnchor {
  Eigen::Vector3d wrist_in_cam = Eigen::Vector3d::Zero();  // P^G of the body's wrist, mm.
  // The global rotation of the wrist's parent (camera_from_forearm): what the wrist's local
  // rotation is relative to.
  Eigen::Matrix3d forearm_rotation = Eigen::Matrix3d::Identity();
};

// The rest offsets of one hand's bones (skeleton.h), mm.
struct HandBones {
  Eigen::Vector3d hand_offset = Eigen::Vector3d::Zero();  // The body's hand joint from the wrist.
  std::array<Eigen::Vector3d, kNumHandJoints> offsets{};   // Each hand joint from its parent.

  // From a skeleton of BodyWithHandsTopology().
  static HandBones FromSkeleton(const Skeleton& skeleton, HandSide side);
};

// One hand's rotations: the body wrist joint's local rotation and each hand joint's (tips:
// identity).
struct HandPose {
  Eigen::Matrix3d wrist = Eigen::Matrix3d::Identity();
  std::array<Eigen::Matrix3d, kNumHandJoints> fingers{};
};

// The hand's joint positions in camera space, mm.
struct HandPositions {
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();  // The body's hand joint (r_hand / l_hand).
  std::array<Eigen::Vector3d, kNumHandJoints> joints{};
};
HandPositions HandForwardKinematics(const HandBones& bones, const HandAnchor& anchor,
                                    const HandPose& pose);

// The landmarks one solve fits: MediaPipe's 21 (core/hands.h), world in mm (camera axes, any
// origin), image in undistorted pixels.
struct HandLandmarks {
  std::array<Eigen::Vector3d, kNumHandLandmarks> world_mm{};
  std::array<Eigen::Vector2d, kNumHandLandmarks> image_px{};
};

// Where the landmarks put the joints of a hand, relative to landmark 0 (the wrist), mm: the body's
// hand joint at the knuckles' centre (the mean of the four finger MCPs), hand joint i at landmark
// i + 1. What the bone directions and the calibration read.
HandPositions HandJointsFromLandmarks(const std::array<Eigen::Vector3d, kNumHandLandmarks>& world_mm);

// The hand network's world landmarks sometimes come mirrored in depth (a z-flip keeps every image
// landmark; on the shared video MediaPipe's fingers curl to the back of the hand in about one hand
// in five, which no hand can do). Whether `world_mm` curls its fingers (MCP to PIP and to tip,
// four fingers) to the back of a `side` hand, as its palm is oriented by the wrist, index and
// little-finger MCP; then the landmarks mirrored in z about the wrist's are the hand's.
bool CurlsBackwards(HandSide side, const std::array<Eigen::Vector3d, kNumHandLandmarks>& world_mm);
// `world_mm` mirrored in z about landmark 0.
std::array<Eigen::Vector3d, kNumHandLandmarks> MirroredInDepth(
    const std::array<Eigen::Vector3d, kNumHandLandmarks>& world_mm);

// The closed-form start of a hand's first frame: the wrist rotation that turns the rest palm
// (wrist, knuckles, thumb base) onto the landmarks' (Kabsch), and each finger joint the smallest
// rotation that points its bone along the landmarks', parents first.
HandPose InitialHandPose(const HandBones& bones, const HandAnchor& anchor,
                         const HandLandmarks& landmarks);

struct HandFitSummary {
  int iterations = 0;
  // The weighted terms at the solution.
  double direction_cost = 0.0, projection_cost = 0.0, limit_cost = 0.0, rest_cost = 0.0,
         temporal_cost = 0.0, near_cost = 0.0, total_cost = 0.0;
  std::string termination;
};

// Fits hand `side` from `start` (the previous frame's solution, or InitialHandPose on a hand's
// first frame) with at most `max_iterations` LM iterations; with `temporal`, the temporal term
// pulls towards `start`. `camera` projects; every hand joint must stay in front of it.
HandPose FitHand(HandSide side, const HandBones& bones, const HandAnchor& anchor,
                 const HandLandmarks& landmarks, const PinholeCamera& camera,
                 const HandFitWeights& weights, const HandPose& start, bool temporal,
                 int max_iterations, HandFitSummary* summary);

}  // namespace vnect::fitting
