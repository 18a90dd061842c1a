#pragma once

namespace vnect::blazepose {

// A rotated rectangle in coordinates normalised by the image size (x by width, y by height), as
// MediaPipe's NormalizedRect: the centre, the side lengths before rotation, and the rotation in
// radians (positive turns the rectangle's "up" towards the image's +x, since image y points down).
struct NormalizedRect {
  float x_center = 0.5f;
  float y_center = 0.5f;
  float width = 1.0f;
  float height = 1.0f;
  float rotation = 0.0f;
};

// The same rectangle in image pixels (continuous coordinates: pixel (i, j) has its centre at
// (i + 0.5, j + 0.5)).
struct RotatedRect {
  float center_x = 0.0f;
  float center_y = 0.0f;
  float width = 0.0f;
  float height = 0.0f;
  float rotation = 0.0f;
};

RotatedRect ToPixels(const NormalizedRect& rect, int image_width, int image_height);

// Wraps an angle into [-pi, pi) (MediaPipe's NormalizeRadians).
float NormalizeRadians(float angle);

}  // namespace vnect::blazepose
