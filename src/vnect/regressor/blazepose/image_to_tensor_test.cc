#include "vnect/regressor/blazepose/image_to_tensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <numbers>
#include <random>
#include <vector>

namespace vnect::blazepose {
namespace {

// A 4 × 3 BGR image whose channels encode the pixel: B = 10·x, G = 10·y, R = 100 + x + 10·y.
cv::Mat CodedImage() {
  cv::Mat image(3, 4, CV_8UC3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(10 * x, 10 * y, 100 + x + 10 * y);
  }
  return image;
}

TensorTransformOptions Bytes(int w, int h, BorderMode border) {
  TensorTransformOptions options;
  options.output_width = w;
  options.output_height = h;
  options.range_min = 0.0f;
  options.range_max = 255.0f;  // Values come out as bytes, for readable tests.
  options.border = border;
  return options;
}

TEST(PadRoiToAspect, TallImageGetsSidePaddingToASquare) {
  RotatedRect roi{184.0f, 269.0f, 368.0f, 538.0f, 0.0f};
  const LetterboxPadding padding = PadRoiToAspect(224, 224, &roi);
  EXPECT_FLOAT_EQ(roi.width, 538.0f);
  EXPECT_FLOAT_EQ(roi.height, 538.0f);
  EXPECT_NEAR(padding[0], (1.0f - 368.0f / 538.0f) / 2.0f, 1e-7);
  EXPECT_EQ(padding[1], 0.0f);
  EXPECT_EQ(padding[2], padding[0]);
}

TEST(PadRoiToAspect, WideImageGetsTopAndBottomPadding) {
  RotatedRect roi{480.0f, 270.0f, 960.0f, 540.0f, 0.0f};
  const LetterboxPadding padding = PadRoiToAspect(224, 224, &roi);
  EXPECT_FLOAT_EQ(roi.height, 960.0f);
  EXPECT_NEAR(padding[1], (1.0f - 540.0f / 960.0f) / 2.0f, 1e-7);
  EXPECT_EQ(padding[0], 0.0f);
}

TEST(ImageToTensor, WholeImageAtItsOwnSizeCopiesPixelsAsRgb) {
  const cv::Mat image = CodedImage();
  std::vector<float> tensor(4 * 3 * 3);
  ImageToTensor(image, RotatedRect{2.0f, 1.5f, 4.0f, 3.0f, 0.0f}, Bytes(4, 3, BorderMode::kZero),
                tensor.data());
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      const float* p = &tensor[(y * 4 + x) * 3];
      EXPECT_NEAR(p[0], 100 + x + 10 * y, 1e-4) << x << "," << y;  // R
      EXPECT_NEAR(p[1], 10 * y, 1e-4);                                 // G
      EXPECT_NEAR(p[2], 10 * x, 1e-4);                                 // B
    }
  }
}

TEST(ImageToTensor, SamplesBilinearlyBetweenPixelCentres) {
  const cv::Mat image = CodedImage();
  // A 1 × 1 output whose centre maps to image position (1.5, 1.0): halfway between the centres
  // of pixels (1, 0) and (1, 1) vertically, on pixel 1's centre horizontally.
  std::vector<float> tensor(3);
  ImageToTensor(image, RotatedRect{1.5f, 1.0f, 1.0f, 1.0f, 0.0f}, Bytes(1, 1, BorderMode::kZero),
                tensor.data());
  EXPECT_NEAR(tensor[1], 5.0f, 1e-4);   // G = 10·y at y = 0.5.
  EXPECT_NEAR(tensor[2], 10.0f, 1e-4);  // B = 10·x at x = 1.
}

TEST(ImageToTensor, ZeroBorderIsAHardCutAndReplicateClampsToTheEdge) {
  const cv::Mat image = CodedImage();
  // 8 × 3 output over the image and one image-width to its right.
  std::vector<float> tensor(8 * 3 * 3);
  TensorTransformOptions options = Bytes(8, 3, BorderMode::kZero);
  options.range_min = -1.0f;
  options.range_max = 1.0f;
  ImageToTensor(image, RotatedRect{4.0f, 1.5f, 8.0f, 3.0f, 0.0f}, options, tensor.data());
  // Output column 3 samples x = 3.5 (the last pixel centre); column 4 samples x = 4.5: outside,
  // so exactly the range minimum, not a blend with the edge pixel.
  EXPECT_NEAR(tensor[(0 * 8 + 3) * 3 + 2], 30.0f / 255 * 2 - 1, 1e-5);
  EXPECT_EQ(tensor[(0 * 8 + 4) * 3 + 2], -1.0f);
  EXPECT_EQ(tensor[(2 * 8 + 7) * 3 + 0], -1.0f);

  ImageToTensor(image, RotatedRect{4.0f, 1.5f, 8.0f, 3.0f, 0.0f},
                Bytes(8, 3, BorderMode::kReplicate), tensor.data());
  EXPECT_NEAR(tensor[(1 * 8 + 6) * 3 + 2], 30.0f, 1e-4);  // The last column's B, replicated.
  EXPECT_NEAR(tensor[(1 * 8 + 6) * 3 + 1], 10.0f, 1e-4);
}

TEST(ImageToTensor, RotationTurnsTheRegionsUpTowardsPlusX) {
  // A 90° region over a square image: the crop's "up" (−y) is the image's +x, so the crop's top
  // row is the image's right column, read from top to bottom.
  cv::Mat image(3, 3, CV_8UC3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(10 * x + y, 0, 0);
  }
  std::vector<float> tensor(3 * 3 * 3);
  ImageToTensor(image, RotatedRect{1.5f, 1.5f, 3.0f, 3.0f, std::numbers::pi_v<float> / 2},
                Bytes(3, 3, BorderMode::kZero), tensor.data());
  cv::Mat rotated;
  cv::rotate(image, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      EXPECT_NEAR(tensor[(y * 3 + x) * 3 + 2], rotated.at<cv::Vec3b>(y, x)[0], 1e-3) << x << "," << y;
    }
  }
}

// A direct double-precision version of the header's contract for one tensor value: the bilinear
// sample at the image position of the tensor pixel's centre, positions clamped to the outermost
// pixel centres (replicated border), channel `rgb` of the BGR image.
double DirectSample(const cv::Mat& image, const RotatedRect& roi, int out_w, int out_h, int i,
                    int j, int rgb) {
  const double u = (i + 0.5) / out_w - 0.5, v = (j + 0.5) / out_h - 0.5;
  const double c = std::cos(double{roi.rotation}), s = std::sin(double{roi.rotation});
  const double x = roi.center_x + u * roi.width * c - v * roi.height * s - 0.5;
  const double y = roi.center_y + u * roi.width * s + v * roi.height * c - 0.5;
  const double fx = std::clamp(x, 0.0, image.cols - 1.0), fy = std::clamp(y, 0.0, image.rows - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, image.cols - 1), y1 = std::min(y0 + 1, image.rows - 1);
  auto at = [&](int yy, int xx) { return double{image.at<cv::Vec3b>(yy, xx)[2 - rgb]}; };
  const double ax = fx - x0, ay = fy - y0;
  const double top = at(y0, x0) * (1 - ax) + at(y0, x1) * ax;
  const double bottom = at(y1, x0) * (1 - ax) + at(y1, x1) * ax;
  return top * (1 - ay) + bottom * ay;
}

// Every tensor value of a turned region that covers the interior, the edges and the outside of a
// random image (odd sizes, so no row is a multiple of a vector width) against DirectSample: the
// vectorised interior, the scalar edge and the replicated border all agree with the contract.
TEST(ImageToTensor, RotatedCropMatchesADirectBilinearSample) {
  cv::Mat image(61, 97, CV_8UC3);
  std::mt19937 random(7);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols * 3; ++x) image.ptr<uint8_t>(y)[x] = random() & 0xff;
  }
  const int out_w = 53, out_h = 47;
  for (const RotatedRect& roi : {RotatedRect{48.0f, 30.0f, 60.0f, 50.0f, 0.0f},
                                 RotatedRect{60.3f, 25.7f, 80.0f, 70.0f, 0.61f},
                                 RotatedRect{20.0f, 40.0f, 33.0f, 33.0f, -2.3f}}) {
    std::vector<float> tensor(out_w * out_h * 3);
    ImageToTensor(image, roi, Bytes(out_w, out_h, BorderMode::kReplicate), tensor.data());
    double worst = 0.0;
    for (int j = 0; j < out_h; ++j) {
      for (int i = 0; i < out_w; ++i) {
        for (int ch = 0; ch < 3; ++ch) {
          const double diff = std::abs(tensor[(j * out_w + i) * 3 + ch] -
                                       DirectSample(image, roi, out_w, out_h, i, j, ch));
          worst = std::max(worst, diff);
        }
      }
    }
    // Values are bytes (0-255); float32 positions are off by ~1e-5 px, times a slope of <= 255.
    EXPECT_LT(worst, 0.02) << "rotation " << roi.rotation;
  }
}

// The scalar sample of ImageToTensor, operation for operation in float: every vectorised path
// (SSE2 four pixels at a time, AVX2 eight) must give exactly these values, interior and edge.
float ScalarSample(const cv::Mat& image, const RotatedRect& roi, int out_w, int out_h, int i,
                   int j, int ch, float alpha, float beta) {
  const float c = std::cos(roi.rotation), s = std::sin(roi.rotation);
  const float m00 = roi.width * c, m01 = -roi.height * s;
  const float m10 = roi.width * s, m11 = roi.height * c;
  const float t0 = -0.5f * roi.width * c + 0.5f * roi.height * s + roi.center_x;
  const float t1 = -0.5f * roi.height * c - 0.5f * roi.width * s + roi.center_y;
  const float v = (j + 0.5f) / out_h;
  const float u = (i + 0.5f) * (1.0f / out_w);
  const float x = m00 * u + (m01 * v + t0), y = m10 * u + (m11 * v + t1);
  const float fx = std::clamp(x - 0.5f, 0.0f, static_cast<float>(image.cols - 1));
  const float fy = std::clamp(y - 0.5f, 0.0f, static_cast<float>(image.rows - 1));
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, image.cols - 1), y1 = std::min(y0 + 1, image.rows - 1);
  const float ax = fx - x0, ay = fy - y0;
  const int k = 2 - ch;
  const auto at = [&](int yy, int xx) { return image.at<cv::Vec3b>(yy, xx)[k]; };
  const float top = at(y0, x0) + ax * (at(y0, x1) - at(y0, x0));
  const float bottom = at(y1, x0) + ax * (at(y1, x1) - at(y1, x0));
  return (top + ay * (bottom - top)) * alpha + beta;
}

TEST(ImageToTensor, EveryPathGivesTheScalarValuesBitForBit) {
  cv::Mat image(123, 171, CV_8UC3);
  std::mt19937 random(3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols * 3; ++x) image.ptr<uint8_t>(y)[x] = random() & 0xff;
  }
  std::uniform_real_distribution<float> centre_x(-20.0f, 190.0f), centre_y(-20.0f, 140.0f),
      size(10.0f, 160.0f), angle(-3.2f, 3.2f);
  TensorTransformOptions options;  // The networks' mapping to [0, 1].
  options.output_width = 37;       // Not a multiple of 4 or 8: every path, and the rest.
  options.output_height = 29;
  const float alpha = (options.range_max - options.range_min) / 255.0f;
  int mismatches = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const RotatedRect roi{centre_x(random), centre_y(random), size(random), size(random),
                          trial % 4 == 0 ? 0.0f : angle(random)};
    std::vector<float> tensor(options.output_width * options.output_height * 3);
    ImageToTensor(image, roi, options, tensor.data());
    for (int j = 0; j < options.output_height; ++j) {
      for (int i = 0; i < options.output_width; ++i) {
        for (int ch = 0; ch < 3; ++ch) {
          const float expected = ScalarSample(image, roi, options.output_width,
                                              options.output_height, i, j, ch, alpha,
                                              options.range_min);
          mismatches += tensor[(j * options.output_width + i) * 3 + ch] != expected;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(ImageToTensor, NonFiniteRegionGivesTheRangeMinimumNotARead) {
  const cv::Mat image = CodedImage();
  std::vector<float> tensor(2 * 2 * 3, 7.0f);
  ImageToTensor(image, RotatedRect{NAN, 1.0f, 2.0f, 2.0f, 0.0f},
                Bytes(2, 2, BorderMode::kReplicate), tensor.data());
  for (float v : tensor) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace vnect::blazepose
