#include "vnect/video/overlay.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vnect/core/joints.h"
#include "vnect/geometry/floor_frame.h"
#include "vnect/skeleton/hand_topology.h"

namespace vnect {
namespace {

enum class Side { kCentre, kRight, kLeft };

Side JointSide(int joint) {
  switch (joint) {
    case kRightShoulder: case kRightElbow: case kRightWrist: case kRightHand:
    case kRightHip: case kRightKnee: case kRightAnkle: case kRightToe:
      return Side::kRight;
    case kLeftShoulder: case kLeftElbow: case kLeftWrist: case kLeftHand:
    case kLeftHip: case kLeftKnee: case kLeftAnkle: case kLeftToe:
      return Side::kLeft;
    default:
      return Side::kCentre;
  }
}

cv::Scalar SideColour(Side side, double brightness) {
  switch (side) {
    case Side::kRight: return cv::Scalar(40, 40, 230) * brightness;
    case Side::kLeft: return cv::Scalar(230, 120, 30) * brightness;
    case Side::kCentre: return cv::Scalar(40, 200, 40) * brightness;
  }
  return {};
}

// Fixed-point drawing coordinates (4 fractional bits) so sub-pixel positions are kept. The
// project's pixel centres are at +0.5 (core/observation.h), OpenCV's drawing puts them at integers.
constexpr int kShift = 4;
cv::Point ToFixed(double u, double v) {
  return {static_cast<int>(std::lround((u - 0.5) * (1 << kShift))),
          static_cast<int>(std::lround((v - 0.5) * (1 << kShift)))};
}

// How a skeleton is coloured: by side (one person), or all in one person's colour (several).
struct BoneColours {
  std::optional<cv::Scalar> person;  // Unset: by side.
  cv::Scalar Of(int joint, double brightness) const {
    return person ? *person * brightness : SideColour(JointSide(joint), brightness);
  }
};

// Draws bones between joints whose points are `valid`; `point` maps a joint to image pixels.
template <typename PointFn, typename ValidFn>
void DrawSkeleton(cv::Mat& image, PointFn point, ValidFn valid, int thickness, double brightness,
                  const BoneColours& colours) {
  for (int j = 0; j < kNumJoints; ++j) {
    int parent = kJointParent[j];
    if (parent < 0 || !valid(j) || !valid(parent)) continue;
    cv::Point2d a = point(j), b = point(parent);
    cv::line(image, ToFixed(a.x, a.y), ToFixed(b.x, b.y), colours.Of(j, brightness), thickness,
             cv::LINE_AA, kShift);
  }
  for (int j = 0; j < kNumJoints; ++j) {
    if (!valid(j)) continue;
    cv::Point2d a = point(j);
    cv::circle(image, ToFixed(a.x, a.y), (thickness + 1) << kShift, colours.Of(j, brightness),
               cv::FILLED, cv::LINE_AA, kShift);
  }
}

// The 3D view's square in the top-right corner, darkened; empty when too small to draw in.
cv::Rect InsetBox(cv::Mat& image, const OverlayOptions& options) {
  int side = static_cast<int>(std::lround(options.inset_fraction * image.rows));
  side = std::min({side, image.cols, image.rows});
  if (side < 16) return {};
  cv::Rect box(image.cols - side, 0, side, side);
  cv::Mat roi = image(box);
  roi.convertTo(roi, -1, 0.25);  // Darken the corner so the view reads on any background.
  cv::rectangle(image, box, cv::Scalar(200, 200, 200), 1);
  return box;
}

void DrawInset(cv::Mat& image, const cv::Rect& box, const SkeletonPose& pose,
               const OverlayOptions& options, const BoneColours& colours) {
  const int side = box.width;

  // Orthographic view of the root-relative skeleton, turned about the camera's vertical (y) axis.
  const double azimuth = options.inset_azimuth_deg * M_PI / 180.0;
  const double c = std::cos(azimuth), s = std::sin(azimuth);
  const double px_per_mm = side / options.inset_extent_mm;
  auto point = [&](int j) {
    const Eigen::Vector3d& p = pose.joints_3d_mm[j];
    double x = c * p.x() - s * p.z();
    return cv::Point2d(box.x + side * 0.5 + x * px_per_mm, box.y + side * 0.5 + p.y() * px_per_mm);
  };
  // The floor: a line under the lower ankle.
  double floor_y_mm = std::max(pose.joints_3d_mm[kLeftAnkle].y(), pose.joints_3d_mm[kRightAnkle].y());
  int floor_v = static_cast<int>(box.y + side * 0.5 + floor_y_mm * px_per_mm);
  if (floor_v > box.y && floor_v < box.y + side) {
    cv::line(image, {box.x + 4, floor_v}, {box.x + side - 4, floor_v}, cv::Scalar(120, 120, 120), 1);
  }
  DrawSkeleton(image, point, [](int) { return true; }, std::max(1, side / 120), 1.0, colours);
}

// Points nearer the camera than this are not drawn: their projection runs off to infinity.
constexpr double kMinGridDepthMm = 100.0;

// The floor grid in the floor frame (y = −kToeJointHeightMm: the real floor), lines parallel to X
// and Z through multiples of the spacing, around the floor point under the pelvis; each line is cut
// into short pieces so that the lens distortion bends it as it bends the floor in the image, and a
// piece is drawn only when both ends are in front of the camera and their pinhole projection near
// the image (a distortion polynomial far outside the field of view folds back into it).
void DrawFloorGrid(cv::Mat& image, const SkeletonPose& pose, const PinholeCamera& camera,
                   const OverlayOptions& options) {
  const Eigen::Isometry3d camera_from_world = pose.world_from_camera->inverse();
  const Eigen::Vector3d pelvis = *pose.world_from_camera * pose.joints_3d_global_mm[kPelvis];
  const double spacing = options.floor_grid_spacing_mm;
  const int lines = static_cast<int>(std::floor(options.floor_grid_extent_mm / spacing));
  const double centre_x = spacing * std::round(pelvis.x() / spacing);
  const double centre_z = spacing * std::round(pelvis.z() / spacing);
  constexpr int kPiecesPerSpacing = 5;
  const double piece = spacing / kPiecesPerSpacing;
  const cv::Rect2d near_image(-camera.width(), -camera.height(), 3.0 * camera.width(),
                              3.0 * camera.height());
  auto in_view = [&](const Eigen::Vector3d& p) {
    if (p.z() < kMinGridDepthMm) return false;
    const Eigen::Vector2d px = camera.Project(p);
    return near_image.contains(cv::Point2d(px.x(), px.y()));
  };
  for (int along_x = 0; along_x < 2; ++along_x) {
    for (int line = -lines; line <= lines; ++line) {
      for (int k = -lines * kPiecesPerSpacing; k < lines * kPiecesPerSpacing; ++k) {
        const double across = line * spacing, from = k * piece, to = (k + 1) * piece;
        auto world = [&](double along) {
          return along_x ? Eigen::Vector3d(centre_x + along, -kToeJointHeightMm, centre_z + across)
                         : Eigen::Vector3d(centre_x + across, -kToeJointHeightMm, centre_z + along);
        };
        const Eigen::Vector3d a = camera_from_world * world(from);
        const Eigen::Vector3d b = camera_from_world * world(to);
        if (!in_view(a) || !in_view(b)) continue;
        const Eigen::Vector2d pa = camera.ProjectDistorted(a), pb = camera.ProjectDistorted(b);
        cv::line(image, ToFixed(pa.x(), pa.y()), ToFixed(pb.x(), pb.y()), kFloorGridColour, 1,
                 cv::LINE_AA, kShift);
      }
    }
  }
}

// A ring on each foot point the grounding holds as planted.
void DrawPlantedFeet(cv::Mat& image, const SkeletonPose& pose, const PinholeCamera& camera,
                     int thickness) {
  for (int i = 0; i < kNumFootPoints; ++i) {
    if (!(*pose.contacts)[i]) continue;
    const Eigen::Vector3d& p = pose.joints_3d_global_mm[kFootJoints[i]];
    if (p.z() < kMinGridDepthMm) continue;
    const Eigen::Vector2d px = camera.ProjectDistorted(p);
    cv::circle(image, ToFixed(px.x(), px.y()), (4 * thickness + 2) << kShift, kPlantedFootColour,
               thickness + 1, cv::LINE_AA, kShift);
  }
}

// A hand that is not seen is drawn only where all of it is at least this far in front of the
// camera: the fit's near plane (fitting/near_plane_cost.h), which holds the fitted fingers but not
// the relaxed hand of an arm out of view, whose wrist the body's fit may leave at the lens on a
// webcam close-up; there a millimetre is tens of pixels and the hand sprawls across the frame.
constexpr double kNearestUnseenHandMm = 100.0;

// The fitted fingers (SkeletonPose::extra_*, ids of skeleton/hand_topology.h) projected: each
// finger's chain, and the palm as MediaPipe draws it (the wrist to the thumb's base, to the index
// and little finger's knuckles, and the knuckles joined). A hand that is not seen (relaxed) grey.
void DrawFittedHands(cv::Mat& image, const SkeletonPose& pose, const PinholeCamera& camera,
                     int thickness) {
  if (!pose.hands_tracked.has_value() ||
      pose.extra_joints_3d_global_mm.size() != static_cast<size_t>(2 * kNumHandJoints)) {
    return;
  }
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const bool right = side == HandSide::kRight;
    const bool seen = right ? pose.hands_tracked->right : pose.hands_tracked->left;
    const cv::Scalar colour = seen ? SideColour(right ? Side::kRight : Side::kLeft, 1.0)
                                   : cv::Scalar(150, 150, 150);
    const Eigen::Vector3d& wrist = pose.joints_3d_global_mm[right ? kRightWrist : kLeftWrist];
    const auto joint = [&](int i) -> const Eigen::Vector3d& {
      return i < 0 ? wrist : pose.extra_joints_3d_global_mm[HandJointId(side, i) - kNumJoints];
    };
    if (!seen) {
      bool near_lens = false;
      for (int i = 0; i < kNumHandJoints; ++i) near_lens |= joint(i).z() < kNearestUnseenHandMm;
      if (near_lens) continue;
    }
    const auto bone = [&](int a, int b) {
      const Eigen::Vector3d &pa = joint(a), &pb = joint(b);
      if (pa.z() <= 1.0 || pb.z() <= 1.0) return;
      const Eigen::Vector2d u = camera.ProjectDistorted(pa), v = camera.ProjectDistorted(pb);
      cv::line(image, ToFixed(u.x(), u.y()), ToFixed(v.x(), v.y()), colour, thickness, cv::LINE_AA,
               kShift);
    };
    for (int i = 0; i < kNumHandJoints; ++i) {
      if (kHandJointParent[i] >= 0) bone(kHandJointParent[i], i);
    }
    for (int first : {0, 4, 16}) bone(-1, first);  // Wrist to thumb CMC, index and pinky MCP.
    for (int mcp : {4, 8, 12}) bone(mcp, mcp + 4);  // Across the knuckles.
  }
}

}  // namespace

Status OverlayOptions::Validate() const {
  if (!(inset_fraction >= 0.0 && inset_fraction <= 1.0)) {
    return InvalidArgumentError("inset_fraction must be in [0, 1]");
  }
  if (!(inset_extent_mm > 0.0)) return InvalidArgumentError("inset_extent_mm must be positive");
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0)) {
    return InvalidArgumentError("min_confidence must be in [0, 1]");
  }
  if (!(floor_grid_spacing_mm > 0.0)) {
    return InvalidArgumentError("floor_grid_spacing_mm must be positive");
  }
  if (!(floor_grid_extent_mm >= 0.0 && floor_grid_extent_mm <= 100.0 * floor_grid_spacing_mm)) {
    return InvalidArgumentError("floor_grid_extent_mm must be in [0, 100 spacings]");
  }
  return OkStatus();
}

namespace {

// One person's drawing on the frame: the floor grid, the fitted skeleton's projection, the
// planted feet, the CNN's keypoints and the region. Returns whether they are tracked.
bool DrawPerson(cv::Mat& image, const SkeletonPose& pose, const PinholeCamera* camera,
                const OverlayOptions& options, const BoneColours& colours, int thickness) {
  const bool tracked = pose.state != TrackingState::kUntracked;
  if (tracked && camera != nullptr && pose.world_from_camera.has_value()) {
    DrawFloorGrid(image, pose, *camera, options);
  }
  if (tracked && camera != nullptr) {
    // The fitted skeleton P^G projected through the camera, dim and thick, under the CNN's. The
    // keypoints are where the lens put the joints, so the projection goes through its distortion.
    auto project = [&](int j) {
      const Eigen::Vector2d px = camera->ProjectDistorted(pose.joints_3d_global_mm[j]);
      return cv::Point2d(px.x(), px.y());
    };
    auto in_front = [&](int j) { return pose.joints_3d_global_mm[j].z() > 1.0; };
    DrawSkeleton(image, project, in_front, thickness * 2 + 1, 0.55, colours);
  }
  if (tracked && camera != nullptr) DrawFittedHands(image, pose, *camera, std::max(1, thickness / 2));
  if (tracked && camera != nullptr && pose.contacts.has_value()) {
    DrawPlantedFeet(image, pose, *camera, thickness);
  }
  if (tracked && pose.keypoints_2d) {
    const Keypoints2D& keypoints = *pose.keypoints_2d;
    auto point = [&](int j) { return cv::Point2d(keypoints[j].px.x(), keypoints[j].px.y()); };
    auto confident = [&](int j) { return keypoints[j].confidence >= options.min_confidence; };
    DrawSkeleton(image, point, confident, thickness, 1.0, colours);
  }
  if (tracked && pose.box) {
    const BoundingBox& b = *pose.box;
    cv::rectangle(image, ToFixed(b.x_min, b.y_min), ToFixed(b.x_max, b.y_max),
                  colours.person.value_or(cv::Scalar(0, 220, 220)), 1, cv::LINE_AA, kShift);
  }
  return tracked;
}

double FontScale(const cv::Mat& image) { return std::max(0.4, image.rows / 1000.0); }

// Text with a dark outline, readable on any background.
void PutOutlinedText(cv::Mat& image, const std::string& text, cv::Point origin,
                     const cv::Scalar& colour, int thickness) {
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, FontScale(image), cv::Scalar(0, 0, 0),
              thickness + 2, cv::LINE_AA);
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, FontScale(image), colour, thickness,
              cv::LINE_AA);
}

// The status line in the top-left corner.
void DrawStatusLine(cv::Mat& image, const std::string& label, bool tracked, int thickness) {
  cv::Point origin(8, static_cast<int>(8 + 22 * FontScale(image)));
  PutOutlinedText(image, label, origin,
                  tracked ? cv::Scalar(255, 255, 255) : cv::Scalar(80, 80, 255), thickness);
}

int Thickness(const cv::Mat& image) { return std::max(1, image.rows / 270); }

}  // namespace

cv::Scalar PersonColour(int id) {
  // Well apart in hue and bright on video (BGR); more ids than colours repeat them.
  static const cv::Scalar kColours[] = {
      {255, 160, 40}, {40, 200, 255}, {230, 80, 230}, {80, 230, 80},
      {60, 60, 255},  {255, 255, 90}, {150, 110, 255}, {40, 140, 255},
  };
  constexpr int kCount = sizeof(kColours) / sizeof(kColours[0]);
  return kColours[((id % kCount) + kCount) % kCount];
}

cv::Mat DrawOverlay(const cv::Mat& bgr, const SkeletonPose& pose, const PinholeCamera* camera,
                    const OverlayOptions& options) {
  cv::Mat image = bgr.clone();
  const int thickness = Thickness(image);
  const bool tracked = DrawPerson(image, pose, camera, options, BoneColours{}, thickness);
  if (tracked && options.inset_fraction > 0) {
    const cv::Rect box = InsetBox(image, options);
    if (!box.empty()) DrawInset(image, box, pose, options, BoneColours{});
  }
  const char* state = pose.state == TrackingState::kUntracked ? "untracked"
                      : pose.state == TrackingState::kDetected ? "detected"
                                                               : "tracked";
  DrawStatusLine(image, "frame " + std::to_string(pose.frame) + "  " + state, tracked, thickness);
  return image;
}

cv::Mat DrawPeopleOverlay(const cv::Mat& bgr, int64_t frame,
                          const std::vector<OverlayPerson>& people, const PinholeCamera* camera,
                          const OverlayOptions& options) {
  cv::Mat image = bgr.clone();
  const int thickness = Thickness(image);
  std::vector<const OverlayPerson*> tracked;
  for (const OverlayPerson& person : people) {
    const BoneColours colours{PersonColour(person.id)};
    if (!DrawPerson(image, *person.pose, camera, options, colours, thickness)) continue;
    tracked.push_back(&person);
    if (person.pose->box) {
      const BoundingBox& b = *person.pose->box;
      const cv::Point origin(static_cast<int>(std::max(0.0, b.x_min) + 4),
                             static_cast<int>(std::max(0.0, b.y_min) + 26 * FontScale(image)));
      PutOutlinedText(image, "id " + std::to_string(person.id), origin, *colours.person,
                      thickness);
    }
  }
  if (!tracked.empty() && options.inset_fraction > 0) {
    const cv::Rect box = InsetBox(image, options);
    for (const OverlayPerson* person : tracked) {
      if (!box.empty()) DrawInset(image, box, *person->pose, options, {PersonColour(person->id)});
    }
  }
  DrawStatusLine(image,
                 "frame " + std::to_string(frame) + "  " + std::to_string(tracked.size()) +
                     (tracked.size() == 1 ? " person" : " people"),
                 !tracked.empty(), thickness);
  return image;
}

}  // namespace vnect
