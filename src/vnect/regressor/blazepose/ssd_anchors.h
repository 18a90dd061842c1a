#pragma once

#include <vector>

namespace vnect::blazepose {

// One SSD anchor: its centre in [0, 1] coordinates of the detector input; with fixed anchor size
// (BlazePose's detector) every anchor is 1 × 1, so decoded offsets are in input-size units.
struct Anchor {
  float x_center = 0.0f;
  float y_center = 0.0f;
  float width = 1.0f;
  float height = 1.0f;
};

// What MediaPipe's SsdAnchorsCalculator needs for a fixed-size anchor grid.
struct SsdAnchorOptions {
  int input_width = 224;                       // Detector input width in pixels.
  int input_height = 224;                      // Detector input height in pixels.
  std::vector<int> strides = {8, 16, 32, 32, 32};  // One per layer; equal strides share a grid.
  float anchor_offset = 0.5f;                  // Anchor centre inside its cell, in cells.
  int anchors_per_layer = 2;                   // Aspect 1.0 plus the interpolated-scale anchor.
};

// The anchors in the order the detector's outputs use: layer groups of equal stride, then rows,
// columns, and the anchors of each cell. For BlazePose's detector (the defaults) these are the
// 2254 anchors of pose_detection.tflite (28²·2 + 14²·2 + 7²·6).
std::vector<Anchor> GenerateSsdAnchors(const SsdAnchorOptions& options);

}  // namespace vnect::blazepose
