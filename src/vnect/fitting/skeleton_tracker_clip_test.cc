// The tracker on real motion capture that once failed (../shared/data, docs/fitting.md "What still
// fails"): `vnect synth`'s default noise, calibrated from the first 100 frames as `vnect fit` does.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vnect/eval/metrics.h"
#include "vnect/eval/synthetic_observations.h"
#include "vnect/fitting/raw_baseline.h"
#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/io/mocap_clip.h"
#include "vnect/skeleton/kinematics.h"

namespace vnect {
namespace {

// Sum of the one-child bones' lengths (the size that sets the fitted depth) over that of the truth
// (whose one-child bones are rigid in these rigs).
double CalibratedSizeOverTruth(const Skeleton& skeleton, const SkeletonPose& truth) {
  double calibrated = 0.0, real = 0.0;
  for (int j = 0; j < kNumJoints; ++j) {
    if (j == kRootJoint || skeleton.topology().children(kJointParent[j]).size() != 1) continue;
    calibrated += skeleton.bone_length_mm(j);
    real += (truth.joints_3d_global_mm[j] - truth.joints_3d_global_mm[kJointParent[j]]).norm();
  }
  return calibrated / real;
}

// The back flip at `vnect synth`'s default noise, and a tracker calibrated from its first 100
// frames as `vnect fit` does.
struct CalibratedBackFlip {
  std::optional<SyntheticSequence> sequence;  // Has no default (its camera).
  std::unique_ptr<SkeletonTracker> tracker;
};

void SetUpBackFlip(CalibratedBackFlip* out) {
  auto clip =
      LoadMocapClip(std::string(VNECT_DATA_DIR) + "/bvh/more/mass_origin_unstated/backflip.bvh");
  ASSERT_TRUE(clip.ok()) << clip.status().ToString();
  auto sequence = Synthesize(*clip, SynthOptions());
  ASSERT_TRUE(sequence.ok()) << sequence.status().ToString();
  out->sequence = std::move(*sequence);
  SkeletonTrackerOptions options;
  options.camera = out->sequence->camera;
  out->tracker = SkeletonTracker::Create(options).value();
  const std::span<const Observation> observations(out->sequence->observations);
  const size_t calibration_frames = std::min<size_t>(100, observations.size());
  ASSERT_TRUE(out->tracker->CalibrateFrom(observations.first(calibration_frames)).ok());
}

TEST(SkeletonTrackerOnClips, BackFlipKeepsItsSizeAndNeverReinitialises) {
  // Upside down within a second. The previous calibration (bones projected onto their direction a
  // few frames away) made the one-child bones 23 % short in all (size 0.775), and the fit fell back
  // to the closed-form initialisation at frames 1, 4 and 8.
  CalibratedBackFlip flip;
  ASSERT_NO_FATAL_FAILURE(SetUpBackFlip(&flip));
  const SyntheticSequence& sequence = *flip.sequence;
  SkeletonTracker& tracker = *flip.tracker;
  EXPECT_NEAR(CalibratedSizeOverTruth(tracker.skeleton(), sequence.truth.front()), 1.0, 0.03);
  for (const Observation& o : sequence.observations) {
    auto pose = tracker.Process(o);
    ASSERT_TRUE(pose.ok()) << pose.status().ToString();
    EXPECT_FALSE(tracker.last_fit_summary().reinitialized)
        << "frame " << o.frame << ": " << tracker.last_fit_summary().BriefReport();
  }
}

TEST(SkeletonTrackerOnClips, BackFlipFollowsTheTurnsAccelerationAndBeatsRawThreefold) {
  // Issue 2's criteria on the clip that failed last: the 1-Euro filters on K and P^L estimated the
  // speed that opens them through a 1 Hz low-pass, which reached the flip's speed about 5 frames
  // late, so the output smoothed away the turn's real acceleration (2.5x below raw, PCK@150 0.874
  // vs 0.950 raw). With faster filters the fit needs the damped constant-angular-velocity warm
  // start to keep up with the turn (the first test: no closed-form restart).
  CalibratedBackFlip flip;
  ASSERT_NO_FATAL_FAILURE(SetUpBackFlip(&flip));
  const SyntheticSequence& sequence = *flip.sequence;
  SkeletonTracker& tracker = *flip.tracker;
  std::vector<SkeletonPose> raw, fitted;
  for (const Observation& o : sequence.observations) {
    raw.push_back(fitting::RawPoseFromObservation(sequence.camera, o));
    auto pose = tracker.Process(o);
    ASSERT_TRUE(pose.ok()) << pose.status().ToString();
    fitted.push_back(*pose);
  }
  const SequenceMetrics r = EvaluateSequence(raw, sequence.truth).value();
  const SequenceMetrics f = EvaluateSequence(fitted, sequence.truth).value();
  EXPECT_GE(r.accel_error_mm_per_frame2, 3.0 * f.accel_error_mm_per_frame2)
      << "raw " << r.accel_error_mm_per_frame2 << " fitted " << f.accel_error_mm_per_frame2;
  EXPECT_LT(f.mpjpe_mm, r.mpjpe_mm);
  EXPECT_GT(f.pck, r.pck);
}

}  // namespace
}  // namespace vnect
