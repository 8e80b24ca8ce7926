// The AVX2 warp kernel: eight consecutive pixels per vector whatever runs they lie in
// (positions, per-lane maps, interpolation, sums), the four corners of each bilinear sample
// read with scalar loads. Compiled for AVX2 function by function (target attribute), never
// for the whole file, so the program stays baseline x86-64 and runs this only where
// best_warp_isa() found AVX2. FMA is deliberately not enabled: the products and sums are
// rounded one by one, as in the SSE2 and scalar kernels, so all three agree bit for bit.
#include <algorithm>
#include <cstring>
#include <vector>

#include "candide/texture/warp_kernels.h"
#include "candide/texture/warp_run_map.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CANDIDE_WARP_AVX2 1
#include <immintrin.h>
#define AVX2_FN __attribute__((target("avx2")))
#define AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline
#endif

namespace candide {

#if defined(CANDIDE_WARP_AVX2)
namespace {

using warp_detail::kLaneBits;

AVX2_INLINE __m256i lane_mask8(int count) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kLaneBits + 8 - count));
}

AVX2_INLINE double total(__m256d a) {
  const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(a), _mm256_extractf128_pd(a, 1));
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

// The 2×2 neighbourhoods of eight pixels (byte offsets of their top-left corners), one per
// 32-bit lane: top-left, top-right, bottom-left, bottom-right from the low byte up. Read as
// two 16-bit words per pixel with scalar loads: on the machine this was tuned on (AMD EPYC)
// that beat two vpgatherdd of the same words by about 8 % of the whole warp.
AVX2_INLINE __m256i neighbourhoods(const uint8_t* data, size_t step, __m256i offset) {
  alignas(32) uint32_t at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), offset);
  auto pair = [data, step, &at](int i) {
    uint16_t top, bottom;
    std::memcpy(&top, data + at[i], 2);
    std::memcpy(&bottom, data + at[i] + step, 2);
    return static_cast<int>(uint32_t(top) | (uint32_t(bottom) << 16));
  };
  __m128i lo = _mm_cvtsi32_si128(pair(0)), hi = _mm_cvtsi32_si128(pair(4));
  lo = _mm_insert_epi32(lo, pair(1), 1);
  hi = _mm_insert_epi32(hi, pair(5), 1);
  lo = _mm_insert_epi32(lo, pair(2), 2);
  hi = _mm_insert_epi32(hi, pair(6), 2);
  lo = _mm_insert_epi32(lo, pair(3), 3);
  hi = _mm_insert_epi32(hi, pair(7), 3);
  return _mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1);
}

template <WarpOutput kWhat>
AVX2_FN WarpSums avx2_kernel(const WarpTable& table, const WarpSource& src, const double* landmarks, float* out,
                             const float* reference) {
  const int n = table.pixels, runs = static_cast<int>(table.runs.size());
  // Every run's map (run_map(), the same floats as the other kernels), one row per
  // coefficient, so that a block loads the maps of the eight runs from its first pixel's on
  // and gives each lane its own run's (the rows are padded for that load).
  thread_local std::vector<float> maps;
  const int stride = runs + WarpTable::kBlock;
  maps.resize(6 * size_t(stride));
  float* ax = maps.data();
  float *bx = ax + stride, *cx = bx + stride, *ay = cx + stride, *by = ay + stride, *cy = by + stride;
  for (int r = 0; r < runs; ++r) {
    const warp_detail::RunMap m = warp_detail::run_map(table.runs[r], landmarks);
    ax[r] = m.ax, bx[r] = m.bx, cx[r] = m.cx, ay[r] = m.ay, by[r] = m.by, cy[r] = m.cy;
  }
  const __m256 zero = _mm256_setzero_ps();
  const __m256 Xmax = _mm256_set1_ps(warp_detail::max_x(src)), Ymax = _mm256_set1_ps(warp_detail::max_y(src));
  const __m256i Step = _mm256_set1_epi32(static_cast<int>(src.step)), Byte = _mm256_set1_epi32(0xFF);
  // Σv, Σv², Σv·r in double; the four lanes are accumulators 0–3 (pixel k into k mod 4), each
  // 8-pixel block adding its first four pixels, then its last four.
  __m256d S = _mm256_setzero_pd(), Q = S, D = S;
  for (int k = 0; k < n; k += WarpTable::kBlock) {
    const int count = std::min(8, n - k), first = table.block_run[k / WarpTable::kBlock];
    const __m256i lane = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(table.lane_run.data() + k));
    const __m256 Ax = _mm256_permutevar8x32_ps(_mm256_loadu_ps(ax + first), lane);
    const __m256 Bx = _mm256_permutevar8x32_ps(_mm256_loadu_ps(bx + first), lane);
    const __m256 Cx = _mm256_permutevar8x32_ps(_mm256_loadu_ps(cx + first), lane);
    const __m256 Ay = _mm256_permutevar8x32_ps(_mm256_loadu_ps(ay + first), lane);
    const __m256 By = _mm256_permutevar8x32_ps(_mm256_loadu_ps(by + first), lane);
    const __m256 Cy = _mm256_permutevar8x32_ps(_mm256_loadu_ps(cy + first), lane);
    const __m256i xy = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(table.xy.data() + k));
    const __m256 x = _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(xy, 16), 16));
    const __m256 y = _mm256_cvtepi32_ps(_mm256_srai_epi32(xy, 16));
    __m256 qx = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(Ax, x), _mm256_mul_ps(Bx, y)), Cx);
    __m256 qy = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(Ay, x), _mm256_mul_ps(By, y)), Cy);
    qx = _mm256_min_ps(_mm256_max_ps(qx, zero), Xmax);  // max(NaN, 0) is 0
    qy = _mm256_min_ps(_mm256_max_ps(qy, zero), Ymax);
    const __m256i ix = _mm256_cvttps_epi32(qx), iy = _mm256_cvttps_epi32(qy);  // ≥ 0: truncation is floor
    const __m256 fx = _mm256_sub_ps(qx, _mm256_cvtepi32_ps(ix)), fy = _mm256_sub_ps(qy, _mm256_cvtepi32_ps(iy));
    const __m256i offset = _mm256_add_epi32(_mm256_mullo_epi32(iy, Step), ix);
    const __m256i corners = neighbourhoods(src.data, src.step, offset);
    const __m256 r00 = _mm256_cvtepi32_ps(_mm256_and_si256(corners, Byte));
    const __m256 r01 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(corners, 8), Byte));
    const __m256 r10 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(corners, 16), Byte));
    const __m256 r11 = _mm256_cvtepi32_ps(_mm256_srli_epi32(corners, 24));
    const __m256 t = _mm256_add_ps(r00, _mm256_mul_ps(fx, _mm256_sub_ps(r01, r00)));
    const __m256 b = _mm256_add_ps(r10, _mm256_mul_ps(fx, _mm256_sub_ps(r11, r10)));
    __m256 v = _mm256_add_ps(t, _mm256_mul_ps(fy, _mm256_sub_ps(b, t)));
    const __m256i keep = lane_mask8(count);
    if (kWhat != WarpOutput::sums_and_dot) {
      if (count == 8)
        _mm256_storeu_ps(out + k, v);
      else  // the texture's last block must not write past its end
        _mm256_maskstore_ps(out + k, keep, v);
    }
    if (kWhat == WarpOutput::samples) continue;
    v = _mm256_and_ps(v, _mm256_castsi256_ps(keep));
    const __m256d lo = _mm256_cvtps_pd(_mm256_castps256_ps128(v)), hi = _mm256_cvtps_pd(_mm256_extractf128_ps(v, 1));
    S = _mm256_add_pd(S, lo);
    Q = _mm256_add_pd(Q, _mm256_mul_pd(lo, lo));
    S = _mm256_add_pd(S, hi);
    Q = _mm256_add_pd(Q, _mm256_mul_pd(hi, hi));
    if (kWhat == WarpOutput::sums_and_dot) {
      const __m256 ref = count == 8 ? _mm256_loadu_ps(reference + k) : _mm256_maskload_ps(reference + k, keep);
      D = _mm256_add_pd(D, _mm256_mul_pd(lo, _mm256_cvtps_pd(_mm256_castps256_ps128(ref))));
      D = _mm256_add_pd(D, _mm256_mul_pd(hi, _mm256_cvtps_pd(_mm256_extractf128_ps(ref, 1))));
    }
  }
  return {total(S), total(Q), total(D)};
}

}  // namespace

WarpSums warp_avx2(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                   const float* reference) {
  switch (what) {
    case WarpOutput::samples: return avx2_kernel<WarpOutput::samples>(table, src, landmarks, x, reference);
    case WarpOutput::samples_and_sums:
      return avx2_kernel<WarpOutput::samples_and_sums>(table, src, landmarks, x, reference);
    case WarpOutput::sums_and_dot: return avx2_kernel<WarpOutput::sums_and_dot>(table, src, landmarks, x, reference);
  }
  return {};
}

AVX2_FN void scale_shift_avx2(float* x, int n, float m, float inv) {
  const __m256 M = _mm256_set1_ps(m), Inv = _mm256_set1_ps(inv);
  int k = 0;
  for (; k + 8 <= n; k += 8) _mm256_storeu_ps(x + k, _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(x + k), M), Inv));
  for (; k < n; ++k) x[k] = (x[k] - m) * inv;
}

#else  // not x86-64: never available, never chosen

WarpSums warp_avx2(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                   const float* reference) {
  return warp_sse2(table, src, landmarks, what, x, reference);
}
void scale_shift_avx2(float* x, int n, float m, float inv) { scale_shift(WarpIsa::sse2, x, n, m, inv); }

#endif

}  // namespace candide
