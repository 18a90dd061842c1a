#include "vnect/regressor/blazepose/pose_detection.h"

#include <algorithm>
#include <cmath>

#include <glog/logging.h>

namespace vnect::blazepose {
namespace {

constexpr int kCoordsPerAnchor = 12;
constexpr int kNumKeypoints = 4;

}  // namespace

std::vector<PoseDetection> DecodeDetections(std::span<const float> raw_boxes,
                                            std::span<const float> raw_scores,
                                            std::span<const Anchor> anchors,
                                            const DetectionDecodingOptions& options) {
  CHECK_EQ(raw_boxes.size(), anchors.size() * kCoordsPerAnchor);
  CHECK_EQ(raw_scores.size(), anchors.size());
  const float scale = options.input_size;
  std::vector<PoseDetection> detections;
  for (size_t i = 0; i < anchors.size(); ++i) {
    const float logit = std::clamp(raw_scores[i], -options.score_clipping, options.score_clipping);
    const float score = 1.0f / (1.0f + std::exp(-logit));
    if (score < options.min_score) continue;
    const Anchor& anchor = anchors[i];
    const float* raw = raw_boxes.data() + i * kCoordsPerAnchor;
    const float x_center = raw[0] / scale * anchor.width + anchor.x_center;
    const float y_center = raw[1] / scale * anchor.height + anchor.y_center;
    const float w = raw[2] / scale * anchor.width;
    const float h = raw[3] / scale * anchor.height;
    PoseDetection detection;
    detection.score = score;
    detection.x_min = x_center - w / 2.0f;
    detection.y_min = y_center - h / 2.0f;
    detection.width = (x_center + w / 2.0f) - detection.x_min;
    detection.height = (y_center + h / 2.0f) - detection.y_min;
    if (detection.width < 0 || detection.height < 0) continue;
    for (int k = 0; k < kNumKeypoints; ++k) {
      detection.keypoints[k] = {raw[4 + 2 * k] / scale * anchor.width + anchor.x_center,
                                raw[5 + 2 * k] / scale * anchor.height + anchor.y_center};
    }
    detections.push_back(detection);
  }
  return detections;
}

float BoxIou(const PoseDetection& a, const PoseDetection& b) {
  const float x0 = std::max(a.x_min, b.x_min);
  const float y0 = std::max(a.y_min, b.y_min);
  const float x1 = std::min(a.x_min + a.width, b.x_min + b.width);
  const float y1 = std::min(a.y_min + a.height, b.y_min + b.height);
  if (x1 < x0 || y1 < y0) return 0.0f;
  const float intersection = (x1 - x0) * (y1 - y0);
  const float union_area = a.width * a.height + b.width * b.height - intersection;
  return union_area > 0.0f ? intersection / union_area : 0.0f;
}

std::vector<PoseDetection> WeightedNonMaxSuppression(std::vector<PoseDetection> detections,
                                                     float iou_threshold) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const PoseDetection& a, const PoseDetection& b) { return a.score > b.score; });
  std::vector<PoseDetection> output;
  std::vector<PoseDetection> remaining = std::move(detections);
  while (!remaining.empty()) {
    const PoseDetection best = remaining.front();
    std::vector<PoseDetection> rest;
    float total_score = 0.0f;
    float x_min = 0.0f, y_min = 0.0f, x_max = 0.0f, y_max = 0.0f;
    std::array<Point2f, kNumKeypoints> keypoints{};
    for (const PoseDetection& candidate : remaining) {
      if (BoxIou(candidate, best) <= iou_threshold) {
        rest.push_back(candidate);
        continue;
      }
      const float w = candidate.score;
      total_score += w;
      x_min += candidate.x_min * w;
      y_min += candidate.y_min * w;
      x_max += (candidate.x_min + candidate.width) * w;
      y_max += (candidate.y_min + candidate.height) * w;
      for (int k = 0; k < kNumKeypoints; ++k) {
        keypoints[k].x += candidate.keypoints[k].x * w;
        keypoints[k].y += candidate.keypoints[k].y * w;
      }
    }
    PoseDetection merged = best;
    // The best box always overlaps itself unless it is empty; then it stands alone.
    if (total_score > 0.0f) {
      merged.x_min = x_min / total_score;
      merged.y_min = y_min / total_score;
      merged.width = x_max / total_score - merged.x_min;
      merged.height = y_max / total_score - merged.y_min;
      for (int k = 0; k < kNumKeypoints; ++k) {
        merged.keypoints[k] = {keypoints[k].x / total_score, keypoints[k].y / total_score};
      }
    }
    output.push_back(merged);
    if (rest.size() == remaining.size()) break;  // MediaPipe stops when nothing was merged.
    remaining = std::move(rest);
  }
  return output;
}

PoseDetection RemoveDetectionLetterbox(const PoseDetection& detection,
                                       const LetterboxPadding& padding) {
  const float left = padding[0], top = padding[1];
  const float sx = 1.0f - (padding[0] + padding[2]);
  const float sy = 1.0f - (padding[1] + padding[3]);
  PoseDetection out = detection;
  out.x_min = (detection.x_min - left) / sx;
  out.y_min = (detection.y_min - top) / sy;
  out.width = detection.width / sx;
  out.height = detection.height / sy;
  for (size_t k = 0; k < out.keypoints.size(); ++k) {
    out.keypoints[k] = {(detection.keypoints[k].x - left) / sx,
                        (detection.keypoints[k].y - top) / sy};
  }
  return out;
}

}  // namespace vnect::blazepose
