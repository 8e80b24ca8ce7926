#pragma once
// The inner loop of the geometric-normalisation warp (NormalizedImage, paper §2.2), once per
// instruction set: portable scalar code, SSE2 (every x86-64), and AVX2, chosen at run time
// with __builtin_cpu_supports so the build itself stays baseline x86-64.
//
// All three give the same floats, bit for bit: the same operations in the same order (no
// fused multiply-add, which AVX2 machines have but would round differently), and the sums
// accumulated in double in the same order (four accumulators, pixel k into accumulator k mod 4
// in increasing k, combined as (0 + 2) + (1 + 3)). A fit tracked on a machine without AVX2 is
// therefore the fit tracked with it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace candide {

enum class WarpIsa { scalar, sse2, avx2 };

const char* warp_isa_name(WarpIsa isa);
bool warp_isa_available(WarpIsa isa);  // compiled in and supported by this CPU
WarpIsa best_warp_isa();               // the fastest available one (decided once)

// The warp's precomputed table: mask pixels grouped by covering triangle ("runs"). Within a
// triangle the barycentric weights are an affine function of the destination pixel (x, y),
// so each warp composes that map with the triangle's current vertices into
// q = (ax·x + bx·y + cx, ay·x + by·y + cy) once per run, and a pixel costs four products.
// Runs are short (144 of them for 1306 pixels, most under 8), so the pixels are stored one
// after the other, not padded per run: a block of kBlock pixels may span several runs, and
// takes each lane's map from its run (block_run, lane_run), so no lane is wasted on padding.
struct WarpTable {
  struct Run {
    int begin;      // first pixel (index into the texture vector and into xy)
    int count;      // pixels in the run
    int a, b, c;    // the triangle's vertices
    float w[3][4];  // weight_i = w[i][0]·x + w[i][1]·y + w[i][2]  (w[i][3] = 0 pads a vector)
  };
  // Each pixel's centre packed in 32 bits, x in the low and y in the high half (both < 4096):
  // half the bytes of two float arrays, which keeps the table, the texture and the part of
  // the frame under the face in the first-level cache together. Padded to a whole block with
  // copies of the last pixel, so every block loads whole vectors and the spare lanes sample a
  // valid position (their values are discarded).
  static constexpr int kBlock = 8;
  std::vector<Run> runs;
  std::vector<int32_t> xy;
  // Per block of kBlock pixels: the run of its first pixel, and per lane the run of that
  // lane's pixel minus it (< kBlock, since a block's pixels lie in at most kBlock runs).
  std::vector<int32_t> block_run, lane_run;
  int pixels = 0;        // texture length
  int max_vertex = -1;   // the largest vertex index a run uses

  // Appends a run (its begin must be `pixels`); x, y: the run's pixel centres.
  void add_run(const Run& run, const int* x, const int* y);
};

// An 8-bit grey image, as the kernels read it: rows of `cols` bytes `step` bytes apart.
struct WarpSource {
  const uint8_t* data;
  size_t step;
  int cols, rows;  // both ≥ 2
};

// What a warp produces: the samples (x, pixels floats) and/or Σs, Σs² and Σs·reference.
enum class WarpOutput { samples, samples_and_sums, sums_and_dot };

struct WarpSums {
  double sum = 0, sum_sq = 0, dot = 0;
};

// landmarks: the projected vertices, column-major 2×n doubles (x0, y0, x1, y1, …), n > max_vertex.
// x is written for `samples…`; reference (pixels floats) is read for `sums_and_dot`.
WarpSums warp_scalar(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                     const float* reference);
WarpSums warp_sse2(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                   const float* reference);
WarpSums warp_avx2(const WarpTable& table, const WarpSource& src, const double* landmarks, WarpOutput what, float* x,
                   const float* reference);

// Dispatch to `isa` (which must be available).
WarpSums run_warp(WarpIsa isa, const WarpTable& table, const WarpSource& src, const double* landmarks,
                  WarpOutput what, float* x, const float* reference);

// (x − m)·inv for the n floats of x, the normalisation's second pass, vectorised per `isa`.
void scale_shift(WarpIsa isa, float* x, int n, float m, float inv);
void scale_shift_avx2(float* x, int n, float m, float inv);

}  // namespace candide
