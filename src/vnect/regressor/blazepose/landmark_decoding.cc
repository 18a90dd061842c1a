#include "vnect/regressor/blazepose/landmark_decoding.h"

#include <algorithm>
#include <cmath>

#include <glog/logging.h>

namespace vnect::blazepose {
namespace {

float Sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

}  // namespace

std::vector<Landmark> DecodeLandmarks(std::span<const float> raw, int input_size) {
  CHECK_EQ(raw.size(), static_cast<size_t>(kNumModelLandmarks * 5));
  const float size = static_cast<float>(input_size);
  std::vector<Landmark> landmarks(kNumModelLandmarks);
  for (int i = 0; i < kNumModelLandmarks; ++i) {
    const float* r = raw.data() + i * 5;
    landmarks[i] = {r[0] / size, r[1] / size, r[2] / size, Sigmoid(r[3]), Sigmoid(r[4])};
  }
  return landmarks;
}

void RefineLandmarksFromHeatmap(std::span<const float> heatmap, int heatmap_height,
                                int heatmap_width, int kernel_size, float min_confidence,
                                std::vector<Landmark>* landmarks) {
  const int channels = static_cast<int>(landmarks->size());
  CHECK_EQ(heatmap.size(), static_cast<size_t>(heatmap_height) * heatmap_width * channels);
  const int offset = (kernel_size - 1) / 2;
  for (int c = 0; c < channels; ++c) {
    Landmark& landmark = (*landmarks)[c];
    // Far outside the crop (or NaN) MediaPipe leaves the landmark as it is; checked before the
    // conversion to int, which would be undefined for such values.
    if (!(std::abs(landmark.x) < 2.0f && std::abs(landmark.y) < 2.0f)) continue;
    const int center_col = static_cast<int>(landmark.x * heatmap_width);
    const int center_row = static_cast<int>(landmark.y * heatmap_height);
    // MediaPipe tests the column twice and the row only from below; a row past the bottom gives
    // an empty or clipped window, as here.
    if (center_col < 0 || center_col >= heatmap_width || center_row < 0 ||
        center_col >= heatmap_height) {
      continue;
    }
    const int begin_col = std::max(0, center_col - offset);
    const int end_col = std::min(heatmap_width, center_col + offset + 1);
    const int begin_row = std::max(0, center_row - offset);
    const int end_row = std::min(heatmap_height, center_row + offset + 1);
    float sum = 0.0f, weighted_col = 0.0f, weighted_row = 0.0f, max_confidence = 0.0f;
    for (int row = begin_row; row < end_row; ++row) {
      for (int col = begin_col; col < end_col; ++col) {
        const float confidence =
            Sigmoid(heatmap[(static_cast<size_t>(row) * heatmap_width + col) * channels + c]);
        sum += confidence;
        max_confidence = std::max(max_confidence, confidence);
        weighted_col += col * confidence;
        weighted_row += row * confidence;
      }
    }
    if (max_confidence >= min_confidence && sum > 0.0f) {
      landmark.x = weighted_col / heatmap_width / sum;
      landmark.y = weighted_row / heatmap_height / sum;
    }
  }
}

void RemoveLandmarkLetterbox(const LetterboxPadding& padding, std::vector<Landmark>* landmarks) {
  const float sx = 1.0f - (padding[0] + padding[2]);
  const float sy = 1.0f - (padding[1] + padding[3]);
  for (Landmark& landmark : *landmarks) {
    landmark.x = (landmark.x - padding[0]) / sx;
    landmark.y = (landmark.y - padding[1]) / sy;
    landmark.z = landmark.z / sx;
  }
}

void ProjectLandmarksToImage(const NormalizedRect& roi, std::vector<Landmark>* landmarks) {
  const float c = std::cos(roi.rotation);
  const float s = std::sin(roi.rotation);
  for (Landmark& landmark : *landmarks) {
    const float x = landmark.x - 0.5f;
    const float y = landmark.y - 0.5f;
    landmark.x = (c * x - s * y) * roi.width + roi.x_center;
    landmark.y = (s * x + c * y) * roi.height + roi.y_center;
    landmark.z = landmark.z * roi.width;
  }
}

std::vector<Landmark> DecodeWorldLandmarks(std::span<const float> raw, const NormalizedRect& roi,
                                           const std::vector<Landmark>& image_landmarks) {
  CHECK_EQ(raw.size(), image_landmarks.size() * 3);
  const float c = std::cos(roi.rotation);
  const float s = std::sin(roi.rotation);
  std::vector<Landmark> world(image_landmarks.size());
  for (size_t i = 0; i < world.size(); ++i) {
    const float x = raw[3 * i], y = raw[3 * i + 1];
    world[i] = {c * x - s * y, s * x + c * y, raw[3 * i + 2], image_landmarks[i].visibility,
                image_landmarks[i].presence};
  }
  return world;
}

}  // namespace vnect::blazepose
