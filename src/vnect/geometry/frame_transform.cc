#include "vnect/geometry/frame_transform.h"

#include <glog/logging.h>

namespace vnect {

FrameTransform::FrameTransform(const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation)
    : linear_(linear), translation_(translation) {
  CHECK(linear.allFinite() && translation.allFinite()) << "FrameTransform: non-finite values";
  CHECK_LT((linear * linear.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9)
      << "FrameTransform: the linear part is not orthogonal";
}

FrameTransform FrameTransform::Inverse() const {
  return FrameTransform(linear_.transpose(), -(linear_.transpose() * translation_));
}

FrameTransform FrameTransform::operator*(const FrameTransform& b_from_c) const {
  return FrameTransform(linear_ * b_from_c.linear_, linear_ * b_from_c.translation_ + translation_);
}

}  // namespace vnect
