// `vnect run`'s whole job on the shared video with the real BlazePose models: every frame
// tracked, outputs complete, and the fitted skeleton at least 3x steadier than the raw network
// output without trailing it (docs/run.md, "Jitter").
#include "vnect/pipeline/run_job.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/fitting/root_solver.h"
#include "vnect/fitting/skeleton_tracker.h"
#include "vnect/geometry/camera.h"
#include "vnect/io/pose_jsonl.h"
#include "vnect/output/single_person.h"
#include "vnect/pipeline/cnn_tracker_options.h"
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

// The bias a smoother pays: the mean distance of `pred` to the reference over all frames and
// the 14 evaluation joints, mm.
double MeanDistanceMm(const std::vector<Joints3D>& pred, const std::vector<Joints3D>& ref) {
  double sum = 0.0;
  int count = 0;
  for (size_t t = 0; t < pred.size(); ++t) {
    for (Joint j : kEvalJoints) {
      sum += (pred[t][j] - ref[t][j]).norm();
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

// How many frames `delayed` trails `raw` at joint j: the shift s (sub-frame, by a parabola through
// the peak and its neighbours) that maximises the cross-correlation Σ_t a(t) b(t + s) of the
// mean-free trajectories along the axis on which the raw joint moves most.
double LagFrames(const std::vector<Joints3D>& raw, const std::vector<Joints3D>& delayed, Joint j) {
  const int n = static_cast<int>(raw.size());
  std::array<double, 3> raw_mean{}, delayed_mean{}, raw_variance{};
  for (int t = 0; t < n; ++t) {
    for (int c = 0; c < 3; ++c) {
      raw_mean[c] += raw[t][j][c] / n;
      delayed_mean[c] += delayed[t][j][c] / n;
    }
  }
  for (int t = 0; t < n; ++t) {
    for (int c = 0; c < 3; ++c) raw_variance[c] += std::pow(raw[t][j][c] - raw_mean[c], 2);
  }
  const int axis = static_cast<int>(std::max_element(raw_variance.begin(), raw_variance.end()) -
                                    raw_variance.begin());
  auto correlation = [&](int shift) {
    double sum = 0.0;
    int count = 0;
    for (int t = std::max(0, -shift); t < std::min(n, n - shift); ++t) {
      sum += (raw[t][j][axis] - raw_mean[axis]) * (delayed[t + shift][j][axis] - delayed_mean[axis]);
      ++count;
    }
    return sum / count;
  };
  constexpr int kMaxShift = 10;
  int best = -kMaxShift;
  for (int s = -kMaxShift + 1; s <= kMaxShift; ++s) {
    if (correlation(s) > correlation(best)) best = s;
  }
  const double left = correlation(best - 1), peak = correlation(best),
               right = correlation(best + 1);
  const double curvature = left - 2.0 * peak + right;
  return best + (curvature < 0.0 ? 0.5 * (left - right) / curvature : 0.0);
}

// The lag of the limb ends, whose motion is fastest: mean over both wrists and ankles, frames.
double LimbLagFrames(const std::vector<Joints3D>& raw, const std::vector<Joints3D>& delayed) {
  constexpr std::array<Joint, 4> kLimbEnds = {kRightWrist, kLeftWrist, kRightAnkle, kLeftAnkle};
  double sum = 0.0;
  for (Joint j : kLimbEnds) sum += LagFrames(raw, delayed, j);
  return sum / kLimbEnds.size();
}

// One output's steadiness and its cost, against the raw per-frame estimate.
struct Steadiness {
  double local_jitter, global_jitter;  // Mean |second difference|, mm/frame².
  double local_accel, global_accel;    // Acceleration error vs the smoothed raw estimate.
  double local_distance, global_distance;  // Mean distance to the smoothed raw estimate, mm.
  double local_lag, global_lag;        // LimbLagFrames against the raw estimate.
};

Steadiness Measure(const std::vector<Joints3D>& local, const std::vector<Joints3D>& global,
                   const std::vector<Joints3D>& raw_local, const std::vector<Joints3D>& raw_global) {
  const std::vector<Joints3D> ref_local = SmoothReference(raw_local);
  const std::vector<Joints3D> ref_global = SmoothReference(raw_global);
  return {MeanSecondDifferenceMm(local),       MeanSecondDifferenceMm(global),
          AccelerationErrorMm(local, ref_local), AccelerationErrorMm(global, ref_global),
          MeanDistanceMm(local, ref_local),      MeanDistanceMm(global, ref_global),
          LimbLagFrames(raw_local, local),       LimbLagFrames(raw_global, global)};
}

void Print(const char* name, const Steadiness& s, const Steadiness& raw) {
  std::printf("%-34s %6.2f %5.2fx %6.2f %5.2fx %6.2f %5.2fx %6.2f %5.2fx %6.1f %6.1f %5.2f %5.2f\n",
              name, s.local_jitter, raw.local_jitter / s.local_jitter, s.global_jitter,
              raw.global_jitter / s.global_jitter, s.local_accel, raw.local_accel / s.local_accel,
              s.global_accel, raw.global_accel / s.global_accel, s.local_distance,
              s.global_distance, s.local_lag, s.global_lag);
}

TEST(RunJob, TracksTheSharedVideoSteadily) {
  const fs::path dir = testing::FreshTempDir("run_job_test", "video");
  RunJobOptions options;
  options.input = kVideo;
  options.model = "full";
  options.regressor.model_dir = VNECT_MODEL_DIR;
  options.outputs.json_path = (dir / "poses.jsonl").string();
  options.outputs.bvh_path = (dir / "motion.bvh").string();
  auto job = RunJob::Create(options);
  ASSERT_TRUE(job.ok()) << job.status().ToString();

  auto camera = PinholeCamera::FromVerticalFov(54.0, 960, 540);
  ASSERT_TRUE(camera.ok());
  std::vector<Joints3D> raw_local, raw_global, fitted_local, fitted_global;
  std::vector<Observation> observations;  // What the back end saw, to replay it below.
  int untracked = 0;
  PipelineSummary summary;
  Status status = (*job)->Run(
      [&](const FrameResult& r, const PipelineSummary&) {
        if (r.people.empty() || r.people[0].pose.state == TrackingState::kUntracked) {
          ++untracked;
          return;
        }
        ASSERT_EQ(r.people.size(), 1u);
        const PersonEstimate& estimate = r.people[0].estimate;
        const SkeletonPose& pose = r.people[0].pose;
        EXPECT_EQ(estimate.landmarks.size(), 33u) << "BlazePose's whole landmark set";
        // The raw per-frame estimate: the network's P^L placed at the root that best
        // re-projects it onto its own 2D keypoints.
        std::array<Eigen::Vector2d, kNumJoints> px;
        std::array<double, kNumJoints> weights;
        for (int j = 0; j < kNumJoints; ++j) {
          px[j] = estimate.keypoints_2d[j].px;
          weights[j] = estimate.keypoints_2d[j].confidence;
        }
        auto root = fitting::SolveRootPosition(*camera, estimate.joints_3d_mm, px, weights);
        ASSERT_TRUE(root.ok()) << root.status().ToString();
        Joints3D global;
        for (int j = 0; j < kNumJoints; ++j) global[j] = estimate.joints_3d_mm[j] + *root;
        raw_local.push_back(estimate.joints_3d_mm);
        raw_global.push_back(global);
        fitted_local.push_back(pose.joints_3d_mm);
        fitted_global.push_back(pose.joints_3d_global_mm);
        Observation& observation = observations.emplace_back();
        observation.frame = r.frame.index;
        observation.timestamp_us = r.frame.timestamp_us;
        observation.image_size = Eigen::Vector2i(r.frame.bgr.cols, r.frame.bgr.rows);
        observation.keypoints_2d = estimate.keypoints_2d;
        observation.joints_3d_mm = estimate.joints_3d_mm;
      },
      &summary);
  ASSERT_TRUE(status.ok()) << status.ToString();

  EXPECT_GE(summary.frames, 205);
  EXPECT_EQ(untracked, 0);
  EXPECT_EQ(summary.tracked_frames, summary.frames);
  EXPECT_EQ(summary.dropped_frames, 0);

  // The same observations through `--smoothing responsive` (SkeletonTracker's own defaults,
  // tuned on `vnect synth`), for what the default `smooth` gains and costs.
  SkeletonTrackerOptions default_options = CnnTrackerOptions(Smoothing::kResponsive);
  default_options.camera = *camera;
  default_options.person_height_mm = options.person_height_mm;
  auto tracker = SkeletonTracker::Create(default_options);
  ASSERT_TRUE(tracker.ok()) << tracker.status().ToString();
  std::vector<Joints3D> default_local, default_global;
  for (const Observation& observation : observations) {
    auto pose = (*tracker)->Process(observation);
    ASSERT_TRUE(pose.ok()) << pose.status().ToString();
    ASSERT_EQ(pose->state, TrackingState::kTracked) << observation.frame;
    default_local.push_back(pose->joints_3d_mm);
    default_global.push_back(pose->joints_3d_global_mm);
  }

  const Steadiness raw = Measure(raw_local, raw_global, raw_local, raw_global);
  const Steadiness defaults = Measure(default_local, default_global, raw_local, raw_global);
  const Steadiness fitted = Measure(fitted_local, fitted_global, raw_local, raw_global);
  std::printf("mm/frame^2 (ratio: raw / this), mm, frames   |2nd diff| local, global | accel "
              "err vs smoothed raw local, global | dist to smoothed raw local global | lag local "
              "global\n");
  Print("raw per-frame", raw, raw);
  Print("--smoothing responsive", defaults, raw);
  Print("--smoothing smooth (default)", fitted, raw);

  // Issue 4: at least 3x less jitter than the raw per-frame output, on every measure (measured
  // 3.09-3.33x with the feet locked, the default; 3.5-3.9x without; docs/run.md; the margin
  // covers decoder and model numerics).
  EXPECT_GE(raw.local_jitter, 3.0 * fitted.local_jitter);
  EXPECT_GE(raw.global_jitter, 3.0 * fitted.global_jitter);
  EXPECT_GE(raw.local_accel, 3.0 * fitted.local_accel);
  EXPECT_GE(raw.global_accel, 3.0 * fitted.global_accel);
  // Not by smoothing the motion away: the limbs trail the raw estimate by under 2 frames
  // (measured about 1.6; the defaults about 1.1) and the pose stays as close to the smoothed raw
  // estimate as the defaults' (within 5 mm; the skeleton's fixed bone lengths account for most
  // of the distance).
  EXPECT_LT(fitted.local_lag, 2.0);
  EXPECT_LT(fitted.global_lag, 2.0);
  EXPECT_LT(fitted.local_distance, defaults.local_distance + 5.0);
  EXPECT_LT(fitted.global_distance, defaults.global_distance + 5.0);
  // What `responsive` is for: clearly less lag than `smooth` (measured 0.6 against 1.6 frames).
  EXPECT_LT(defaults.local_lag, fitted.local_lag - 0.5);
  EXPECT_LT(defaults.global_lag, fitted.global_lag - 0.5);

  auto poses = ReadPoses(options.outputs.json_path);
  ASSERT_TRUE(poses.ok()) << poses.status().ToString();
  EXPECT_EQ(static_cast<int64_t>(poses->size()), summary.frames);
  EXPECT_TRUE(fs::exists(options.outputs.bvh_path));
  fs::remove_all(dir);
}

TEST(RunJob, PersonWhoLeavesIsUntrackedAndRecoveredOnReturn) {
  // The shared video's frames 0–29, then 15 empty (white) frames, then frames 30–59.
  const fs::path dir = testing::FreshTempDir("run_job_test", "leave");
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
                  states.push_back(SinglePersonPose(r).state);
                }, &summary).ok());
  ASSERT_EQ(states.size(), 75u);
  for (int i = 0; i < 30; ++i) EXPECT_NE(states[i], TrackingState::kUntracked) << i;
  for (int i = 30; i < 45; ++i) EXPECT_EQ(states[i], TrackingState::kUntracked) << i;
  // The detector finds her again on the first frame she is back.
  for (int i = 45; i < 75; ++i) EXPECT_NE(states[i], TrackingState::kUntracked) << i;
  // "detected" where BlazePose's full-image detector (re)found her: the first frame, and the
  // first frame back; every other frame with her is followed from the last one's landmarks.
  EXPECT_EQ(states[0], TrackingState::kDetected);
  EXPECT_EQ(states[45], TrackingState::kDetected);
  EXPECT_EQ(std::count(states.begin(), states.end(), TrackingState::kDetected), 2);
  EXPECT_EQ(summary.losses, 1);
  EXPECT_EQ(summary.tracked_frames, 60);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vnect
