#include "vnect/regressor/blazepose/image_to_tensor.h"

#include <algorithm>
#include <cmath>

#include <glog/logging.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define VNECT_IMAGE_TO_TENSOR_AVX2 1
#endif

namespace vnect::blazepose {

LetterboxPadding PadRoiToAspect(int output_width, int output_height, RotatedRect* roi) {
  const float tensor_aspect = static_cast<float>(output_height) / output_width;
  const float roi_aspect = roi->height / roi->width;
  float horizontal = 0.0f;
  float vertical = 0.0f;
  if (tensor_aspect > roi_aspect) {
    roi->height = roi->width * tensor_aspect;
    vertical = (1.0f - roi_aspect / tensor_aspect) / 2.0f;
  } else {
    roi->width = roi->height / tensor_aspect;
    horizontal = (1.0f - tensor_aspect / roi_aspect) / 2.0f;
  }
  return {horizontal, vertical, horizontal, vertical};
}

namespace {

#if defined(__SSE2__)
// Bytes 0-3 of `bytes` as four floats.
inline __m128 LowBytesToFloats(__m128i bytes) {
  const __m128i zero = _mm_setzero_si128();
  return _mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_unpacklo_epi8(bytes, zero), zero));
}

// The scalar `sample` of ImageToTensor for one tensor pixel, all three channels in one register:
// the same float operations in the same order, so the same values bit for bit. `p00` is the
// top-left pixel of the 2 × 2 neighbourhood, `ax`, `ay` the weights in every lane. Reads pixels
// x0 .. x0 + 2 of rows y0 and y0 + 1 (each row pair is one 8-byte load), so x0 + 2 must exist.
inline void SampleSse2(const uint8_t* p00, size_t step, __m128 ax, __m128 ay, __m128 alpha,
                       __m128 beta, float* out) {
  const __m128i top_pair = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p00));
  const __m128i bottom_pair = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p00 + step));
  const __m128 q00 = LowBytesToFloats(top_pair);
  const __m128 q01 = LowBytesToFloats(_mm_srli_si128(top_pair, 3));
  const __m128 q10 = LowBytesToFloats(bottom_pair);
  const __m128 q11 = LowBytesToFloats(_mm_srli_si128(bottom_pair, 3));
  const __m128 top = _mm_add_ps(q00, _mm_mul_ps(ax, _mm_sub_ps(q01, q00)));
  const __m128 bottom = _mm_add_ps(q10, _mm_mul_ps(ax, _mm_sub_ps(q11, q10)));
  const __m128 bgr =
      _mm_add_ps(_mm_mul_ps(_mm_add_ps(top, _mm_mul_ps(ay, _mm_sub_ps(bottom, top))), alpha), beta);
  const __m128 rgb = _mm_shuffle_ps(bgr, bgr, _MM_SHUFFLE(3, 0, 1, 2));
  _mm_storel_pi(reinterpret_cast<__m64*>(out), rgb);  // R, G
  _mm_store_ss(out + 2, _mm_movehl_ps(rgb, rgb));     // B
}

template <int kLane>
inline __m128 Broadcast(__m128 v) {
  return _mm_shuffle_ps(v, v, _MM_SHUFFLE(kLane, kLane, kLane, kLane));
}
#endif

#if defined(VNECT_IMAGE_TO_TENSOR_AVX2)
// The affine map and value mapping of one ImageToTensor call, as the row loops need them.
struct CropMap {
  float m00, m10, inv_out_w, alpha, beta;
  int width, height;
  const uint8_t* data;
  size_t step;
};

// Byte `shift / 8` of each 32-bit lane as a float.
__attribute__((target("avx2"))) inline __m256 ByteToFloats(__m256i words, int shift) {
  return _mm256_cvtepi32_ps(
      _mm256_and_si256(_mm256_srli_epi32(words, shift), _mm256_set1_epi32(0xff)));
}

// Eight tensor pixels of one row at once, from column i on, if all eight lie in the interior
// away from the last two columns; returns false (nothing written) otherwise. Each lane does the
// scalar sample's float operations in its order (top, bottom, then between them; only AVX2, so no
// fused multiply-add), so the values are the same bit for bit. The 2 × 2 neighbourhood of each
// pixel is four 32-bit gathers: B, G, R and the next pixel's B, whose byte is not used (the
// interior test keeps it inside the row).
__attribute__((target("avx2"))) bool EightInterior(const CropMap& map, int i, float row_x,
                                                   float row_y, float* out) {
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 u = _mm256_mul_ps(
      _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(i),
                                                        _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))),
                    half),
      _mm256_set1_ps(map.inv_out_w));
  const __m256 x = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(map.m00), u), _mm256_set1_ps(row_x));
  const __m256 y = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(map.m10), u), _mm256_set1_ps(row_y));
  const __m256 inside = _mm256_and_ps(
      _mm256_and_ps(_mm256_cmp_ps(x, half, _CMP_GE_OQ),
                    _mm256_cmp_ps(x, _mm256_set1_ps(map.width - 1.5f), _CMP_LT_OQ)),
      _mm256_and_ps(_mm256_cmp_ps(y, half, _CMP_GE_OQ),
                    _mm256_cmp_ps(y, _mm256_set1_ps(map.height - 0.5f), _CMP_LT_OQ)));
  if (_mm256_movemask_ps(inside) != 0xff) return false;
  const __m256 fx = _mm256_sub_ps(x, half), fy = _mm256_sub_ps(y, half);
  const __m256i x0 = _mm256_cvttps_epi32(fx), y0 = _mm256_cvttps_epi32(fy);
  const __m256 ax = _mm256_sub_ps(fx, _mm256_cvtepi32_ps(x0));
  const __m256 ay = _mm256_sub_ps(fy, _mm256_cvtepi32_ps(y0));
  const __m256i step = _mm256_set1_epi32(static_cast<int>(map.step));
  const __m256i p00 =
      _mm256_add_epi32(_mm256_mullo_epi32(y0, step), _mm256_mullo_epi32(x0, _mm256_set1_epi32(3)));
  const __m256i p01 = _mm256_add_epi32(p00, _mm256_set1_epi32(3));
  const __m256i p10 = _mm256_add_epi32(p00, step);
  const __m256i p11 = _mm256_add_epi32(p10, _mm256_set1_epi32(3));
  const int* base = reinterpret_cast<const int*>(map.data);
  const __m256i w00 = _mm256_i32gather_epi32(base, p00, 1);
  const __m256i w01 = _mm256_i32gather_epi32(base, p01, 1);
  const __m256i w10 = _mm256_i32gather_epi32(base, p10, 1);
  const __m256i w11 = _mm256_i32gather_epi32(base, p11, 1);
  const __m256 alpha = _mm256_set1_ps(map.alpha), beta = _mm256_set1_ps(map.beta);
  alignas(32) float rgb[3][8];
  for (int ch = 0; ch < 3; ++ch) {  // ch counts RGB; the bytes are BGR.
    const int shift = 8 * (2 - ch);
    const __m256 q00 = ByteToFloats(w00, shift), q01 = ByteToFloats(w01, shift);
    const __m256 q10 = ByteToFloats(w10, shift), q11 = ByteToFloats(w11, shift);
    const __m256 top = _mm256_add_ps(q00, _mm256_mul_ps(ax, _mm256_sub_ps(q01, q00)));
    const __m256 bottom = _mm256_add_ps(q10, _mm256_mul_ps(ax, _mm256_sub_ps(q11, q10)));
    _mm256_store_ps(rgb[ch], _mm256_add_ps(
        _mm256_mul_ps(_mm256_add_ps(top, _mm256_mul_ps(ay, _mm256_sub_ps(bottom, top))), alpha),
        beta));
  }
  for (int k = 0; k < 8; ++k) {
    out[3 * k] = rgb[0][k];
    out[3 * k + 1] = rgb[1][k];
    out[3 * k + 2] = rgb[2][k];
  }
  return true;
}

// Whether this CPU runs EightInterior (checked once).
bool HasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

}  // namespace

void ImageToTensor(const cv::Mat& bgr, const RotatedRect& roi,
                   const TensorTransformOptions& options, float* tensor) {
  CHECK_EQ(bgr.type(), CV_8UC3);
  CHECK(!bgr.empty());
  const int width = bgr.cols;
  const int height = bgr.rows;
  // The affine map from tensor coordinates in [0, 1] to image pixels: scale to the rectangle,
  // rotate, move to its centre (MediaPipe's GetRotatedSubRectToRectTransformMatrix).
  const float c = std::cos(roi.rotation);
  const float s = std::sin(roi.rotation);
  const float m00 = roi.width * c, m01 = -roi.height * s;
  const float m10 = roi.width * s, m11 = roi.height * c;
  const float t0 = -0.5f * roi.width * c + 0.5f * roi.height * s + roi.center_x;
  const float t1 = -0.5f * roi.height * c - 0.5f * roi.width * s + roi.center_y;
  const float alpha = (options.range_max - options.range_min) / 255.0f;
  const float beta = options.range_min;
  const bool zero_border = options.border == BorderMode::kZero;
  const int out_w = options.output_width;
  const int out_h = options.output_height;
  const uint8_t* data = bgr.data;
  const size_t step = bgr.step;
  const float inv_out_w = 1.0f / out_w;
  // Bilinear between the four pixel centres around (x, y), BGR → RGB; (fx, fy) are already
  // clamped so that the 2 × 2 neighbourhood lies in the image.
  auto sample = [&](float fx, float fy, int x1_step, size_t y1_step, float* out) {
    const int x0 = static_cast<int>(fx);
    const int y0 = static_cast<int>(fy);
    const float ax = fx - x0;
    const float ay = fy - y0;
    const uint8_t* p00 = data + y0 * step + x0 * 3;
    const uint8_t* p01 = p00 + x1_step;
    const uint8_t* p10 = p00 + y1_step;
    const uint8_t* p11 = p10 + x1_step;
    for (int ch = 0; ch < 3; ++ch) {  // ch counts RGB; the image is BGR.
      const int k = 2 - ch;
      const float top = p00[k] + ax * (p01[k] - p00[k]);
      const float bottom = p10[k] + ax * (p11[k] - p10[k]);
      out[ch] = (top + ay * (bottom - top)) * alpha + beta;
    }
  };
  // One tensor pixel at image position (x, y), anywhere.
  auto pixel = [&](float x, float y, float* out) {
    if (x >= 0.5f && y >= 0.5f && x < width - 0.5f && y < height - 0.5f) {
      sample(x - 0.5f, y - 0.5f, 3, step, out);  // Interior: no clamping needed.
      return;
    }
    // Outside (or not a number, from a degenerate region: never read memory with it).
    if (!std::isfinite(x) || !std::isfinite(y) ||
        (zero_border && (x < 0.0f || x > width || y < 0.0f || y > height))) {
      out[0] = out[1] = out[2] = beta;
      return;
    }
    // Edge: clamp to the outermost pixel centres (replicated border).
    const float fx = std::clamp(x - 0.5f, 0.0f, static_cast<float>(width - 1));
    const float fy = std::clamp(y - 0.5f, 0.0f, static_cast<float>(height - 1));
    const bool last_col = static_cast<int>(fx) >= width - 1;
    const bool last_row = static_cast<int>(fy) >= height - 1;
    sample(fx, fy, last_col ? 0 : 3, last_row ? 0 : step, out);
  };
#if defined(__SSE2__)
  // Four tensor pixels at a time: positions, tests and weights as the scalar code computes them
  // (same operations per lane); a group whose four samples lie in the interior, away from the
  // last two columns (SampleSse2's loads), is sampled without branches, any other group pixel by
  // pixel. This made the 256 × 256 crop, most of a tracking frame's pre/post-processing,
  // several times faster.
  const __m128 alpha_v = _mm_set1_ps(alpha), beta_v = _mm_set1_ps(beta);
  const __m128 m00_v = _mm_set1_ps(m00), m10_v = _mm_set1_ps(m10);
  const __m128 half = _mm_set1_ps(0.5f), inv_out_w_v = _mm_set1_ps(inv_out_w);
  const __m128 x_limit = _mm_set1_ps(width - 1.5f), y_limit = _mm_set1_ps(height - 0.5f);
  const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
#endif
#if defined(VNECT_IMAGE_TO_TENSOR_AVX2)
  const bool avx2 = HasAvx2();
  const CropMap map{m00, m10, inv_out_w, alpha, beta, width, height, data, step};
#endif
  for (int j = 0; j < out_h; ++j) {
    const float v = (j + 0.5f) / out_h;
    const float row_x = m01 * v + t0;
    const float row_y = m11 * v + t1;
    float* out = tensor + static_cast<size_t>(j) * out_w * 3;
    int i = 0;
#if defined(__SSE2__)
    const __m128 row_x_v = _mm_set1_ps(row_x), row_y_v = _mm_set1_ps(row_y);
    for (; i + 4 <= out_w; i += 4, out += 12) {
#if defined(VNECT_IMAGE_TO_TENSOR_AVX2)
      // Eight interior pixels at once where the CPU can; any other group goes on four-wide.
      if (avx2 && i + 8 <= out_w && EightInterior(map, i, row_x, row_y, out)) {
        i += 4;  // The loop's step adds the other four.
        out += 12;
        continue;
      }
#endif
      const __m128 u = _mm_mul_ps(
          _mm_add_ps(_mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(i), lanes)), half), inv_out_w_v);
      const __m128 x = _mm_add_ps(_mm_mul_ps(m00_v, u), row_x_v);
      const __m128 y = _mm_add_ps(_mm_mul_ps(m10_v, u), row_y_v);
      const __m128 inside = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(x, half), _mm_cmplt_ps(x, x_limit)),
                                       _mm_and_ps(_mm_cmpge_ps(y, half), _mm_cmplt_ps(y, y_limit)));
      if (_mm_movemask_ps(inside) != 0xf) {
        alignas(16) float xs[4], ys[4];
        _mm_store_ps(xs, x);
        _mm_store_ps(ys, y);
        for (int k = 0; k < 4; ++k) pixel(xs[k], ys[k], out + 3 * k);
        continue;
      }
      const __m128 fx = _mm_sub_ps(x, half), fy = _mm_sub_ps(y, half);
      const __m128i x0 = _mm_cvttps_epi32(fx), y0 = _mm_cvttps_epi32(fy);
      const __m128 ax = _mm_sub_ps(fx, _mm_cvtepi32_ps(x0));
      const __m128 ay = _mm_sub_ps(fy, _mm_cvtepi32_ps(y0));
      alignas(16) int32_t xi[4], yi[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(xi), x0);
      _mm_store_si128(reinterpret_cast<__m128i*>(yi), y0);
      auto p00 = [&](int k) { return data + yi[k] * step + xi[k] * 3; };
      SampleSse2(p00(0), step, Broadcast<0>(ax), Broadcast<0>(ay), alpha_v, beta_v, out);
      SampleSse2(p00(1), step, Broadcast<1>(ax), Broadcast<1>(ay), alpha_v, beta_v, out + 3);
      SampleSse2(p00(2), step, Broadcast<2>(ax), Broadcast<2>(ay), alpha_v, beta_v, out + 6);
      SampleSse2(p00(3), step, Broadcast<3>(ax), Broadcast<3>(ay), alpha_v, beta_v, out + 9);
    }
#endif
    for (; i < out_w; ++i, out += 3) {
      const float u = (i + 0.5f) * inv_out_w;
      pixel(m00 * u + row_x, m10 * u + row_y, out);  // Image pixels, continuous.
    }
  }
}

}  // namespace vnect::blazepose
