#pragma once
// Shared by the warp kernels (warp_kernels*.cpp): one run's map from destination pixel to
// source position on the current vertices, and the lane masks. Computed in double and
// rounded to float the same way in every kernel, so the kernels' samples agree bit for bit.
#include "candide/texture/warp_kernels.h"

namespace candide::warp_detail {

// q = Σ_i w_i(x, y) · p_i  =  (ax·x + bx·y + cx,  ay·x + by·y + cy)
struct RunMap {
  float ax, bx, cx, ay, by, cy;
};

inline RunMap run_map(const WarpTable::Run& r, const double* landmarks) {
  const double* pa = landmarks + 2 * r.a;
  const double* pb = landmarks + 2 * r.b;
  const double* pc = landmarks + 2 * r.c;
  const auto& w = r.w;
  return {float(w[0][0] * pa[0] + w[1][0] * pb[0] + w[2][0] * pc[0]),
          float(w[0][1] * pa[0] + w[1][1] * pb[0] + w[2][1] * pc[0]),
          float(w[0][2] * pa[0] + w[1][2] * pb[0] + w[2][2] * pc[0]),
          float(w[0][0] * pa[1] + w[1][0] * pb[1] + w[2][0] * pc[1]),
          float(w[0][1] * pa[1] + w[1][1] * pb[1] + w[2][1] * pc[1]),
          float(w[0][2] * pa[1] + w[1][2] * pb[1] + w[2][2] * pc[1])};
}

// Samples are clamped to [0, cols − 1 − 1e-3] × [0, rows − 1 − 1e-3] (the border replicated),
// so a fit near the edge still has a defined texture and the 2×2 neighbourhood is inside.
inline float max_x(const WarpSource& s) { return static_cast<float>(s.cols - 1) - 1e-3f; }
inline float max_y(const WarpSource& s) { return static_cast<float>(s.rows - 1) - 1e-3f; }

// bits + 8 − count: `count` all-ones words then zeros (a lane mask for the first lanes).
alignas(32) inline constexpr int32_t kLaneBits[16] = {-1, -1, -1, -1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0};

}  // namespace candide::warp_detail
