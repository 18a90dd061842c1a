// `vnect run`'s whole job on the shared video with the real BlazePose models: every frame
// tracked, outputs complete, and the fitted skeleton far steadier than the raw network output.
#include "vnect/pipeline/run_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "vnect/fitting/root_solver.h"
#include "vnect/geometry/camera.h"
#include "vnect/io/pose_jsonl.h"
#include "vnect/video/frame_source.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

const std::string kVideo = std::string(VNECT_DATA_DIR) + "/video/single_person_white_bg.mp4";

// Jitter as docs/run.md defines it: the mean, over consecutive frame triples and the 14
// evaluation joints, of |p_{t+1} − 2 p_t + p_{t−1}| in mm (the second difference: acceleration
// per frame²). A smooth motion has a small one; per-frame noise makes it large.
double MeanSecondDifferenceMm(const std::vector<Joints3D>& frames) {
  double sum = 0.0;
  int count = 0;
  for (size_t t = 1; t + 1 < frames.size(); ++t) {
    for (Joint j : kEvalJoints) {
      sum += (frames[t + 1][j] - 2.0 * frames[t][j] + frames[t - 1][j]).norm();
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

// A zero-phase Gaussian smoothing (σ = 2 frames, ±3σ, renormalised at the ends) of `frames`: an
// offline stand-in for the true motion, which a causal tracker cannot compute.
std::vector<Joints3D> SmoothReference(const std::vector<Joints3D>& frames) {
  constexpr double kSigma = 2.0;
  constexpr int kRadius = 6;
  std::vector<Joints3D> smooth(frames.size());
  for (int t = 0; t < static_cast<int>(frames.size()); ++t) {
    for (int j = 0; j < kNumJoints; ++j) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weight = 0.0;
      for (int k = std::max(0, t - kRadius);
           k <= std::min(static_cast<int>(frames.size()) - 1, t + kRadius); ++k) {
        double w = std::exp(-0.5 * (k - t) * (k - t) / (kSigma * kSigma));
        sum += w * frames[k][j];
        weight += w;
      }
      smooth[t][j] = sum / weight;
    }
  }
  return smooth;
}

// Acceleration error against a reference: the mean over interior frames and the 14 evaluation
// joints of |a_pred − a_ref|, with a = the second difference (mm/frame², as `vnect eval`).
double AccelerationErrorMm(const std::vector<Joints3D>& pred, const std::vector<Joints3D>& ref) {
  double sum = 0.0;
  int count = 0;
  for (size_t t = 1; t + 1 < pred.size(); ++t) {
    for (Joint j : kEvalJoints) {
      Eigen::Vector3d a_pred = pred[t + 1][j] - 2.0 * pred[t][j] + pred[t - 1][j];
      Eigen::Vector3d a_ref = ref[t + 1][j] - 2.0 * ref[t][j] + ref[t - 1][j];
      sum += (a_pred - a_ref).norm();
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

TEST(RunJob, TracksTheSharedVideoSteadily) {
  fs::path dir = fs::temp_directory_path() / "vnect_run_job_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunJobOptions options;
  options.input = kVideo;
  options.model = "full";
  options.regressor.model_dir = VNECT_MODEL_DIR;
  options.outputs.json_path = (dir / "poses.jsonl").string();
  options.bvh_path = (dir / "motion.bvh").string();
  auto job = RunJob::Create(options);
  ASSERT_TRUE(job.ok()) << job.status().ToString();

  auto camera = PinholeCamera::FromVerticalFov(54.0, 960, 540);
  ASSERT_TRUE(camera.ok());
  std::vector<Joints3D> raw_local, raw_global, fitted_local, fitted_global;
  int untracked = 0;
  PipelineSummary summary;
  Status status = (*job)->Run(
      [&](const FrameResult& r, const PipelineSummary&) {
        if (r.pose.state == TrackingState::kUntracked || !r.estimate.detected) {
          ++untracked;
          return;
        }
        // The raw per-frame estimate: the network's P^L placed at the root that best
        // re-projects it onto its own 2D keypoints.
        std::array<Eigen::Vector2d, kNumJoints> px;
        std::array<double, kNumJoints> weights;
        for (int j = 0; j < kNumJoints; ++j) {
          px[j] = r.estimate.keypoints_2d[j].px;
          weights[j] = r.estimate.keypoints_2d[j].confidence;
        }
        auto root = fitting::SolveRootPosition(*camera, r.estimate.joints_3d_mm, px, weights);
        ASSERT_TRUE(root.ok()) << root.status().ToString();
        Joints3D global;
        for (int j = 0; j < kNumJoints; ++j) global[j] = r.estimate.joints_3d_mm[j] + *root;
        raw_local.push_back(r.estimate.joints_3d_mm);
        raw_global.push_back(global);
        fitted_local.push_back(r.pose.joints_3d_mm);
        fitted_global.push_back(r.pose.joints_3d_global_mm);
      },
      &summary);
  ASSERT_TRUE(status.ok()) << status.ToString();

  EXPECT_GE(summary.frames, 205);
  EXPECT_EQ(untracked, 0);
  EXPECT_EQ(summary.tracked_frames, summary.frames);
  EXPECT_EQ(summary.dropped_frames, 0);

  const double raw_local_jitter = MeanSecondDifferenceMm(raw_local);
  const double fitted_local_jitter = MeanSecondDifferenceMm(fitted_local);
  const double raw_global_jitter = MeanSecondDifferenceMm(raw_global);
  const double fitted_global_jitter = MeanSecondDifferenceMm(fitted_global);
  std::printf("mean |second difference|, mm/frame^2: root-relative raw %.2f fitted %.2f (%.2fx); "
              "global raw %.2f fitted %.2f (%.2fx)\n",
              raw_local_jitter, fitted_local_jitter, raw_local_jitter / fitted_local_jitter,
              raw_global_jitter, fitted_global_jitter, raw_global_jitter / fitted_global_jitter);
  // Against the smoothed raw estimate as the reference motion.
  const std::vector<Joints3D> ref_local = SmoothReference(raw_local);
  const std::vector<Joints3D> ref_global = SmoothReference(raw_global);
  const double raw_local_accel = AccelerationErrorMm(raw_local, ref_local);
  const double fitted_local_accel = AccelerationErrorMm(fitted_local, ref_local);
  const double raw_global_accel = AccelerationErrorMm(raw_global, ref_global);
  const double fitted_global_accel = AccelerationErrorMm(fitted_global, ref_global);
  std::printf("acceleration error vs smoothed raw, mm/frame^2: root-relative raw %.2f fitted %.2f "
              "(%.2fx); global raw %.2f fitted %.2f (%.2fx)\n",
              raw_local_accel, fitted_local_accel, raw_local_accel / fitted_local_accel,
              raw_global_accel, fitted_global_accel, raw_global_accel / fitted_global_accel);
  // Measured with the paper's back-end settings (docs/run.md): 2.5–3.2x. The target is
  // 3x; this guards what is reached, with a margin for decoder and model differences.
  EXPECT_GE(raw_global_accel, 2.3 * fitted_global_accel);
  EXPECT_GE(raw_local_accel, 2.6 * fitted_local_accel);
  EXPECT_GE(raw_global_jitter, 2.1 * fitted_global_jitter);
  EXPECT_GE(raw_local_jitter, 2.4 * fitted_local_jitter);

  auto poses = ReadPoses(options.outputs.json_path);
  ASSERT_TRUE(poses.ok()) << poses.status().ToString();
  EXPECT_EQ(static_cast<int64_t>(poses->size()), summary.frames);
  EXPECT_TRUE(fs::exists(options.bvh_path));
}

TEST(RunJob, PersonWhoLeavesIsUntrackedAndRecoveredOnReturn) {
  // The shared video's frames 0–29, then 15 empty (white) frames, then frames 30–59.
  fs::path dir = fs::temp_directory_path() / "vnect_run_job_test_leave";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string clip = (dir / "leave_and_return.avi").string();
  {
    auto source = OpenFrameSource(kVideo, {});
    ASSERT_TRUE(source.ok());
    cv::VideoWriter writer(clip, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(960, 540));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 60; ++i) {
      if (i == 30) {
        for (int k = 0; k < 15; ++k) writer.write(cv::Mat(540, 960, CV_8UC3, cv::Scalar(250, 250, 250)));
      }
      writer.write((**(*source)->Next()).bgr);
    }
  }
  RunJobOptions options;
  options.input = clip;
  options.model = "lite";
  options.regressor.model_dir = VNECT_MODEL_DIR;
  auto job = RunJob::Create(options);
  ASSERT_TRUE(job.ok()) << job.status().ToString();
  std::vector<TrackingState> states;
  PipelineSummary summary;
  ASSERT_TRUE((*job)->Run([&](const FrameResult& r, const PipelineSummary&) {
                  states.push_back(r.pose.state);
                }, &summary).ok());
  ASSERT_EQ(states.size(), 75u);
  for (int i = 0; i < 30; ++i) EXPECT_NE(states[i], TrackingState::kUntracked) << i;
  for (int i = 30; i < 45; ++i) EXPECT_EQ(states[i], TrackingState::kUntracked) << i;
  // The detector finds her again on the first frame she is back.
  for (int i = 45; i < 75; ++i) EXPECT_NE(states[i], TrackingState::kUntracked) << i;
  EXPECT_EQ(summary.losses, 1);
  EXPECT_EQ(summary.tracked_frames, 60);
}

}  // namespace
}  // namespace vnect
