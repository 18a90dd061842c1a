#include "vnect/filter/joints_filter.h"

namespace vnect {

Keypoints2D Keypoints2DFilter::Filter(const Keypoints2D& keypoints, int64_t timestamp_us) {
  std::array<double, 2 * kNumJoints> values;
  std::array<bool, 2 * kNumJoints> present;
  for (int j = 0; j < kNumJoints; ++j) {
    for (int c = 0; c < 2; ++c) {
      values[2 * j + c] = keypoints[j].px[c];
      present[2 * j + c] = keypoints[j].confidence > 0.0;
    }
  }
  filters_.Filter(values, timestamp_us, values, present);
  Keypoints2D out = keypoints;
  for (int j = 0; j < kNumJoints; ++j) out[j].px = {values[2 * j], values[2 * j + 1]};
  return out;
}

Joints3D Joints3DFilter::Filter(const Joints3D& joints_mm, int64_t timestamp_us,
                                const std::array<bool, kNumJoints>* present) {
  std::array<double, 3 * kNumJoints> values;
  std::array<bool, 3 * kNumJoints> mask;
  for (int j = 0; j < kNumJoints; ++j) {
    for (int c = 0; c < 3; ++c) {
      values[3 * j + c] = joints_mm[j][c];
      mask[3 * j + c] = present == nullptr || (*present)[j];
    }
  }
  filters_.Filter(values, timestamp_us, values, mask);
  Joints3D out;
  for (int j = 0; j < kNumJoints; ++j)
    out[j] = {values[3 * j], values[3 * j + 1], values[3 * j + 2]};
  return out;
}

}  // namespace vnect
