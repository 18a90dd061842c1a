#include "vnect/grounding/foot_contact_detector.h"

#include <cmath>
#include <limits>

#include <glog/logging.h>

namespace vnect {

Status FootContactOptions::Validate() const {
  if (speed_window < 1) return InvalidArgumentError("contact speed_window must be >= 1");
  for (const auto& [on, off] : {std::pair(toe_on_height_mm, toe_off_height_mm),
                                 std::pair(ankle_on_height_mm, ankle_off_height_mm)}) {
    if (!(on > 0.0 && on < off && std::isfinite(off))) {
      return InvalidArgumentError("contact heights need 0 < on-height < off-height");
    }
  }
  if (!(on_speed_mm_per_s > 0.0 && on_speed_mm_per_s < off_speed_mm_per_s &&
        std::isfinite(off_speed_mm_per_s))) {
    return InvalidArgumentError("contact speeds need 0 < on_speed_mm_per_s < off_speed_mm_per_s");
  }
  if (on_frames < 1) return InvalidArgumentError("contact on_frames must be >= 1");
  return OkStatus();
}

FootContactDetector::FootContactDetector(const FootContactOptions& options) : options_(options) {
  CHECK(options.Validate().ok()) << options.Validate().ToString();
  Reset();
}

void FootContactDetector::Reset() {
  history_.clear();
  speeds_.fill(std::numeric_limits<double>::infinity());
  frames_meeting_on_.fill(0);
  contacts_.fill(false);
}

const std::array<double, kNumFootPoints>& FootContactDetector::UpdateSpeeds(
    const Joints3D& pose_in_cam, int64_t timestamp_us) {
  std::array<Eigen::Vector3d, kNumFootPoints> points;
  for (int i = 0; i < kNumFootPoints; ++i) points[i] = pose_in_cam[kFootJoints[i]];
  history_.emplace_back(timestamp_us, points);
  const size_t window = options_.speed_window;
  if (history_.size() > 2 * window) history_.pop_front();
  if (history_.size() < 2 * window) return speeds_;
  double older_us = 0.0, newer_us = 0.0;
  std::array<Eigen::Vector3d, kNumFootPoints> older, newer;
  older.fill(Eigen::Vector3d::Zero());
  newer.fill(Eigen::Vector3d::Zero());
  for (size_t k = 0; k < 2 * window; ++k) {
    const bool is_newer = k >= window;
    (is_newer ? newer_us : older_us) += static_cast<double>(history_[k].first) / window;
    for (int i = 0; i < kNumFootPoints; ++i) {
      (is_newer ? newer : older)[i] += history_[k].second[i] / static_cast<double>(window);
    }
  }
  const double dt_s = (newer_us - older_us) * 1e-6;
  for (int i = 0; i < kNumFootPoints; ++i) {
    speeds_[i] = dt_s > 0.0 ? (newer[i] - older[i]).norm() / dt_s
                            : std::numeric_limits<double>::infinity();
  }
  return speeds_;
}

const FootContacts& FootContactDetector::Classify(const Joints3D& pose_in_cam,
                                                  const GroundPlane& floor) {
  for (int i = 0; i < kNumFootPoints; ++i) {
    const bool ankle = kFootJoints[i] == kRightAnkle || kFootJoints[i] == kLeftAnkle;
    const double on_height = ankle ? options_.ankle_on_height_mm : options_.toe_on_height_mm;
    const double off_height = ankle ? options_.ankle_off_height_mm : options_.toe_off_height_mm;
    const double height = floor.HeightMm(pose_in_cam[kFootJoints[i]]);
    if (contacts_[i]) {
      if (height > off_height || speeds_[i] > options_.off_speed_mm_per_s) {
        contacts_[i] = false;
        frames_meeting_on_[i] = 0;
      }
      continue;
    }
    const bool meets_on = height < on_height && speeds_[i] < options_.on_speed_mm_per_s;
    frames_meeting_on_[i] = meets_on ? frames_meeting_on_[i] + 1 : 0;
    contacts_[i] = frames_meeting_on_[i] >= options_.on_frames;
  }
  return contacts_;
}

void FootContactDetector::Release(int foot_point) {
  CHECK_GE(foot_point, 0);
  CHECK_LT(foot_point, kNumFootPoints);
  contacts_[foot_point] = false;
  frames_meeting_on_[foot_point] = 0;
}

}  // namespace vnect
