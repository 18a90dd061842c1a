// Per-frame cost of the kinematic back end (filters + retargeting + fit + P^G filter) on
// CNN-like observations of real mocap (`vnect synth`'s default noise on CMU 01_01, 30 fps).
// Issue 2's target: <= 1 ms per frame median on one core.
#include <benchmark/benchmark.h>

#include "vnect/eval/synthetic_observations.h"
#include "vnect/fitting/raw_baseline.h"
#include "vnect/fitting/skeleton_tracker.h"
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

// One iteration = one frame through SkeletonTracker::Process, cycling through the clip (the
// tracker is reset at the end of the clip, so a re-initialisation is included once per cycle).
// Arguments: LM iterations; grounding (the floor, contacts and the foot-lock solve) on or off.
void BM_SkeletonTrackerProcess(benchmark::State& state) {
  const SyntheticSequence& sequence = Sequence();
  SkeletonTrackerOptions options;
  options.camera = sequence.camera;
  options.fitter.max_iterations = static_cast<int>(state.range(0));
  options.grounding.enabled = state.range(1) != 0;
  auto tracker = SkeletonTracker::Create(options).value();
  size_t i = 0;
  for (auto _ : state) {
    if (i == sequence.observations.size()) {
      tracker->Reset();
      i = 0;
    }
    auto pose = tracker->Process(sequence.observations[i++]);
    benchmark::DoNotOptimize(pose);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SkeletonTrackerProcess)
    ->ArgsProduct({{5, 10}, {0, 1}})
    ->ArgNames({"iterations", "grounding"})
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
