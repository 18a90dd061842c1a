#include "vnect/pipeline/run_outputs.h"

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "vnect/core/testing/temp_dir.h"
#include "vnect/io/pose_jsonl.h"
#include "vnect/video/frame_source.h"

namespace vnect {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return testing::FreshTempDir("outputs_test", name); }

const cv::Matx33d kCamera(500, 0, 80, 0, 500, 60, 0, 0, 1);

FrameResult ResultAt(int64_t index, bool tracked) {
  FrameResult result;
  result.frame.index = index;
  result.frame.timestamp_us = index * 40000;
  result.frame.bgr = cv::Mat(120, 160, CV_8UC3, cv::Scalar(255, 255, 255));
  result.pose.frame = index;
  result.pose.timestamp_us = index * 40000;
  result.pose.state = tracked ? TrackingState::kTracked : TrackingState::kUntracked;
  if (tracked) {
    for (int j = 0; j < kNumJoints; ++j) {
      result.pose.joints_3d_mm[j] = Eigen::Vector3d(10.0 * j, 50.0 * j - 500, 0);
      result.pose.joints_3d_global_mm[j] = result.pose.joints_3d_mm[j] + Eigen::Vector3d(0, 0, 4000);
    }
    result.pose.root_mm = Eigen::Vector3d(0, 0, 4000);
    result.pose.joint_rotations.fill(Eigen::Quaterniond::Identity());
    result.pose.keypoints_2d = Keypoints2D{};
  }
  return result;
}

TEST(RunOutputs, WritesEveryFrameToEachOutputOnFinish) {
  fs::path dir = TempDir("all");
  RunOutputsOptions options;
  options.json_path = (dir / "poses.jsonl").string();
  options.overlay_path = (dir / "overlay.mp4").string();
  auto outputs = RunOutputs::Open(options, 25.0, cv::Size(160, 120), kCamera);
  ASSERT_TRUE(outputs.ok()) << outputs.status().ToString();
  for (int i = 0; i < 6; ++i) ASSERT_TRUE((*outputs)->Write(ResultAt(i, i != 3)).ok());
  EXPECT_FALSE(fs::exists(options.json_path));
  EXPECT_FALSE(fs::exists(options.overlay_path));
  ASSERT_TRUE((*outputs)->Finish().ok());

  auto poses = ReadPoses(options.json_path);
  ASSERT_TRUE(poses.ok()) << poses.status().ToString();
  ASSERT_EQ(poses->size(), 6u);
  EXPECT_EQ((*poses)[3].state, TrackingState::kUntracked);
  EXPECT_EQ((*poses)[4].state, TrackingState::kTracked);
  EXPECT_NEAR((*poses)[4].joints_3d_global_mm[20].z(), 4000.0, 1e-6);

  auto video = OpenFrameSource(options.overlay_path, {});
  ASSERT_TRUE(video.ok()) << video.status().ToString();
  EXPECT_EQ((*video)->frame_size(), cv::Size(160, 120));
}

TEST(RunOutputs, UnwritablePathFailsAtOpenAndLeavesNothing) {
  RunOutputsOptions options;
  options.json_path = "/no/such/folder/poses.jsonl";
  auto outputs = RunOutputs::Open(options, 25.0, cv::Size(160, 120), kCamera);
  ASSERT_FALSE(outputs.ok());
  EXPECT_NE(outputs.status().message().find("/no/such/folder"), std::string::npos);

  fs::path dir = TempDir("folder");
  options.json_path = dir.string();
  EXPECT_FALSE(RunOutputs::Open(options, 25.0, cv::Size(160, 120), kCamera).ok());

  options.json_path = (dir / "poses.jsonl").string();
  options.overlay_path = "/no/such/folder/out.mp4";
  EXPECT_FALSE(RunOutputs::Open(options, 25.0, cv::Size(160, 120), kCamera).ok());
  EXPECT_TRUE(fs::is_empty(dir)) << "the JSON temporary of the failed open is gone";
}

TEST(RunOutputs, AbandonedRunLeavesNoFiles) {
  fs::path dir = TempDir("abandoned");
  RunOutputsOptions options;
  options.json_path = (dir / "poses.jsonl").string();
  options.overlay_path = (dir / "overlay.mp4").string();
  {
    auto outputs = RunOutputs::Open(options, 25.0, cv::Size(160, 120), kCamera);
    ASSERT_TRUE(outputs.ok());
    ASSERT_TRUE((*outputs)->Write(ResultAt(0, true)).ok());
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(RunOutputs, DisplayWithoutAGraphicalSessionFailsClearly) {
  const char* display = std::getenv("DISPLAY");
  std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  std::string saved_wayland = wayland ? wayland : "";
  unsetenv("WAYLAND_DISPLAY");
  RunOutputsOptions options;
  options.display = true;
  auto outputs = RunOutputs::Open(options, 25.0, cv::Size(160, 120), kCamera);
  ASSERT_FALSE(outputs.ok());
  EXPECT_EQ(outputs.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(outputs.status().message().find("DISPLAY"), std::string::npos);
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
  if (!saved_wayland.empty()) setenv("WAYLAND_DISPLAY", saved_wayland.c_str(), 1);
}

}  // namespace
}  // namespace vnect
