#pragma once

#include <span>
#include <vector>

#include "vnect/regressor/blazepose/pose_detection.h"
#include "vnect/regressor/blazepose/rect.h"

namespace vnect::blazepose {

// One landmark as MediaPipe reports it. For image landmarks x, y are normalised by the image (or
// crop) width and height and z is a relative depth on the scale of x; for world landmarks x, y, z
// are metres. visibility and presence are probabilities (sigmoids of the model's logits).
struct Landmark {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  float visibility = 0.0f;
  float presence = 0.0f;
};

// The landmark model's 39 slots: 33 body landmarks, then the two auxiliary points (hip centre and
// the point on the body's circle) that define the next frame's region, then 4 unused.
inline constexpr int kNumModelLandmarks = 39;
inline constexpr int kNumBodyLandmarks = 33;
inline constexpr int kAuxCenterLandmark = 33;
inline constexpr int kAuxScaleLandmark = 34;

// Decodes `raw` (39 × (x, y, z, visibility logit, presence logit), x/y/z in pixels of the
// `input_size` square crop) into landmarks normalised to the crop.
std::vector<Landmark> DecodeLandmarks(std::span<const float> raw, int input_size);

// Heatmap refinement (MediaPipe's RefineLandmarksFromHeatmapCalculator): each landmark moves to
// the sigmoid-weighted mean cell index (divided by the heatmap size, so without the half-cell
// offset, as MediaPipe does) of the `kernel_size` window of its own heatmap channel around the
// cell it falls in, if the window's largest sigmoid reaches `min_confidence`. `heatmap` is
// HWC logits with one channel per landmark.
void RefineLandmarksFromHeatmap(std::span<const float> heatmap, int heatmap_height,
                                int heatmap_width, int kernel_size, float min_confidence,
                                std::vector<Landmark>* landmarks);

// Undoes the crop's letterbox padding (zero for a square region; kept for exactness).
void RemoveLandmarkLetterbox(const LetterboxPadding& padding, std::vector<Landmark>* landmarks);

// Maps landmarks from crop coordinates to the image through the region's rotation and size;
// z scales like x.
void ProjectLandmarksToImage(const NormalizedRect& roi, std::vector<Landmark>* landmarks);

// Decodes `raw` (39 × (x, y, z) metres, crop-aligned axes) and rotates x, y by the region's
// rotation so the axes align with the image (x right, y down); visibility and presence are taken
// from `image_landmarks`.
std::vector<Landmark> DecodeWorldLandmarks(std::span<const float> raw, const NormalizedRect& roi,
                                           const std::vector<Landmark>& image_landmarks);

}  // namespace vnect::blazepose
