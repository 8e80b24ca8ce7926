// The warp and one error evaluation on the real scene, with the per-triangle cv::warpAffine
// baseline beside them in the same run. `candide bench` measures the same with its own
// harness; this is for Google Benchmark's tooling (comparisons, repetitions, counters).
// Run: build/tests/candide_bench --benchmark_filter='Warp|Eval'
#include <benchmark/benchmark.h>

#include "bench_scene.h"
#include "candide/texture/per_triangle_warp.h"
#include "candide/texture/texture_error.h"

using namespace candide;

static void BM_WarpTable(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  const Eigen::Matrix2Xd points = s.probe_points();
  Eigen::VectorXf x(s.models.image.pixel_count());
  for (auto _ : state) {
    s.models.image.warp(s.probe_frame(), points, x.data());
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_WarpTable);

static void BM_WarpPerTriangleBaseline(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  const Eigen::Matrix2Xd points = s.probe_points();
  PerTriangleWarp naive(s.model, s.models.image);
  cv::Mat out;
  for (auto _ : state) {
    naive.warp(s.probe_frame(), points, out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_WarpPerTriangleBaseline);

static void evaluation(benchmark::State& state, ErrorKind kind) {
  const BenchmarkScene& s = bench::scene();
  TextureError e(s.models.basis, s.models.image, s.models.texture);
  e.set_kind(kind);
  e.set_frame(s.probe_frame());
  for (auto _ : state) benchmark::DoNotOptimize(e(s.probe_fit()));
  state.counters["modes"] = s.models.texture.mode_count();
}
static void BM_EvaluationEq4(benchmark::State& state) { evaluation(state, ErrorKind::pca); }
static void BM_EvaluationEq7(benchmark::State& state) { evaluation(state, ErrorKind::previous); }
BENCHMARK(BM_EvaluationEq4);
BENCHMARK(BM_EvaluationEq7);

// The sampling alone (no photometric normalisation), to see where a warp's time goes.
static void BM_WarpSampleOnly(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  const Eigen::Matrix2Xd points = s.probe_points();
  Eigen::VectorXf x(s.models.image.pixel_count());
  for (auto _ : state) {
    s.models.image.sample(s.probe_frame(), points, x.data());
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["pixels"] = s.models.image.pixel_count();
}
BENCHMARK(BM_WarpSampleOnly);
