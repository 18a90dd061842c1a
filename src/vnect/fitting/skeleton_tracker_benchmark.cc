// Per-frame cost of the kinematic back end (filters + retargeting + fit + P^G filter) on
// CNN-like observations of real mocap (`vnect synth`'s default noise on CMU 01_01, 30 fps).
// Issue 2's target: <= 1 ms per frame median on one core. With hands (issue 9), both hands'
// landmarks are added to every frame (a hand curling and opening at 1 Hz, at the body's wrists)
// and the fingers are fitted too.
#include <benchmark/benchmark.h>

#include <cmath>

#include "vnect/eval/synthetic_observations.h"
#include "vnect/fitting/finger_limits.h"
#include "vnect/fitting/hand_fit.h"
#include "vnect/fitting/raw_baseline.h"
#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/geometry/rotation.h"
#include "vnect/io/mocap_clip.h"

namespace vnect {
namespace {

const SyntheticSequence& Sequence() {
  static const SyntheticSequence sequence = [] {
    auto clip = LoadMocapClip(std::string(VNECT_DATA_DIR) + "/bvh/cmu/01_01.bvh");
    CHECK(clip.ok()) << clip.status().ToString();
    auto synthesized = Synthesize(*clip, SynthOptions());
    CHECK(synthesized.ok()) << synthesized.status().ToString();
    return *std::move(synthesized);
  }();
  return sequence;
}

// Both hands, curling by `curl` in [0, 1], placed at the observation's wrists: world landmarks from
// the default hand's forward kinematics, image landmarks their projection at the root's depth.
Hands SyntheticHands(const Observation& o, const PinholeCamera& camera, double curl) {
  static const Skeleton skeleton = Skeleton::Default(1700.0, BodyWithHandsTopology()).value();
  Hands hands;
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    fitting::HandPose pose;
    for (int i = 0; i < kNumHandJoints; ++i) {
      pose.fingers[i] = Eigen::Matrix3d::Identity();
      if (!fitting::IsRotatedHandJoint(i)) continue;
      pose.fingers[i] = ExpSO3(curl * fitting::AxesOfHandJoint(side, i).flexion);
    }
    const fitting::HandPositions p = fitting::HandForwardKinematics(
        fitting::HandBones::FromSkeleton(skeleton, side), fitting::HandAnchor{}, pose);
    const int wrist = side == HandSide::kRight ? kRightWrist : kLeftWrist;
    const double depth_mm = 3000.0 + o.joints_3d_mm[wrist].z();
    HandObservation hand;
    hand.tracked = true;
    hand.score = 1.0;
    for (int k = 0; k < kNumHandLandmarks; ++k) {
      const Eigen::Vector3d w = k == 0 ? Eigen::Vector3d::Zero() : p.joints[k - 1];
      hand.world_landmarks_mm[k] = w;
      hand.landmarks_px[k] << o.keypoints_2d[wrist].px + camera.fx() * w.head<2>() / depth_mm, 0.0;
    }
    (side == HandSide::kRight ? hands.right : hands.left) = hand;
  }
  return hands;
}

// One iteration = one frame through SkeletonTracker::Process, cycling through the clip (the
// tracker is reset at the end of the clip, so a re-initialisation is included once per cycle).
// Arguments: LM iterations; grounding (the floor, contacts and the foot-lock solve): 0 off, 1 as
// `vnect fit` locks feet, 2 with the solve moving the legs only at ω_lock 10 (`vnect run`'s,
// pipeline/cnn_tracker_options.cc); hands (both hands' fingers fitted) on or off.
void BM_SkeletonTrackerProcess(benchmark::State& state) {
  static const std::vector<Observation> with_hands = [] {
    std::vector<Observation> observations = Sequence().observations;
    for (size_t i = 0; i < observations.size(); ++i) {
      const double curl = 0.5 + 0.5 * std::sin(2.0 * M_PI * observations[i].timestamp_us * 1e-6);
      observations[i].hands = SyntheticHands(observations[i], Sequence().camera, curl);
    }
    return observations;
  }();
  const SyntheticSequence& sequence = Sequence();
  const bool hands = state.range(2) != 0;
  const std::vector<Observation>& observations = hands ? with_hands : sequence.observations;
  SkeletonTrackerOptions options;
  options.camera = sequence.camera;
  options.fitter.max_iterations = static_cast<int>(state.range(0));
  options.grounding.enabled = state.range(1) != 0;
  options.grounding.solver.legs_only = state.range(1) == 2;
  if (options.grounding.solver.legs_only) options.grounding.solver.lock_weight = 10.0;
  options.hands.enabled = hands;
  auto tracker = SkeletonTracker::Create(options).value();
  size_t i = 0;
  for (auto _ : state) {
    if (i == observations.size()) {
      tracker->Reset();
      i = 0;
    }
    auto pose = tracker->Process(observations[i++]);
    benchmark::DoNotOptimize(pose);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SkeletonTrackerProcess)
    ->ArgsProduct({{5, 10}, {0, 1, 2}, {0, 1}})
    ->ArgNames({"iterations", "grounding", "hands"})
    ->Unit(benchmark::kMicrosecond);

// The raw per-frame baseline (`vnect fit --raw`): the closed-form root only.
void BM_RawBaseline(benchmark::State& state) {
  const SyntheticSequence& sequence = Sequence();
  size_t i = 0;
  for (auto _ : state) {
    if (i == sequence.observations.size()) i = 0;
    auto pose = fitting::RawPoseFromObservation(sequence.camera, sequence.observations[i++]);
    benchmark::DoNotOptimize(pose);
  }
}
BENCHMARK(BM_RawBaseline)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace vnect
