#include "vnect/eval/synthetic_observations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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
}

}  // namespace
}  // namespace vnect
