// What `candide bench` does not time (its frame_* cases are the one source of the adapters'
// per-frame figures): on the real scene (franck.mp4 frames, each adapted from the fit of the
// frame before), the decoupled adapter (paper §5.2) without its texture term, and its two
// feature stages alone.
// Run: build/tests/candide_bench --benchmark_filter='Decoupled'
#include <benchmark/benchmark.h>

#include "candide/adapt/decoupled_adapter.h"
#include "candide/adapt/mesh_backprojection.h"
#include "bench_scene.h"
#include "candide/geometry/fit.h"

using namespace candide;

namespace {

void run_adapter(benchmark::State& state, Adapter& adapter) {
  const BenchmarkScene& s = bench::scene();
  const int n = static_cast<int>(s.gray.size());
  long evaluations = 0, matches = 0, inliers = 0, count = 0;
  int t = 1;
  for (auto _ : state) {
    AdaptInput in;
    in.gray = &s.gray[t];
    in.previous_gray = &s.gray[t - 1];
    in.start = s.fits[t - 1];
    const AdaptResult r = adapter.adapt(in);
    evaluations += r.evaluations;
    matches += r.matches;
    inliers += r.inliers;
    ++count;
    t = t + 1 < n ? t + 1 : 1;
  }
  state.counters["evaluations"] = double(evaluations) / std::max(1L, count);
  state.counters["matches"] = double(matches) / std::max(1L, count);
  state.counters["inliers"] = double(inliers) / std::max(1L, count);
}

// The decoupled adapter without its texture term (no Eq. 4 choice or pose refinement, the
// anti-drift); with it is `candide bench --filter frame_decoupled`.
void BM_DecoupledWithoutTextureTerm(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  TextureError error(s.models.basis, s.models.image, s.models.texture);
  DecoupledSettings settings;
  settings.texture_term = false;
  DecoupledAdapter adapter(error, settings);
  run_adapter(state, adapter);
}
BENCHMARK(BM_DecoupledWithoutTextureTerm)->Unit(benchmark::kMillisecond);

// The decoupled adapter's first stage alone: corners, LK forward and backward.
void BM_DecoupledFeatureTracking(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  const ShapeBasis& basis = s.models.basis;
  const Eigen::VectorXd g = basis.shape(s.fits[0].tail(basis.free_count()));
  const MeshBackprojection mesh(s.model, g, pose_of(s.fits[0]));
  FeatureTracker tracker;
  for (auto _ : state) {
    TrackedFeatures tf = tracker.track(s.gray[0], s.gray[1], s.model, mesh.projected(), mesh.front_triangles());
    benchmark::DoNotOptimize(tf.current.data());
  }
}
BENCHMARK(BM_DecoupledFeatureTracking)->Unit(benchmark::kMicrosecond);

// Back-projection of the tracked points and RANSAC over the matches.
void BM_DecoupledRansac(benchmark::State& state) {
  const BenchmarkScene& s = bench::scene();
  const ShapeBasis& basis = s.models.basis;
  const Eigen::VectorXd g = basis.shape(s.fits[0].tail(basis.free_count()));
  const MeshBackprojection mesh(s.model, g, pose_of(s.fits[0]));
  const TrackedFeatures tf = FeatureTracker().track(s.gray[0], s.gray[1], s.model, mesh.projected(), mesh.front_triangles());
  for (auto _ : state) {
    Eigen::Matrix2Xd image(2, tf.current.size());
    Eigen::Matrix3Xd points(3, tf.current.size());
    int m = 0;
    for (size_t k = 0; k < tf.current.size(); ++k) {
      Eigen::Vector3d P;
      if (!mesh.backproject(tf.previous[k], P)) continue;
      image.col(m) = tf.current[k];
      points.col(m++) = P;
    }
    RansacPoseResult r = estimate_pose_ransac(image.leftCols(m), points.leftCols(m));
    benchmark::DoNotOptimize(r.hypotheses.data());
  }
}
BENCHMARK(BM_DecoupledRansac)->Unit(benchmark::kMicrosecond);

}  // namespace
