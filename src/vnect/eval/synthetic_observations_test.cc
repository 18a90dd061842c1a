#include "vnect/eval/synthetic_observations.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "vnect/eval/mocap_floor.h"
#include "vnect/eval/stature.h"

namespace vnect {
namespace {

MocapClip LoadShared(const std::string& file) {
  auto clip = LoadMocapClip(std::string(VNECT_DATA_DIR) + "/bvh/" + file);
  CHECK(clip.ok()) << clip.status().ToString();
  return *std::move(clip);
}

SynthOptions NoiseFree() {
  SynthOptions options;
  options.noise = {.keypoint_sigma_px = 0,
                   .joint_sigma_xy_mm = 0,
                   .joint_sigma_z_mm = 0,
                   .outlier_rate = 0,
                   .missing_rate = 0};
  return options;
}

TEST(Synthesize, NoiseFreeObservationsAreExactProjectionsInsideTheImage) {
  const MocapClip clip = LoadShared("bandai_namco/dataset-1_walk_normal_001.bvh");  // 30 fps.
  const auto seq = Synthesize(clip, NoiseFree());
  ASSERT_TRUE(seq.ok()) << seq.status().ToString();
  ASSERT_EQ(seq->observations.size(), clip.frames_mm.size());
  double min_u = 1e9, max_u = -1e9, min_v = 1e9, max_v = -1e9;
  for (size_t f = 0; f < seq->truth.size(); ++f) {
    const SkeletonPose& truth = seq->truth[f];
    const Observation& obs = seq->observations[f];
    EXPECT_EQ(obs.frame, truth.frame);
    EXPECT_EQ(obs.image_size, Eigen::Vector2i(1280, 720));
    for (int j = 0; j < kNumJoints; ++j) {
      const Eigen::Vector3d& x = truth.joints_3d_global_mm[j];
      ASSERT_GT(x.z(), 500.0);
      const Eigen::Vector2d uv = obs.keypoints_2d[j].px;
      EXPECT_NEAR((uv - seq->camera.Project(x)).norm(), 0.0, 1e-9);
      EXPECT_NEAR((obs.joints_3d_mm[j] - (x - truth.root_mm)).norm(), 0.0, 1e-9);
      min_u = std::min(min_u, uv.x()), max_u = std::max(max_u, uv.x());
      min_v = std::min(min_v, uv.y()), max_v = std::max(max_v, uv.y());
    }
    // Bone lengths of the truth are the clip's (a rigid camera transform).
    EXPECT_NEAR(
        (truth.joints_3d_global_mm[kLeftKnee] - truth.joints_3d_global_mm[kLeftAnkle]).norm(),
        (clip.frames_mm[f][kLeftKnee] - clip.frames_mm[f][kLeftAnkle]).norm(), 1e-9);
  }
  // Inside the 5 % margin, and the camera as close as that allows: one side touches it.
  EXPECT_GE(min_u, 64.0 - 1e-6);
  EXPECT_LE(max_u, 1216.0 + 1e-6);
  EXPECT_GE(min_v, 36.0 - 1e-6);
  EXPECT_LE(max_v, 684.0 + 1e-6);
  EXPECT_TRUE(std::abs(min_u - 64) < 1e-3 || std::abs(max_u - 1216) < 1e-3 ||
              std::abs(min_v - 36) < 1e-3 || std::abs(max_v - 684) < 1e-3);
  // The person stands upright in the image: head above (smaller v than) the ankles.
  const SkeletonPose& t0 = seq->truth[0];
  EXPECT_LT(t0.joints_3d_global_mm[kHeadTop].y(), t0.joints_3d_global_mm[kLeftAnkle].y() - 1000);
}

TEST(Synthesize, ResamplesToTheRequestedRateWithoutInterpolating) {
  const MocapClip clip = LoadShared("cmu/131_03.bvh");  // 1102 frames at 120 fps.
  SynthOptions options = NoiseFree();
  options.fps = 30.0;
  const auto seq = Synthesize(clip, options);
  ASSERT_TRUE(seq.ok());
  EXPECT_EQ(seq->truth.size(), 276u);  // Source frames 0, 4, ..., 1100.
  for (size_t k = 1; k < seq->truth.size(); ++k) {
    const int64_t dt_us = seq->truth[k].timestamp_us - seq->truth[k - 1].timestamp_us;
    EXPECT_NEAR(dt_us, 33'333, 1);
  }
  options.fps = 240.0;  // Above the clip's 120: lowered to it.
  const auto full = Synthesize(clip, options);
  ASSERT_TRUE(full.ok());
  EXPECT_DOUBLE_EQ(full->fps, 1.0 / clip.frame_time_s);
  EXPECT_EQ(full->truth.size(), clip.frames_mm.size());
}

TEST(Synthesize, SameSeedSameOutputOtherSeedOther) {
  const MocapClip clip = LoadShared("bandai_namco/dataset-1_run_normal_001.bvh");
  SynthOptions options;
  const auto a = Synthesize(clip, options);
  const auto b = Synthesize(clip, options);
  options.noise.seed = 2;
  const auto c = Synthesize(clip, options);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->observations[5].keypoints_2d[3].px, b->observations[5].keypoints_2d[3].px);
  EXPECT_EQ(a->observations[5].joints_3d_mm[3], b->observations[5].joints_3d_mm[3]);
  EXPECT_NE(a->observations[5].keypoints_2d[3].px, c->observations[5].keypoints_2d[3].px);
}

// The default noise has the documented statistics (measured on the longest Bandai clip).
TEST(Synthesize, DefaultNoiseHasTheDocumentedStatistics) {
  const MocapClip clip = LoadShared("more/bandai_namco/dataset-1_dance-short_normal_001.bvh");
  const SynthOptions options;
  const auto seq = Synthesize(clip, options);
  ASSERT_TRUE(seq.ok());
  int total = 0, missing = 0, outliers = 0, normal = 0;
  double sum_sq_px = 0, sum_sq_z = 0, sum_sq_x = 0, lag1 = 0;
  Eigen::Vector2d previous_error = Eigen::Vector2d::Zero();
  for (size_t f = 0; f < seq->truth.size(); ++f) {
    for (int j = 0; j < kNumJoints; ++j) {
      const Keypoint2D& k = seq->observations[f].keypoints_2d[j];
      ++total;
      if (k.confidence == 0.0) {
        ++missing;
        continue;
      }
      if (k.confidence < 0.7) {
        ++outliers;
        continue;
      }
      ++normal;
      const Eigen::Vector2d e = k.px - seq->camera.Project(seq->truth[f].joints_3d_global_mm[j]);
      sum_sq_px += e.squaredNorm() / 2;
      if (j == kLeftWrist) {
        lag1 += e.x() * previous_error.x();
        previous_error = e;
      }
      const Eigen::Vector3d e3 =
          seq->observations[f].joints_3d_mm[j] - seq->truth[f].joints_3d_mm[j];
      sum_sq_x += e3.x() * e3.x();
      sum_sq_z += e3.z() * e3.z();
    }
  }
  EXPECT_NEAR(static_cast<double>(missing) / total, 0.02, 0.004);
  EXPECT_NEAR(static_cast<double>(outliers) / total, 0.03 * 0.98, 0.005);
  EXPECT_NEAR(std::sqrt(sum_sq_px / normal), 4.0, 0.15);
  // Pelvis 3D is exactly 0, so 20 of 21 joints carry 3D noise.
  EXPECT_NEAR(std::sqrt(sum_sq_x / normal * 21.0 / 20.0), 25.0, 1.5);
  EXPECT_NEAR(std::sqrt(sum_sq_z / normal * 21.0 / 20.0), 50.0, 3.0);
  // Frame-to-frame correlation of one joint's 2D error ≈ 0.5.
  EXPECT_NEAR(lag1 / (seq->truth.size() * 16.0), 0.5, 0.12);
}

// The joint that a left/right swap exchanges `j` with, or `j` itself.
Joint Mirror(Joint j) {
  switch (j) {
    case kRightKnee: return kLeftKnee;
    case kLeftKnee: return kRightKnee;
    case kRightAnkle: return kLeftAnkle;
    case kLeftAnkle: return kRightAnkle;
    case kRightToe: return kLeftToe;
    case kLeftToe: return kRightToe;
    case kRightElbow: return kLeftElbow;
    case kLeftElbow: return kRightElbow;
    case kRightWrist: return kLeftWrist;
    case kLeftWrist: return kRightWrist;
    case kRightHand: return kLeftHand;
    case kLeftHand: return kRightHand;
    default: return j;
  }
}

bool SameJoint(const Observation& a, Joint ja, const Observation& b, Joint jb) {
  return a.keypoints_2d[ja].px == b.keypoints_2d[jb].px &&
         a.keypoints_2d[ja].confidence == b.keypoints_2d[jb].confidence &&
         a.joints_3d_mm[ja] == b.joints_3d_mm[jb];
}

// Swaps exchange whole limbs (2D, 3D and confidence), at the rate asked, in runs of the length
// asked, and leave every other number as it was without swaps (their draws come from their own
// stream).
TEST(Synthesize, SwapsExchangeLimbPairsInRunsWithoutMovingOtherDraws) {
  const MocapClip clip = LoadShared("more/bandai_namco/dataset-1_dance-short_normal_001.bvh");
  SynthOptions options;
  const auto plain = Synthesize(clip, options);
  options.noise.swap_rate = 0.2;
  options.noise.swap_run_frames = 3;
  const auto swapped = Synthesize(clip, options);
  ASSERT_TRUE(plain.ok() && swapped.ok());
  ASSERT_EQ(plain->observations.size(), swapped->observations.size());
  const size_t n = plain->observations.size();
  std::vector<bool> legs(n), arms(n);
  for (size_t f = 0; f < n; ++f) {
    const Observation& a = plain->observations[f];
    const Observation& b = swapped->observations[f];
    // A pair is swapped if any of its joints changed (a joint missing on both sides looks the
    // same either way).
    const auto changed = [&a, &b](std::initializer_list<Joint> joints) {
      for (const Joint j : joints) {
        if (!SameJoint(a, j, b, j)) return true;
      }
      return false;
    };
    legs[f] = changed({kLeftKnee, kLeftAnkle, kLeftToe, kRightKnee, kRightAnkle, kRightToe});
    arms[f] = changed({kLeftElbow, kLeftWrist, kLeftHand, kRightElbow, kRightWrist, kRightHand});
    for (int j = 0; j < kNumJoints; ++j) {
      const bool leg = j == kRightKnee || j == kLeftKnee || j == kRightAnkle || j == kLeftAnkle ||
                       j == kRightToe || j == kLeftToe;
      const bool arm = j == kRightElbow || j == kLeftElbow || j == kRightWrist ||
                       j == kLeftWrist || j == kRightHand || j == kLeftHand;
      const bool exchanged = (leg && legs[f]) || (arm && arms[f]);
      EXPECT_TRUE(SameJoint(a, exchanged ? Mirror(Joint(j)) : Joint(j), b, Joint(j)))
          << "frame " << f << " joint " << kJointName[j];
    }
  }
  for (const std::vector<bool>* pair : {&legs, &arms}) {
    const double rate = std::count(pair->begin(), pair->end(), true) / static_cast<double>(n);
    EXPECT_NEAR(rate, 0.2, 0.04);
    // Every run lasts at least 3 frames (overlapping runs merge), unless the clip ends it.
    size_t run = 0;
    for (size_t f = 0; f < n; ++f) {
      if ((*pair)[f]) ++run;
      if (run > 0 && (!(*pair)[f] || f + 1 == n)) {
        if (f + 1 < n) EXPECT_GE(run, 3u) << "run ending at frame " << f;
        run = 0;
      }
    }
  }
}

// Missing joints in runs: the same fraction missing, every run at least as long as asked, and the
// joints that are seen carry the same noise as without runs.
TEST(Synthesize, MissingRunsKeepTheRateAndTheirLength) {
  const MocapClip clip = LoadShared("more/bandai_namco/dataset-1_dance-short_normal_001.bvh");
  SynthOptions options;
  options.noise.missing_rate = 0.1;
  const auto single = Synthesize(clip, options);
  options.noise.missing_run_frames = 8;
  const auto runs = Synthesize(clip, options);
  ASSERT_TRUE(single.ok() && runs.ok());
  const size_t n = runs->observations.size();
  int missing = 0, seen_in_both = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    size_t run = 0;
    for (size_t f = 0; f < n; ++f) {
      const bool gone = runs->observations[f].keypoints_2d[j].confidence == 0.0;
      missing += gone ? 1 : 0;
      if (gone) ++run;
      if (run > 0 && (!gone || f + 1 == n)) {
        if (!gone) EXPECT_GE(run, 8u) << kJointName[j] << " run ending at frame " << f;
        run = 0;
      }
      if (!gone && single->observations[f].keypoints_2d[j].confidence > 0.0) {
        ++seen_in_both;
        EXPECT_TRUE(SameJoint(single->observations[f], Joint(j), runs->observations[f], Joint(j)));
      }
    }
  }
  EXPECT_NEAR(missing / static_cast<double>(n * kNumJoints), 0.1, 0.01);
  EXPECT_GT(seen_in_both, 0.7 * n * kNumJoints);
}

TEST(Synthesize, PlScaleMultipliesTheRootRelative3dOnly) {
  const MocapClip clip = LoadShared("bandai_namco/dataset-1_run_normal_001.bvh");
  SynthOptions options = NoiseFree();
  options.noise.p_l_scale = 1.1;
  const auto seq = Synthesize(clip, options);
  ASSERT_TRUE(seq.ok());
  for (size_t f = 0; f < seq->truth.size(); ++f) {
    for (int j = 0; j < kNumJoints; ++j) {
      const Observation& o = seq->observations[f];
      EXPECT_NEAR((o.joints_3d_mm[j] - 1.1 * seq->truth[f].joints_3d_mm[j]).norm(), 0.0, 1e-9);
      EXPECT_NEAR(
          (o.keypoints_2d[j].px - seq->camera.Project(seq->truth[f].joints_3d_global_mm[j])).norm(),
          0.0, 1e-9);
    }
  }
}

// The truth's floor is the clip's (MocapFloorHeightMm) carried into camera space: every truth
// joint's height above it is the mocap joint's world height above the floor.
TEST(Synthesize, TruthCarriesTheClipsFloorInCameraSpace) {
  const MocapClip clip = LoadShared("cmu/131_03.bvh");  // 120 fps, resampled to 30.
  const auto seq = Synthesize(clip, NoiseFree());
  ASSERT_TRUE(seq.ok());
  const auto floor_y = MocapFloorHeightMm(clip);
  ASSERT_TRUE(floor_y.ok());
  EXPECT_EQ(seq->floor_in_world_y_mm, *floor_y);
  EXPECT_NEAR(seq->floor_in_cam.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(seq->floor_in_cam.normal.y(), -1.0, 1e-12);  // Level camera, y down.
  for (size_t k = 0; k < seq->truth.size(); ++k) {
    const SkeletonPose& truth = seq->truth[k];
    ASSERT_TRUE(truth.ground.has_value() && truth.ground->plane.has_value());
    EXPECT_EQ(truth.ground->state, GroundState::kGiven);
    const size_t source = 4 * k;  // 120 → 30 fps.
    for (const Joint j : {kRightToe, kLeftAnkle, kHeadTop}) {
      EXPECT_NEAR(truth.ground->plane->HeightMm(truth.joints_3d_global_mm[j]),
                  clip.frames_mm[source][j].y() - *floor_y, 1e-6);
    }
  }
  // The stature is the truth's skeleton's (eval/stature.h), a person's.
  std::vector<Joints3D> joints;
  for (const SkeletonPose& truth : seq->truth) joints.push_back(truth.joints_3d_mm);
  EXPECT_DOUBLE_EQ(seq->stature_mm, StatureMm(joints).value());
  EXPECT_GT(seq->stature_mm, 1400.0);
  EXPECT_LT(seq->stature_mm, 2000.0);
}

TEST(SynthNoiseSettings, NamesResolveToValidDistinctSettings) {
  const auto settings = SynthNoiseSettings();
  ASSERT_GE(settings.size(), 8u);
  EXPECT_EQ(settings[0].name, "default");
  std::set<std::string_view> names;
  for (const NamedSynthNoise& setting : settings) {
    EXPECT_TRUE(names.insert(setting.name).second) << setting.name;
    EXPECT_TRUE(setting.options.Validate().ok()) << setting.name;
    const auto by_name = SynthNoiseByName(setting.name);
    ASSERT_TRUE(by_name.ok());
    EXPECT_EQ(by_name->keypoint_sigma_px, setting.options.keypoint_sigma_px);
  }
  for (const char* name : {"default", "half", "double", "correlated", "outliers", "scale-0.9",
                           "scale-1.1", "missing"}) {
    EXPECT_TRUE(names.count(name)) << name;
  }
  const SynthNoiseOptions base;
  EXPECT_EQ(SynthNoiseByName("default")->joint_sigma_z_mm, base.joint_sigma_z_mm);
  EXPECT_EQ(SynthNoiseByName("half")->joint_sigma_z_mm, 0.5 * base.joint_sigma_z_mm);
  EXPECT_EQ(SynthNoiseByName("double")->outlier_rate, 2.0 * base.outlier_rate);
  EXPECT_EQ(SynthNoiseByName("correlated")->temporal_correlation, 0.9);
  EXPECT_GT(SynthNoiseByName("outliers")->swap_rate, 0.0);
  EXPECT_EQ(SynthNoiseByName("scale-0.9")->p_l_scale, 0.9);
  EXPECT_EQ(SynthNoiseByName("scale-1.1")->p_l_scale, 1.1);
  EXPECT_GT(SynthNoiseByName("missing")->missing_run_frames, 1);
  const auto unknown = SynthNoiseByName("loud");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("scale-1.1"), std::string::npos);
}

TEST(SynthOptions, ValidateRejectsBadValues) {
  EXPECT_TRUE(SynthOptions{}.Validate().ok());
  SynthOptions bad;
  bad.noise.missing_rate = 1.5;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.camera.vertical_fov_deg = 180;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.noise.temporal_correlation = 1.0;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.noise.p_l_scale = 0.4;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.noise.swap_rate = -0.1;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.noise.missing_run_frames = 0;
  EXPECT_FALSE(bad.Validate().ok());
  bad = {};
  bad.noise.swap_run_frames = 0;
  EXPECT_FALSE(bad.Validate().ok());
}

}  // namespace
}  // namespace vnect
