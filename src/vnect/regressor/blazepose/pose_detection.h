#pragma once

#include <array>
#include <span>
#include <vector>

#include "vnect/regressor/blazepose/ssd_anchors.h"

namespace vnect::blazepose {

// A normalised point (x by width, y by height of the image it refers to).
struct Point2f {
  float x = 0.0f;
  float y = 0.0f;
};

// One person found by the detector. Coordinates are normalised to [0, 1] of the detector input
// (after DecodeDetections) or of the original image (after RemoveDetectionLetterbox).
// Keypoint 0 is the hip centre, keypoint 1 a point on the circle around the whole body (which
// fixes the scale and rotation of the landmark region), 2 and 3 the same for the upper body.
struct PoseDetection {
  float score = 0.0f;  // Sigmoid of the clipped logit, in (0, 1).
  float x_min = 0.0f, y_min = 0.0f, width = 0.0f, height = 0.0f;  // Face box.
  std::array<Point2f, 4> keypoints{};
};

// MediaPipe's TensorsToDetectionsCalculator options of the BlazePose detector.
struct DetectionDecodingOptions {
  float input_size = 224.0f;           // Raw offsets are in pixels of this (square) input.
  float score_clipping = 100.0f;       // Logits are clipped to ±this before the sigmoid.
  float min_score = 0.5f;              // Boxes scoring below are dropped.
};

// Decodes the detector's raw outputs: `raw_boxes` has 12 floats per anchor (box centre x, y,
// width, height, then 4 keypoints x, y, all in input pixels relative to the anchor), `raw_scores`
// one logit per anchor. Returns the detections scoring at least options.min_score, in anchor
// order, with boxes of negative size dropped.
std::vector<PoseDetection> DecodeDetections(std::span<const float> raw_boxes,
                                            std::span<const float> raw_scores,
                                            std::span<const Anchor> anchors,
                                            const DetectionDecodingOptions& options);

// Intersection over union of two detections' boxes; 0 for disjoint or empty boxes.
float BoxIou(const PoseDetection& a, const PoseDetection& b);

// MediaPipe's weighted non-max suppression: repeatedly takes the best-scoring remaining
// detection and replaces it by the score-weighted mean (box corners and keypoints) of every
// remaining detection overlapping it with IoU > `iou_threshold` (itself included); the result
// keeps the best score. Output is best first.
std::vector<PoseDetection> WeightedNonMaxSuppression(std::vector<PoseDetection> detections,
                                                     float iou_threshold);

// Letterbox padding as fractions of the padded square: left, top, right, bottom.
using LetterboxPadding = std::array<float, 4>;

// Maps a detection from the letterboxed detector input back to the original image.
PoseDetection RemoveDetectionLetterbox(const PoseDetection& detection,
                                       const LetterboxPadding& padding);

}  // namespace vnect::blazepose
