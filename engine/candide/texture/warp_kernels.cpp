// The portable and the SSE2 warp kernels, the table they read, and the choice between them
// and the AVX2 kernel (warp_kernel_avx2.cpp).
#include "candide/texture/warp_kernels.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "candide/texture/warp_run_map.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candide {

using warp_detail::kLaneBits;
using warp_detail::run_map;
using warp_detail::RunMap;

void WarpTable::add_run(const Run& run, const int* x, const int* y) {
  if (run.begin != pixels || run.count < 1) throw std::invalid_argument("WarpTable: runs must follow one another");
  const int r = static_cast<int>(runs.size());
  runs.push_back(run);
  xy.resize(pixels);  // drop the last block's padding, to extend it
  lane_run.resize(pixels);
  for (int j = 0; j < run.count; ++j) {
    const int k = pixels + j;
    if (k % kBlock == 0) block_run.push_back(r);
    xy.push_back(x[j] | (y[j] << 16));
    lane_run.push_back(r - block_run[k / kBlock]);
  }
  pixels += run.count;
  // The padding, copies of the last pixel: to a whole block, and at least 3 pixels (the SSE2
  // kernel reads 4 from any pixel of a run).
  while (xy.size() % kBlock != 0 || xy.size() < size_t(pixels) + 3) {
    xy.push_back(xy[pixels - 1]);
    lane_run.push_back(lane_run[pixels - 1]);
  }
  max_vertex = std::max({max_vertex, run.a, run.b, run.c});
}

const char* warp_isa_name(WarpIsa isa) {
  switch (isa) {
    case WarpIsa::scalar: return "scalar";
    case WarpIsa::sse2: return "sse2";
    case WarpIsa::avx2: return "avx2";
  }
  return "?";
}

bool warp_isa_available(WarpIsa isa) {
  switch (isa) {
    case WarpIsa::scalar: return true;
#if defined(__SSE2__)
    case WarpIsa::sse2: return true;
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    case WarpIsa::avx2: {
      static const bool has = __builtin_cpu_supports("avx2");
      return has;
    }
#endif
    default: return false;
  }
}

WarpIsa best_warp_isa() {
  static const WarpIsa best = warp_isa_available(WarpIsa::avx2)   ? WarpIsa::avx2
                              : warp_isa_available(WarpIsa::sse2) ? WarpIsa::sse2
                                                                  : WarpIsa::scalar;
  return best;
}

namespace {

// The per-pixel definition, one sample at a time. The sums go into four accumulators, pixel
// k into accumulator k mod 4, combined as the vector kernels combine their lanes, so they are
// the vector kernels' sums exactly.
template <WarpOutput kWhat>
WarpSums scalar_kernel(const WarpTable& table, const WarpSource& src, const double* landmarks, float* out,
                       const float* reference) {
  const float xmax = warp_detail::max_x(src), ymax = warp_detail::max_y(src);
  double s[4] = {0, 0, 0, 0}, q[4] = {0, 0, 0, 0}, d[4] = {0, 0, 0, 0};
  for (const WarpTable::Run& r : table.runs) {
    const RunMap m = run_map(r, landmarks);
    const int32_t* XY = table.xy.data() + r.begin;
    for (int j = 0; j < r.count; ++j) {
      const float x = static_cast<float>(XY[j] & 0xFFFF), y = static_cast<float>(XY[j] >> 16);
      float qx = m.ax * x + m.bx * y + m.cx;
      float qy = m.ay * x + m.by * y + m.cy;
      qx = std::min(std::max(qx, 0.0f), xmax);
      qy = std::min(std::max(qy, 0.0f), ymax);
      if (!(qx == qx)) qx = 0;  // NaN: where SSE's max(NaN, 0) puts it
      if (!(qy == qy)) qy = 0;
      const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);  // qx, qy ≥ 0: truncation is floor
      const float fx = qx - static_cast<float>(ix), fy = qy - static_cast<float>(iy);
      const uint8_t* r0 = src.data + size_t(iy) * src.step + size_t(ix);
      const uint8_t* r1 = r0 + src.step;
      const float top = float(r0[0]) + fx * (float(r0[1]) - float(r0[0]));
      const float bottom = float(r1[0]) + fx * (float(r1[1]) - float(r1[0]));
      const float v = top + fy * (bottom - top);
      const int k = r.begin + j;
      if (kWhat != WarpOutput::sums_and_dot) out[k] = v;
      if (kWhat != WarpOutput::samples) {
        s[k & 3] += double(v);
        q[k & 3] += double(v) * double(v);
      }
      if (kWhat == WarpOutput::sums_and_dot) d[k & 3] += double(v) * double(reference[k]);
    }
  }
  // The vector kernels' lanes: (0, 1) and (2, 3) added pairwise, then the two halves.
  auto total = [](const double* a) { return (a[0] + a[2]) + (a[1] + a[3]); };
  return {total(s), total(q), total(d)};
}

#if defined(__SSE2__)
// Four bilinear samples. Every operation is the scalar kernel's, lane by lane and in the
// same order; only the reads of the four corners stay scalar (SSE2 has no gather).
inline __m128 bilinear4(const uint8_t* data, size_t step, __m128 qx, __m128 qy) {
  const __m128i ix = _mm_cvttps_epi32(qx), iy = _mm_cvttps_epi32(qy);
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

inline __m128 lane_mask4(int count) {
  return _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(kLaneBits + 8 - count)));
}

// The first `count` lanes of v into x (the whole vector when the texture goes on past them:
// the lanes beyond belong to later runs, which overwrite them).
inline void store4(float* x, int k, int n, __m128 v, int count) {
  if (k + 4 <= n) return _mm_storeu_ps(x + k, v);
  alignas(16) float t[4];
  _mm_store_ps(t, v);
  std::copy(t, t + count, x + k);
}
inline __m128 load4(const float* x, int k, int n, int count) {
  if (k + 4 <= n) return _mm_loadu_ps(x + k);
  alignas(16) float t[4] = {0, 0, 0, 0};
  std::copy(x + k, x + k + count, t);
  return _mm_load_ps(t);
}

// Lane a of the result is lane (a − c) mod 4 of v: a block of four consecutive pixels from
// pixel k, c = k mod 4, turned so that pixel k′ sits in lane k′ mod 4 (its accumulator).
inline __m128 turn4(__m128 v, int c) {
  switch (c) {
    case 1: return _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 1, 0, 3));
    case 2: return _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 3, 2));
    case 3: return _mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 3, 2, 1));
    default: return v;
  }
}

inline double total(__m128d a, __m128d b) {
  const __m128d s = _mm_add_pd(a, b);
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

template <WarpOutput kWhat>
WarpSums sse2_kernel(const WarpTable& table, const WarpSource& src, const double* landmarks, float* out,
                     const float* reference) {
  const int n = table.pixels;
  const __m128 zero = _mm_setzero_ps();
  const __m128 Xmax = _mm_set1_ps(warp_detail::max_x(src)), Ymax = _mm_set1_ps(warp_detail::max_y(src));
  // Σv, Σv², Σv·r in double, lanes (0, 1) in the first accumulator, (2, 3) in the second,
  // each pixel k in lane k mod 4 (a run's blocks are turned so: turn4); a masked lane adds 0.
  __m128d s0 = _mm_setzero_pd(), s1 = s0, q0 = s0, q1 = s0, d0 = s0, d1 = s0;
  for (const WarpTable::Run& r : table.runs) {
    const RunMap m = run_map(r, landmarks);
    const __m128 Ax = _mm_set1_ps(m.ax), Bx = _mm_set1_ps(m.bx), Cx = _mm_set1_ps(m.cx);
    const __m128 Ay = _mm_set1_ps(m.ay), By = _mm_set1_ps(m.by), Cy = _mm_set1_ps(m.cy);
    const int32_t* XY = table.xy.data() + r.begin;
    for (int j = 0; j < r.count; j += 4) {
      const int k = r.begin + j, count = std::min(4, r.count - j);
      const __m128i xy = _mm_loadu_si128(reinterpret_cast<const __m128i*>(XY + j));
      const __m128 x = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_slli_epi32(xy, 16), 16));
      const __m128 y = _mm_cvtepi32_ps(_mm_srai_epi32(xy, 16));
      __m128 qx = _mm_add_ps(_mm_add_ps(_mm_mul_ps(Ax, x), _mm_mul_ps(Bx, y)), Cx);
      __m128 qy = _mm_add_ps(_mm_add_ps(_mm_mul_ps(Ay, x), _mm_mul_ps(By, y)), Cy);
      qx = _mm_min_ps(_mm_max_ps(qx, zero), Xmax);
      qy = _mm_min_ps(_mm_max_ps(qy, zero), Ymax);
      __m128 v = bilinear4(src.data, src.step, qx, qy);
      if (kWhat != WarpOutput::sums_and_dot) store4(out, k, n, v, count);
      if (kWhat == WarpOutput::samples) continue;
      const __m128 keep = lane_mask4(count);
      v = turn4(_mm_and_ps(v, keep), k & 3);
      const __m128d lo = _mm_cvtps_pd(v), hi = _mm_cvtps_pd(_mm_movehl_ps(v, v));
      s0 = _mm_add_pd(s0, lo);
      s1 = _mm_add_pd(s1, hi);
      q0 = _mm_add_pd(q0, _mm_mul_pd(lo, lo));
      q1 = _mm_add_pd(q1, _mm_mul_pd(hi, hi));
      if (kWhat == WarpOutput::sums_and_dot) {
        const __m128 ref = turn4(_mm_and_ps(load4(reference, k, n, count), keep), k & 3);
        d0 = _mm_add_pd(d0, _mm_mul_pd(lo, _mm_cvtps_pd(ref)));
        d1 = _mm_add_pd(d1, _mm_mul_pd(hi, _mm_cvtps_pd(_mm_movehl_ps(ref, ref))));
      }
    }
  }
  return {total(s0, s1), total(q0, q1), total(d0, d1)};
}
#endif

}  // namespace

WarpSums warp_scalar(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                     const float* reference) {
  switch (what) {
    case WarpOutput::samples: return scalar_kernel<WarpOutput::samples>(table, src, landmarks, x, reference);
    case WarpOutput::samples_and_sums:
      return scalar_kernel<WarpOutput::samples_and_sums>(table, src, landmarks, x, reference);
    case WarpOutput::sums_and_dot: return scalar_kernel<WarpOutput::sums_and_dot>(table, src, landmarks, x, reference);
  }
  return {};
}

#if defined(__SSE2__)
WarpSums warp_sse2(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                   const float* reference) {
  switch (what) {
    case WarpOutput::samples: return sse2_kernel<WarpOutput::samples>(table, src, landmarks, x, reference);
    case WarpOutput::samples_and_sums:
      return sse2_kernel<WarpOutput::samples_and_sums>(table, src, landmarks, x, reference);
    case WarpOutput::sums_and_dot: return sse2_kernel<WarpOutput::sums_and_dot>(table, src, landmarks, x, reference);
  }
  return {};
}
#else
WarpSums warp_sse2(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                   const float* reference) {
  return warp_scalar(table, src, landmarks, what, x, reference);  // never chosen: not available
}
#endif

WarpSums run_warp(WarpIsa isa, const WarpTable& table, const WarpSource& src, const double* landmarks,
                  WarpOutput what, float* x, const float* reference) {
  // The AVX2 kernel addresses pixels with 32-bit offsets.
  const bool small = double(src.step) * src.rows < double(std::numeric_limits<int32_t>::max());
  if (isa == WarpIsa::avx2 && small) return warp_avx2(table, src, landmarks, what, x, reference);
  if (isa != WarpIsa::scalar && warp_isa_available(WarpIsa::sse2)) return warp_sse2(table, src, landmarks, what, x, reference);
  return warp_scalar(table, src, landmarks, what, x, reference);
}

void scale_shift(WarpIsa isa, float* x, int n, float m, float inv) {
  if (isa == WarpIsa::avx2) return scale_shift_avx2(x, n, m, inv);
  int k = 0;
#if defined(__SSE2__)
  if (isa == WarpIsa::sse2) {
    const __m128 M = _mm_set1_ps(m), Inv = _mm_set1_ps(inv);
    for (; k + 4 <= n; k += 4) _mm_storeu_ps(x + k, _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(x + k), M), Inv));
  }
#endif
  for (; k < n; ++k) x[k] = (x[k] - m) * inv;
}

}  // namespace candide
