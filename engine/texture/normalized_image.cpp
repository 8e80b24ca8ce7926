#include "texture/normalized_image.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <tuple>

#include "util/input_error.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candide {

NormalizedImage::NormalizedImage(const Model& model, TextureSettings settings) : settings_(settings) {
  if (settings_.width < 4 || settings_.height < 4 || settings_.width > 4096 || settings_.height > 4096)
    throw InputError("The normalised image must be between 4×4 and 4096×4096 pixels.");
  const int n = model.vertex_count();
  // Extent of the vertices that belong to triangles (unused ones would only waste pixels).
  std::vector<bool> used(n, false);
  for (const auto& t : model.triangles)
    for (int v : t) used[v] = true;
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (int i = 0; i < n; ++i) {
    if (!used[i]) continue;
    xmin = std::min(xmin, model.mean[3 * i]);
    xmax = std::max(xmax, model.mean[3 * i]);
    ymin = std::min(ymin, model.mean[3 * i + 1]);
    ymax = std::max(ymax, model.mean[3 * i + 1]);
  }
  // Fill the W×H frame on both axes (a non-uniform scale): the destination is a reference
  // geometry, not a photo, so stretching costs nothing and uses every pixel.
  const double W = settings_.width, H = settings_.height;
  const double sx = (W - 1) / (xmax - xmin), sy = (H - 1) / (ymax - ymin);
  frontal_.resize(2, n);
  for (int i = 0; i < n; ++i) {
    frontal_(0, i) = (model.mean[3 * i] - xmin) * sx;
    frontal_(1, i) = (ymax - model.mean[3 * i + 1]) * sy;  // image rows grow down
  }
  // For each pixel centre, the covering triangle; where triangles overlap (eyeballs behind
  // lids) the one nearest the viewer at that point wins, as a z-buffer would decide.
  for (int y = 0; y < settings_.height; ++y) {
    for (int x = 0; x < settings_.width; ++x) {
      double best_z = -std::numeric_limits<double>::infinity();
      Pixel best{};
      bool found = false;
      for (const auto& t : model.triangles) {
        const Eigen::Vector2d A = frontal_.col(t[0]), B = frontal_.col(t[1]), C = frontal_.col(t[2]);
        const double det = (B.x() - A.x()) * (C.y() - A.y()) - (C.x() - A.x()) * (B.y() - A.y());
        if (std::abs(det) < 1e-12) continue;
        const double wb = ((x - A.x()) * (C.y() - A.y()) - (C.x() - A.x()) * (y - A.y())) / det;
        const double wc = ((B.x() - A.x()) * (y - A.y()) - (x - A.x()) * (B.y() - A.y())) / det;
        const double wa = 1 - wb - wc;
        const double eps = -1e-9;  // pixel centres on a shared edge belong to one of the two
        if (wa < eps || wb < eps || wc < eps) continue;
        const double z = wa * model.mean[3 * t[0] + 2] + wb * model.mean[3 * t[1] + 2] + wc * model.mean[3 * t[2] + 2];
        if (z > best_z) {
          best_z = z;
          best = Pixel{x, y, t[0], t[1], t[2], float(wa), float(wb), float(wc)};
          found = true;
        }
      }
      if (found) pixels_.push_back(best);
    }
  }
  // Group by triangle (stable, so each run stays in raster order) and derive, per triangle,
  // the affine map from pixel coordinates to barycentric weights.
  std::stable_sort(pixels_.begin(), pixels_.end(), [](const Pixel& p, const Pixel& q) {
    return std::tie(p.a, p.b, p.c) < std::tie(q.a, q.b, q.c);
  });
  for (int k = 0; k < pixel_count();) {
    Run run{k, k, pixels_[k].a, pixels_[k].b, pixels_[k].c, {}, {}, {}};
    while (run.end < pixel_count() && pixels_[run.end].a == run.a && pixels_[run.end].b == run.b &&
           pixels_[run.end].c == run.c)
      ++run.end;
    const Eigen::Vector2d A = frontal_.col(run.a), B = frontal_.col(run.b), C = frontal_.col(run.c);
    Eigen::Matrix3d T;  // columns: the vertices in homogeneous pixel coordinates
    T << A.x(), B.x(), C.x(), A.y(), B.y(), C.y(), 1, 1, 1;
    const Eigen::Matrix3d to_weights = T.inverse();  // weights = to_weights · (x, y, 1)
    for (int i = 0; i < 3; ++i) {
      run.wx[i] = float(to_weights(i, 0));
      run.wy[i] = float(to_weights(i, 1));
      run.w1[i] = float(to_weights(i, 2));
    }
    runs_.push_back(run);
    k = run.end;
  }
  for (const auto& p : pixels_) {
    px_.push_back(float(p.x));
    py_.push_back(float(p.y));
  }
}

namespace {

#if defined(__SSE2__)
// Four bilinear samples at once. Every operation is the scalar path's, lane by lane and in
// the same order (no fused multiply-add), so both give the same floats; the gain is doing
// the coordinates, the weights and the interpolation four pixels per instruction, with only
// the reads of the four corners left scalar (SSE2 has no gather).
__attribute__((always_inline)) inline __m128 bilinear4(const uint8_t* data, size_t step, __m128 qx, __m128 qy) {
  const __m128i ix = _mm_cvttps_epi32(qx), iy = _mm_cvttps_epi32(qy);  // qx, qy ≥ 0: truncation is floor
  const __m128 fx = _mm_sub_ps(qx, _mm_cvtepi32_ps(ix)), fy = _mm_sub_ps(qy, _mm_cvtepi32_ps(iy));
  alignas(16) int32_t X[4], Y[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(X), ix);
  _mm_store_si128(reinterpret_cast<__m128i*>(Y), iy);
  // Per pixel two 16-bit words: its top-left and top-right bytes, its bottom-left and
  // bottom-right bytes (x86 reads unaligned 16-bit words at no cost).
  auto word = [](const uint8_t* p) {
    uint16_t w;
    std::memcpy(&w, p, 2);
    return int(w);
  };
  const uint8_t* p0 = data + size_t(Y[0]) * step + size_t(X[0]);
  const uint8_t* p1 = data + size_t(Y[1]) * step + size_t(X[1]);
  const uint8_t* p2 = data + size_t(Y[2]) * step + size_t(X[2]);
  const uint8_t* p3 = data + size_t(Y[3]) * step + size_t(X[3]);
  __m128i v = _mm_cvtsi32_si128(word(p0));
  v = _mm_insert_epi16(v, word(p0 + step), 1);
  v = _mm_insert_epi16(v, word(p1), 2);
  v = _mm_insert_epi16(v, word(p1 + step), 3);
  v = _mm_insert_epi16(v, word(p2), 4);
  v = _mm_insert_epi16(v, word(p2 + step), 5);
  v = _mm_insert_epi16(v, word(p3), 6);
  v = _mm_insert_epi16(v, word(p3 + step), 7);
  // Transpose the 4×4 bytes from pixel-major to corner-major.
  const __m128i t1 = _mm_unpacklo_epi8(v, _mm_srli_si128(v, 8));
  const __m128i t2 = _mm_unpacklo_epi8(t1, _mm_srli_si128(t1, 8));
  const __m128i zero = _mm_setzero_si128();
  const __m128i top16 = _mm_unpacklo_epi8(t2, zero), bottom16 = _mm_unpackhi_epi8(t2, zero);
  const __m128 r00 = _mm_cvtepi32_ps(_mm_unpacklo_epi16(top16, zero));
  const __m128 r01 = _mm_cvtepi32_ps(_mm_unpackhi_epi16(top16, zero));
  const __m128 r10 = _mm_cvtepi32_ps(_mm_unpacklo_epi16(bottom16, zero));
  const __m128 r11 = _mm_cvtepi32_ps(_mm_unpackhi_epi16(bottom16, zero));
  const __m128 top = _mm_add_ps(r00, _mm_mul_ps(fx, _mm_sub_ps(r01, r00)));
  const __m128 bottom = _mm_add_ps(r10, _mm_mul_ps(fx, _mm_sub_ps(r11, r10)));
  return _mm_add_ps(top, _mm_mul_ps(fy, _mm_sub_ps(bottom, top)));
}

// The first `count` lanes of a block: kept, stored, loaded (the others zero).
inline __m128 keep_lanes(__m128 v, int count) {
  static const int32_t bits[8] = {-1, -1, -1, -1, 0, 0, 0, 0};
  return _mm_and_ps(v, _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(bits + 4 - count))));
}
inline void store_lanes(float* x, __m128 v, int count) {
  if (count == 4) return _mm_storeu_ps(x, v);
  alignas(16) float t[4];
  _mm_store_ps(t, v);
  std::copy(t, t + count, x);
}
inline __m128 load_lanes(const float* x, int count) {
  if (count == 4) return _mm_loadu_ps(x);
  alignas(16) float t[4] = {0, 0, 0, 0};
  std::copy(x, x + count, t);
  return _mm_load_ps(t);
}

// Σv and Σv² (and Σv·ref) of four samples, in double, two lanes per accumulator.
struct Sums4 {
  __m128d s0 = _mm_setzero_pd(), s1 = _mm_setzero_pd(), q0 = _mm_setzero_pd(), q1 = _mm_setzero_pd();
  __m128d d0 = _mm_setzero_pd(), d1 = _mm_setzero_pd();
  void add(__m128 v) {
    const __m128d lo = _mm_cvtps_pd(v), hi = _mm_cvtps_pd(_mm_movehl_ps(v, v));
    s0 = _mm_add_pd(s0, lo);
    s1 = _mm_add_pd(s1, hi);
    q0 = _mm_add_pd(q0, _mm_mul_pd(lo, lo));
    q1 = _mm_add_pd(q1, _mm_mul_pd(hi, hi));
  }
  void add(__m128 v, __m128 r) {
    add(v);
    d0 = _mm_add_pd(d0, _mm_mul_pd(_mm_cvtps_pd(v), _mm_cvtps_pd(r)));
    d1 = _mm_add_pd(d1, _mm_mul_pd(_mm_cvtps_pd(_mm_movehl_ps(v, v)), _mm_cvtps_pd(_mm_movehl_ps(r, r))));
  }
  static double total(__m128d a, __m128d b) {
    const __m128d s = _mm_add_pd(a, b);
    return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
  }
};
#endif

}  // namespace

template <typename Block, typename Single>
void NormalizedImage::for_each_sample(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, Block&& per_block,
                                      Single&& per_sample) const {
  CV_Assert(gray.type() == CV_8UC1 && gray.cols >= 2 && gray.rows >= 2);
  const float xmax = static_cast<float>(gray.cols - 1) - 1e-3f, ymax = static_cast<float>(gray.rows - 1) - 1e-3f;
  const size_t step = gray.step[0];
  const uint8_t* data = gray.data;
  const float* PX = px_.data();
  const float* PY = py_.data();
  for (const Run& r : runs_) {
    // q = Σ_k w_k(x, y) · p_k  =  (ax·x + bx·y + cx,  ay·x + by·y + cy)
    const double* pa = &landmarks(0, r.a);
    const double* pb = &landmarks(0, r.b);
    const double* pc = &landmarks(0, r.c);
    const float ax = float(r.wx[0] * pa[0] + r.wx[1] * pb[0] + r.wx[2] * pc[0]);
    const float bx = float(r.wy[0] * pa[0] + r.wy[1] * pb[0] + r.wy[2] * pc[0]);
    const float cx = float(r.w1[0] * pa[0] + r.w1[1] * pb[0] + r.w1[2] * pc[0]);
    const float ay = float(r.wx[0] * pa[1] + r.wx[1] * pb[1] + r.wx[2] * pc[1]);
    const float by = float(r.wy[0] * pa[1] + r.wy[1] * pb[1] + r.wy[2] * pc[1]);
    const float cy = float(r.w1[0] * pa[1] + r.w1[1] * pb[1] + r.w1[2] * pc[1]);
    int k = r.begin;
#if defined(__SSE2__)
    const __m128 Ax = _mm_set1_ps(ax), Bx = _mm_set1_ps(bx), Cx = _mm_set1_ps(cx);
    const __m128 Ay = _mm_set1_ps(ay), By = _mm_set1_ps(by), Cy = _mm_set1_ps(cy);
    const __m128 zero = _mm_setzero_ps(), Xmax = _mm_set1_ps(xmax), Ymax = _mm_set1_ps(ymax);
    for (; k < r.end; k += 4) {
      // A run's last block may have fewer than four pixels: its spare lanes repeat the last
      // pixel (a valid position) and the callback ignores them.
      const int count = std::min(4, r.end - k);
      __m128 x, y;
      if (count == 4) {
        x = _mm_loadu_ps(PX + k);
        y = _mm_loadu_ps(PY + k);
      } else {
        const int k1 = k + std::min(1, count - 1), k2 = k + std::min(2, count - 1);
        x = _mm_set_ps(PX[k2], PX[k2], PX[k1], PX[k]);
        y = _mm_set_ps(PY[k2], PY[k2], PY[k1], PY[k]);
      }
      __m128 qx = _mm_add_ps(_mm_add_ps(_mm_mul_ps(Ax, x), _mm_mul_ps(Bx, y)), Cx);
      __m128 qy = _mm_add_ps(_mm_add_ps(_mm_mul_ps(Ay, x), _mm_mul_ps(By, y)), Cy);
      qx = _mm_min_ps(_mm_max_ps(qx, zero), Xmax);
      qy = _mm_min_ps(_mm_max_ps(qy, zero), Ymax);
      per_block(k, count, bilinear4(data, step, qx, qy));
    }
#endif
    for (; k < r.end; ++k) {
      float qx = ax * PX[k] + bx * PY[k] + cx;
      float qy = ay * PX[k] + by * PY[k] + cy;
      // Outside the frame: clamp to the border (replicate), so a fit near the edge still
      // has a defined texture; a fit far outside is judged by the tracker, not here.
      qx = std::min(std::max(qx, 0.0f), xmax);
      qy = std::min(std::max(qy, 0.0f), ymax);
      const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);
      const float fx = qx - ix, fy = qy - iy;
      const uint8_t* r0 = data + iy * step + ix;
      const uint8_t* r1 = r0 + step;
      const float top = r0[0] + fx * (r0[1] - r0[0]);
      const float bottom = r1[0] + fx * (r1[1] - r1[0]);
      per_sample(k, top + fy * (bottom - top));
    }
  }
}

void NormalizedImage::sample(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const {
#if defined(__SSE2__)
  auto block = [x](int k, int count, __m128 v) { store_lanes(x + k, v, count); };
#else
  auto block = [](int, int, float) {};
#endif
  for_each_sample(gray, landmarks, block, [x](int k, float v) { x[k] = v; });
}

NormalizedImage::SampleSums NormalizedImage::sample_sums(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks,
                                                         const float* reference) const {
  // Float accumulators per triangle run would lose little, but the sums of ~1300 values up
  // to 255² need more than float's 24 bits to stay exact enough for a difference of norms.
  double sum = 0, sum_sq = 0, dot = 0;
#if defined(__SSE2__)
  Sums4 sums;
  auto block = [&](int k, int count, __m128 v) { sums.add(keep_lanes(v, count), load_lanes(reference + k, count)); };
#else
  auto block = [](int, int, float) {};
#endif
  for_each_sample(gray, landmarks, block, [&](int k, float v) {
    sum += v;
    sum_sq += double(v) * v;
    dot += double(v) * reference[k];
  });
#if defined(__SSE2__)
  sum += Sums4::total(sums.s0, sums.s1);
  sum_sq += Sums4::total(sums.q0, sums.q1);
  dot += Sums4::total(sums.d0, sums.d1);
#endif
  return {sum, sum_sq, dot};
}

bool NormalizedImage::normalize(float* x, int n) {
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) sum += x[k];
  const double mean = sum / n;
  for (int k = 0; k < n; ++k) sum2 += (x[k] - mean) * (x[k] - mean);
  const double var = sum2 / n;
  if (!(var > 1e-6)) {  // flat (or NaN): no texture to compare
    std::fill(x, x + n, 0.0f);
    return false;
  }
  const float inv = static_cast<float>(1.0 / std::sqrt(var)), m = static_cast<float>(mean);
  for (int k = 0; k < n; ++k) x[k] = (x[k] - m) * inv;
  return true;
}

bool NormalizedImage::warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const {
  if (!settings_.photometric_normalization) {
    sample(gray, landmarks, x);
    return true;  // without normalisation a flat texture is still a texture
  }
  // The mean and variance are summed while sampling (in double, as normalize() does), so
  // the normalisation costs one pass over x instead of three.
  const int n = pixel_count();
  double sum = 0, sum_sq = 0;
#if defined(__SSE2__)
  Sums4 sums;
  auto block = [&](int k, int count, __m128 v) {
    store_lanes(x + k, v, count);
    sums.add(keep_lanes(v, count));
  };
#else
  auto block = [](int, int, float) {};
#endif
  for_each_sample(gray, landmarks, block, [&](int k, float v) {
    x[k] = v;
    sum += v;
    sum_sq += double(v) * v;
  });
#if defined(__SSE2__)
  sum += Sums4::total(sums.s0, sums.s1);
  sum_sq += Sums4::total(sums.q0, sums.q1);
#endif
  const double mean = sum / n, var = sum_sq / n - mean * mean;
  if (!(var > 1e-6)) {  // flat (or NaN): no texture to compare
    std::fill(x, x + n, 0.0f);
    return false;
  }
  const float inv = static_cast<float>(1.0 / std::sqrt(var)), m = static_cast<float>(mean);
  int k = 0;
#if defined(__SSE2__)
  const __m128 M = _mm_set1_ps(m), Inv = _mm_set1_ps(inv);
  for (; k + 4 <= n; k += 4) _mm_storeu_ps(x + k, _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(x + k), M), Inv));
#endif
  for (; k < n; ++k) x[k] = (x[k] - m) * inv;
  return true;
}

bool NormalizedImage::warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, Eigen::VectorXf& x) const {
  x.resize(pixel_count());
  return warp(gray, landmarks, x.data());
}

cv::Mat NormalizedImage::to_image(const Eigen::VectorXf& x) const {
  cv::Mat img(settings_.height, settings_.width, CV_32F, cv::Scalar(0));
  for (int k = 0; k < pixel_count() && k < x.size(); ++k) img.at<float>(pixels_[k].y, pixels_[k].x) = x[k];
  return img;
}

}  // namespace candide
