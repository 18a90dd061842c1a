#include "vnect/video/overlay.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace vnect {
namespace {

// A standing person 3 m in front of the camera, 1.7 m tall (roughly), root at the image centre.
SkeletonPose StandingPose(const cv::Matx33d& k) {
  SkeletonPose pose;
  pose.frame = 7;
  pose.state = TrackingState::kTracked;
  pose.root_mm = Eigen::Vector3d(0, 0, 3000);
  Keypoints2D keypoints{};
  for (int j = 0; j < kNumJoints; ++j) {
    // Joints spread vertically between head (−800 mm) and toes (+900 mm), left/right by side.
    double y = -800.0 + 1700.0 * j / (kNumJoints - 1);
    double x = (j % 2 == 0 ? 150.0 : -150.0);
    pose.joints_3d_mm[j] = Eigen::Vector3d(x, y, 0);
    pose.joints_3d_global_mm[j] = pose.joints_3d_mm[j] + pose.root_mm;
    const Eigen::Vector3d& p = pose.joints_3d_global_mm[j];
    keypoints[j].px = Eigen::Vector2d(k(0, 0) * p.x() / p.z() + k(0, 2),
                                      k(1, 1) * p.y() / p.z() + k(1, 2));
    keypoints[j].confidence = 0.9;
  }
  pose.keypoints_2d = keypoints;
  pose.box = BoundingBox{200, 100, 440, 380};
  return pose;
}

int ChangedPixels(const cv::Mat& a, const cv::Mat& b, cv::Rect region) {
  cv::Mat diff;
  cv::absdiff(a(region), b(region), diff);
  cv::Mat grey;
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(grey > 30);
}

TEST(DrawOverlay, DrawsTheSkeletonWhereTheKeypointsAre) {
  const cv::Matx33d k(500, 0, 320, 0, 500, 240, 0, 0, 1);
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  SkeletonPose pose = StandingPose(k);
  const PinholeCamera camera(k(0, 0), k(1, 1), k(0, 2), k(1, 2), 640, 480);
  cv::Mat drawn = DrawOverlay(frame, pose, &camera, {});
  ASSERT_EQ(drawn.size(), frame.size());
  EXPECT_EQ(cv::norm(frame, cv::Mat(480, 640, CV_8UC3, cv::Scalar(255, 255, 255)), cv::NORM_INF), 0)
      << "the input frame is not modified";
  // Every confident keypoint gets a dot: the pixel under it changed.
  for (const Keypoint2D& kp : *pose.keypoints_2d) {
    cv::Vec3b pixel = drawn.at<cv::Vec3b>(static_cast<int>(kp.px.y()), static_cast<int>(kp.px.x()));
    EXPECT_NE(pixel, cv::Vec3b(255, 255, 255));
  }
  // Far from the person (bottom-left corner) nothing is drawn.
  EXPECT_EQ(ChangedPixels(frame, drawn, cv::Rect(0, 400, 100, 80)), 0);
  // The 3D view darkens the top-right corner and draws in it.
  cv::Rect inset(640 - 168, 0, 168, 168);
  EXPECT_GT(ChangedPixels(frame, drawn, inset), inset.area() / 2);
}

TEST(DrawOverlay, UntrackedFrameGetsOnlyTheStatusLine) {
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  SkeletonPose pose = StandingPose(cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1));
  pose.state = TrackingState::kUntracked;
  cv::Mat drawn = DrawOverlay(frame, pose, nullptr, {});
  EXPECT_GT(ChangedPixels(frame, drawn, cv::Rect(0, 0, 300, 40)), 0) << "status line";
  EXPECT_EQ(ChangedPixels(frame, drawn, cv::Rect(0, 60, 640, 420)), 0) << "no skeleton";
}

// A camera with strong barrel distortion: the network's keypoints are where the lens put the
// joints, and the drawn fitted skeleton must lie on them, not where a bare pinhole would put them.
TEST(DrawOverlay, ProjectsTheFittedSkeletonThroughTheLensDistortion) {
  PinholeCamera camera(500, 500, 320, 240, 640, 480);
  ASSERT_TRUE(camera.SetDistortion({-0.8, 0.0, 0.0, 0.0}).ok());
  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  pose.root_mm = Eigen::Vector3d(0, 0, 2500);
  Keypoints2D keypoints{};
  int far_from_pinhole = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    const double y = -800.0 + 1700.0 * j / (kNumJoints - 1);
    const double x = (j % 2 == 0 ? 700.0 : -700.0);
    pose.joints_3d_global_mm[j] = pose.root_mm + Eigen::Vector3d(x, y, 0);
    keypoints[j].px = camera.ProjectDistorted(pose.joints_3d_global_mm[j]);
    keypoints[j].confidence = 0.0;  // Not drawn: only the fitted skeleton is.
    far_from_pinhole +=
        (keypoints[j].px - camera.Project<double>(pose.joints_3d_global_mm[j])).norm() > 8.0;
  }
  pose.joints_3d_mm = pose.joints_3d_global_mm;
  pose.keypoints_2d = keypoints;
  // The test means something only where the lens moves points well beyond a drawn dot's radius
  // (4 px here).
  ASSERT_GE(far_from_pinhole, 18);

  const cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  OverlayOptions options;
  options.inset_fraction = 0.0;
  const cv::Mat drawn = DrawOverlay(frame, pose, &camera, options);
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Vector2d& px = keypoints[j].px;
    // The pixel whose centre is nearest to the keypoint (centres at +0.5).
    const cv::Vec3b pixel = drawn.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()));
    EXPECT_NE(pixel, cv::Vec3b(255, 255, 255)) << kJointName[j] << " at " << px.transpose();
  }
}

TEST(OverlayOptions, Validates) {
  OverlayOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.inset_fraction = 1.5;
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace vnect
