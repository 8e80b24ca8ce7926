// The warp and one error evaluation, with the per-triangle cv::warpAffine baseline beside
// them in the same run. Run: build/tests/candide_bench --benchmark_filter='Warp|Eval'
#include <benchmark/benchmark.h>

#include "bench_scene.h"
#include "texture/per_triangle_warp.h"
#include "texture/texture_error.h"

using namespace candide;

static void BM_WarpTable(benchmark::State& state) {
  const bench::Scene& s = bench::scene();
  Eigen::VectorXf x(s.image.pixel_count());
  for (auto _ : state) {
    s.image.warp(s.frame, s.points, x.data());
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_WarpTable);

static void BM_WarpPerTriangleBaseline(benchmark::State& state) {
  const bench::Scene& s = bench::scene();
  PerTriangleWarp naive(s.model, s.image);
  cv::Mat out;
  for (auto _ : state) {
    naive.warp(s.frame, s.points, out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_WarpPerTriangleBaseline);

static void BM_EvaluationEq4(benchmark::State& state) {
  bench::Scene& s = bench::scene();
  TextureError e(s.basis, s.image, s.pca);
  e.set_kind(ErrorKind::pca);
  e.set_frame(s.frame);
  for (auto _ : state) benchmark::DoNotOptimize(e(s.b));
  state.counters["modes"] = s.pca.mode_count();
}
BENCHMARK(BM_EvaluationEq4);

static void BM_EvaluationEq7(benchmark::State& state) {
  bench::Scene& s = bench::scene();
  TextureError e(s.basis, s.image, s.pca);
  e.set_kind(ErrorKind::previous);
  e.set_frame(s.frame);
  for (auto _ : state) benchmark::DoNotOptimize(e(s.b));
}
BENCHMARK(BM_EvaluationEq7);

// The sampling alone (no photometric normalisation), to see where a warp's time goes.
static void BM_WarpSampleOnly(benchmark::State& state) {
  const bench::Scene& s = bench::scene();
  Eigen::VectorXf x(s.image.pixel_count());
  for (auto _ : state) {
    s.image.sample(s.frame, s.points, x.data());
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["pixels"] = s.image.pixel_count();
}
BENCHMARK(BM_WarpSampleOnly);
