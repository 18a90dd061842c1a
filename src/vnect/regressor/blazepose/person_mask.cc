#include "vnect/regressor/blazepose/person_mask.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vnect/regressor/blazepose/joint_mapping.h"
#include "vnect/regressor/blazepose/pose_connections.h"

namespace vnect::blazepose {
namespace {

const cv::Scalar kMaskColour(128, 128, 128);
// The shoulders and hips, around the torso.
constexpr std::array<int, 4> kTorso = {landmark::kLeftShoulder, landmark::kRightShoulder,
                                       landmark::kRightHip, landmark::kLeftHip};

cv::Point ToPoint(const Landmark& l) {
  return {static_cast<int>(std::lround(l.x)), static_cast<int>(std::lround(l.y))};
}

}  // namespace

cv::Mat MaskPeople(const cv::Mat& bgr, const std::vector<const BlazePoseResult*>& people) {
  cv::Mat masked = bgr.clone();
  for (const BlazePoseResult* person : people) {
    if (!person->detected || person->landmarks.size() < kNumBodyLandmarks) continue;
    const Point2f& center = person->auxiliary_px[0];
    const Point2f& scale = person->auxiliary_px[1];
    const double size = 2.0 * std::hypot(scale.x - center.x, scale.y - center.y);
    const int width = std::clamp(static_cast<int>(std::lround(size / 12.0)), 1, 255);
    const std::vector<Landmark>& lm = person->landmarks;
    for (const auto& [a, b] : kPoseConnections) {
      cv::line(masked, ToPoint(lm[a]), ToPoint(lm[b]), kMaskColour, width, cv::LINE_8);
    }
    std::array<cv::Point, kTorso.size()> torso;
    for (size_t i = 0; i < kTorso.size(); ++i) torso[i] = ToPoint(lm[kTorso[i]]);
    cv::fillConvexPoly(masked, torso.data(), static_cast<int>(torso.size()), kMaskColour);
    // The head: a disc about the nose, its radius half the ears' distance and a limb's width.
    const Landmark& left_ear = lm[landmark::kLeftEar];
    const Landmark& right_ear = lm[landmark::kRightEar];
    const double ears = std::hypot(left_ear.x - right_ear.x, left_ear.y - right_ear.y);
    cv::circle(masked, ToPoint(lm[landmark::kNose]), static_cast<int>(std::lround(0.5 * ears)) + width,
               kMaskColour, cv::FILLED);
  }
  return masked;
}

}  // namespace vnect::blazepose
