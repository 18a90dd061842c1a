#include "vnect/video/overlay.h"

#include <cstdio>
#include <functional>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vnect/geometry/floor_frame.h"
#include "vnect/skeleton/hand_topology.h"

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

// Pixels of `image` within `radius` of `px` whose colour is within 60 (sum over channels) of
// `colour`, as anti-aliased thin lines on black come out.
int PixelsOfColourNear(const cv::Mat& image, const Eigen::Vector2d& px, int radius,
                       const cv::Scalar& colour) {
  int count = 0;
  for (int v = static_cast<int>(px.y()) - radius; v <= static_cast<int>(px.y()) + radius; ++v) {
    for (int u = static_cast<int>(px.x()) - radius; u <= static_cast<int>(px.x()) + radius; ++u) {
      if (u < 0 || v < 0 || u >= image.cols || v >= image.rows) continue;
      const cv::Vec3b p = image.at<cv::Vec3b>(v, u);
      const double distance = std::abs(p[0] - colour[0]) + std::abs(p[1] - colour[1]) +
                              std::abs(p[2] - colour[2]);
      if (distance < 60.0) ++count;
    }
  }
  return count;
}

// A camera 1.5 m above the floor pitched 15° down, the person 3 m away with the floor known: the
// grid lies where the floor projects (on grid lines, not between them), nothing above the
// horizon, and a planted toe gets its ring.
TEST(DrawOverlay, DrawsTheFloorGridWhereTheFloorProjectsAndRingsPlantedFeet) {
  const cv::Matx33d k(500, 0, 320, 0, 500, 240, 0, 0, 1);
  const PinholeCamera camera(500, 500, 320, 240, 640, 480);
  const cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  SkeletonPose pose = StandingPose(k);
  pose.keypoints_2d.reset();
  OverlayOptions options;
  options.inset_fraction = 0.0;
  const cv::Mat without_floor = DrawOverlay(frame, pose, &camera, options);

  const GroundPlane toe_plane = *ToePlaneFromCameraPose(1500.0, 15.0);
  pose.world_from_camera = FloorFromCamera(toe_plane, pose.joints_3d_global_mm[kPelvis]);
  FootContacts contacts{};
  contacts[1] = true;  // r_toe.
  pose.contacts = contacts;
  const cv::Mat drawn = DrawOverlay(frame, pose, &camera, options);
  const Eigen::Isometry3d camera_from_world = pose.world_from_camera->inverse();
  auto image_of = [&](double x, double z) {
    return camera.ProjectDistorted(camera_from_world * Eigen::Vector3d(x, -kToeJointHeightMm, z));
  };
  // The origin is under the pelvis; lines run through multiples of 500 mm, out to 3 m. Points on
  // lines, away from the person's drawing: on them the grid colour, half-way between lines none.
  for (const Eigen::Vector2d& on_line : {image_of(1000, 250), image_of(-1500, -750),
                                         image_of(750, -1000), image_of(-2000, 0)}) {
    ASSERT_TRUE(cv::Rect(0, 0, 640, 480).contains(cv::Point(on_line.x(), on_line.y())));
    EXPECT_GT(PixelsOfColourNear(drawn, on_line, 1, kFloorGridColour), 0) << on_line.transpose();
    EXPECT_EQ(PixelsOfColourNear(without_floor, on_line, 1, kFloorGridColour), 0);
  }
  for (const Eigen::Vector2d& between : {image_of(1250, 250), image_of(-1750, -750)}) {
    EXPECT_EQ(PixelsOfColourNear(drawn, between, 2, kFloorGridColour), 0) << between.transpose();
  }
  // The horizon is f·tan(15°) = 134 px above the centre, at row 106: nothing of the grid above.
  EXPECT_EQ(PixelsOfColourNear(drawn(cv::Rect(0, 0, 640, 100)), Eigen::Vector2d(320, 50), 320,
                               kFloorGridColour), 0);
  EXPECT_GT(PixelsOfColourNear(drawn(cv::Rect(0, 110, 640, 370)), Eigen::Vector2d(320, 185), 320,
                               kFloorGridColour), 1000);
  // The planted right toe has a ring around it (radius 4·thickness + 2 = 6 px); the left does not.
  const Eigen::Vector2d r_toe = camera.ProjectDistorted(pose.joints_3d_global_mm[kRightToe]);
  const Eigen::Vector2d l_toe = camera.ProjectDistorted(pose.joints_3d_global_mm[kLeftToe]);
  EXPECT_GT(PixelsOfColourNear(drawn, r_toe, 8, kPlantedFootColour), 10);
  EXPECT_EQ(PixelsOfColourNear(drawn, l_toe, 8, kPlantedFootColour), 0);
  EXPECT_EQ(PixelsOfColourNear(without_floor, r_toe, 8, kPlantedFootColour), 0);
}

// A tracked pose whose body joints all sit at `root`, but for the wrists, each hand's 20 joints at
// `offset(i)` from its wrist, with x mirrored for the right hand (towards the image's left).
SkeletonPose PoseWithHands(const Eigen::Vector3d& root, const Eigen::Vector3d& left_wrist,
                           const std::function<Eigen::Vector3d(int)>& offset) {
  SkeletonPose pose;
  pose.state = TrackingState::kTracked;
  pose.root_mm = root;
  pose.joints_3d_global_mm.fill(root);
  pose.joints_3d_global_mm[kLeftWrist] = left_wrist;
  pose.joints_3d_global_mm[kRightWrist] = Eigen::Vector3d(-left_wrist.x(), left_wrist.y(), left_wrist.z());
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const double out = side == HandSide::kRight ? -1.0 : 1.0;
    const Eigen::Vector3d& wrist =
        pose.joints_3d_global_mm[side == HandSide::kRight ? kRightWrist : kLeftWrist];
    for (int i = 0; i < kNumHandJoints; ++i) {
      const Eigen::Vector3d d = offset(i);
      pose.extra_joints_3d_global_mm.push_back(wrist + Eigen::Vector3d(out * d.x(), d.y(), d.z()));
    }
  }
  return pose;
}

// Fitted fingers: each hand's bones in its side's colour when seen, grey when not (relaxed).
TEST(DrawOverlay, DrawsTheFittedFingersInTheirSidesColourOrGreyWhenNotSeen) {
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 640, 480).value();
  // Each hand's 20 joints straight out from the wrist, 20 mm apart, one finger above the other.
  SkeletonPose pose = PoseWithHands(Eigen::Vector3d(0, 0, 1000), Eigen::Vector3d(200, 0, 1000), [](int i) {
    return Eigen::Vector3d(30.0 + 20.0 * (i % 4), 15.0 * (i / 4 - 2), 0.0);
  });
  pose.hands_tracked = HandsTracked{.left = false, .right = true};
  OverlayOptions options;
  options.inset_fraction = 0.0;
  const cv::Mat black(480, 640, CV_8UC3, cv::Scalar::all(0));
  const cv::Mat drawn = DrawOverlay(black, pose, &camera, options);
  // The middle of each hand's index finger (joints 4 → 5).
  const auto pixel_between = [&](HandSide side, int a, int b) {
    const Eigen::Vector3d mid = 0.5 * (pose.extra_joints_3d_global_mm[HandJointId(side, a) - kNumJoints] +
                                       pose.extra_joints_3d_global_mm[HandJointId(side, b) - kNumJoints]);
    const Eigen::Vector2d px = camera.Project<double>(mid);
    // The brightest pixel around it (the 1 px line is anti-aliased across two rows).
    cv::Vec3b brightest(0, 0, 0);
    for (int dy = -3; dy <= 3; ++dy) {
      for (int dx = -3; dx <= 3; ++dx) {
        const cv::Vec3b p = drawn.at<cv::Vec3b>(static_cast<int>(px.y()) + dy, static_cast<int>(px.x()) + dx);
        if (p[0] + p[1] + p[2] > brightest[0] + brightest[1] + brightest[2]) brightest = p;
      }
    }
    return brightest;
  };
  const cv::Vec3b right = pixel_between(HandSide::kRight, 4, 5);
  EXPECT_GT(right[2], 150);  // Red (BGR): the right side's colour.
  EXPECT_LT(right[0], 100);
  const cv::Vec3b left = pixel_between(HandSide::kLeft, 4, 5);
  // Grey (dimmed by the 1 px line's anti-aliasing): the left hand is not seen.
  EXPECT_GT(left[0], 80);
  EXPECT_NEAR(left[0], left[1], 10);
  EXPECT_NEAR(left[1], left[2], 10);
}

// A hand not seen whose relaxed pose reaches within 100 mm of the lens (the wrist of an arm out of
// view, left there by the body's fit on a webcam close-up) is not drawn: it would sprawl across
// the frame. A seen hand there still is.
TEST(DrawOverlay, LeavesOutAnUnseenHandAtTheLens) {
  const PinholeCamera camera = PinholeCamera::FromVerticalFov(54.0, 640, 480).value();
  // Each hand's joints from its wrist towards the lens, down to 70 mm from it.
  SkeletonPose pose = PoseWithHands(Eigen::Vector3d(0, 0, 400), Eigen::Vector3d(40, 0, 150), [](int i) {
    return Eigen::Vector3d(5.0 * (i / 4), 3.0 * (i % 4), -20.0 * (1 + i % 4));
  });
  OverlayOptions options;
  options.inset_fraction = 0.0;
  const cv::Mat black(480, 640, CV_8UC3, cv::Scalar::all(0));
  const auto hand_pixels = [&](bool seen) {
    pose.hands_tracked = HandsTracked{.left = seen, .right = seen};
    const cv::Mat drawn = DrawOverlay(black, pose, &camera, options);
    const cv::Mat body_only = [&] {
      SkeletonPose without = pose;
      without.hands_tracked.reset();
      return DrawOverlay(black, without, &camera, options);
    }();
    cv::Mat difference;
    cv::absdiff(drawn, body_only, difference);
    cv::cvtColor(difference, difference, cv::COLOR_BGR2GRAY);
    return cv::countNonZero(difference);
  };
  EXPECT_GT(hand_pixels(/*seen=*/true), 100);
  EXPECT_EQ(hand_pixels(/*seen=*/false), 0);
}

TEST(OverlayOptions, Validates) {
  EXPECT_FALSE((OverlayOptions{.floor_grid_spacing_mm = 0.0}).Validate().ok());
  EXPECT_FALSE((OverlayOptions{.floor_grid_extent_mm = -1.0}).Validate().ok());
  OverlayOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.inset_fraction = 1.5;
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace vnect
