// Eq. 3's reconstruction x̂ = x̄ + X Xᵀ (x − x̄) with the real scene's texture model, as
// TextureModel::reconstruct does it now (its coefficients on the call's stack, so threads may
// share the model) against the way it did before, beside it in the same run: the coefficients
// in scratch kept between calls (which made a shared model unsafe).
// Run: build/tests/candide_bench --benchmark_filter=Reconstruct
#include <benchmark/benchmark.h>

#include "bench_scene.h"
#include "candide/texture/texture_model.h"

using namespace candide;

namespace {

// The probe fit's texture on the probe frame: what the tracker reconstructs each evaluation.
Eigen::VectorXf probe_texture(const BenchmarkScene& s) {
  Eigen::VectorXf x(s.models.image.pixel_count());
  s.models.image.warp(s.probe_frame(), s.probe_points(), x.data());
  return x;
}

}  // namespace

static void BM_ReconstructStackCoefficients(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  const Eigen::VectorXf x = probe_texture(s);
  Eigen::VectorXf xhat;
  for (auto _ : state) {
    s.models.texture.reconstruct(x, xhat);
    benchmark::DoNotOptimize(xhat.data());
  }
  state.counters["modes"] = s.models.texture.mode_count();
}
BENCHMARK(BM_ReconstructStackCoefficients);

static void BM_ReconstructKeptScratchBaseline(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  const TextureModel& tm = s.models.texture;
  const Eigen::VectorXf x = probe_texture(s);
  Eigen::VectorXf xhat, coeffs;  // coeffs: the scratch the model used to keep
  for (auto _ : state) {
    xhat = x - tm.mean();
    coeffs.noalias() = tm.modes().transpose() * xhat;
    xhat = tm.mean();
    xhat.noalias() += tm.modes() * coeffs;
    benchmark::DoNotOptimize(xhat.data());
  }
  state.counters["modes"] = tm.mode_count();
}
BENCHMARK(BM_ReconstructKeptScratchBaseline);
