// Time per frame of the decoupled adapter (paper §5.2; the paper: 100 ms on a 1.5 GHz PC,
// our target ≤ 3 ms on one core) beside the exhaustive search (§5.1) with Eq. 7 and Eq. 4,
// on the same synthetic frames; and its two feature stages alone.
// Run: build/tests/candide_bench --benchmark_filter='Adapt|Decoupled'
#include <benchmark/benchmark.h>

#include <cmath>

#include "adapt/decoupled_adapter.h"
#include "adapt/exhaustive_search.h"
#include "adapt/mesh_backprojection.h"
#include "bench_scene.h"
#include "geometry/projection.h"
#include "synth/cpu_face_renderer.h"

using namespace candide;

namespace {

// A head turning and drifting by about 2° and 1 px a frame, the face's units moving, rendered like the unit tests'
// synthetic sequence; each frame is adapted from the true fit of the one before, so every
// adapter sees the same work.
struct Frames {
  std::vector<cv::Mat> gray;
  std::vector<Eigen::VectorXd> truth;
  TextureModel templ;  // the first frame's texture at the true fit
  Frames() {
    const bench::Scene& s = bench::scene();
    const cv::Mat skin = random_texture({300, 360}, 1, 2.5), background = random_texture({320, 240}, 101, 6.0);
    const Eigen::Matrix2Xd skin_points = project(fit_from_box(s.model, 30, 30, 240, 300).pose, s.model.mean);
    for (int t = 0; t < 24; ++t) {
      Eigen::VectorXd b(kPoseParams + s.basis.free_count());
      b << 2 + 8 * std::sin(t / 5.7), -6 + 12 * std::sin(t / 7.0 + 0.5), 3 + 6 * std::sin(t / 8.3 + 1), 150 + 0.8 * t,
          125 - 0.3 * t, 90 + 5 * std::sin(t / 9.5), Eigen::VectorXd::Zero(s.basis.free_count());
      for (int j = 0; j < s.basis.free_count(); ++j) b[kPoseParams + j] = 0.15 + 0.1 * std::sin(t / 4.0 + j);
      const Eigen::VectorXd g = s.basis.shape(b.tail(s.basis.free_count()));
      cv::Mat frame = background.clone();
      render_textured_mesh(s.model, skin, skin_points, project(pose_of(b), g), vertex_depths(pose_of(b), g), frame);
      gray.push_back(frame);
      truth.push_back(b);
    }
    Eigen::VectorXf x;
    s.image.warp(gray[0], project_parameters(truth[0], s.basis), x);
    templ = TextureModel::train({x});
  }
};

const Frames& frames() {
  static const Frames f;
  return f;
}

void run_adapter(benchmark::State& state, Adapter& adapter, TextureError& error) {
  const Frames& f = frames();
  const int n = static_cast<int>(f.gray.size());
  long evaluations = 0, matches = 0, inliers = 0, count = 0;
  int t = 1;
  for (auto _ : state) {
    AdaptInput in;
    in.gray = &f.gray[t];
    in.previous_gray = &f.gray[t - 1];
    in.start = f.truth[t - 1];
    const AdaptResult r = adapter.adapt(in);
    evaluations += r.evaluations;
    matches += r.matches;
    inliers += r.inliers;
    ++count;
    t = t + 1 < n ? t + 1 : 1;
  }
  (void)error;
  state.counters["evaluations"] = double(evaluations) / std::max(1L, count);
  state.counters["matches"] = double(matches) / std::max(1L, count);
  state.counters["inliers"] = double(inliers) / std::max(1L, count);
}

void BM_AdaptDecoupled(benchmark::State& state) {
  const bench::Scene& s = bench::scene();
  TextureError error(s.basis, s.image, frames().templ);
  DecoupledSettings settings;
  settings.texture_term = state.range(0) != 0;
  DecoupledAdapter adapter(error, settings);
  run_adapter(state, adapter, error);
}
BENCHMARK(BM_AdaptDecoupled)->ArgName("texture_term")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_AdaptExhaustive(benchmark::State& state) {
  const bench::Scene& s = bench::scene();
  TextureError error(s.basis, s.image, frames().templ);
  ExhaustiveSettings settings;
  settings.error = state.range(0) == 7 ? ErrorKind::previous : ErrorKind::pca;
  ExhaustiveSearch adapter(error, settings);
  run_adapter(state, adapter, error);
}
BENCHMARK(BM_AdaptExhaustive)->ArgName("eq")->Arg(7)->Arg(4)->Unit(benchmark::kMillisecond);

// The decoupled adapter's first stage alone: corners, LK forward and backward.
void BM_DecoupledFeatureTracking(benchmark::State& state) {
  const bench::Scene& s = bench::scene();
  const Frames& f = frames();
  const Eigen::VectorXd g = s.basis.shape(f.truth[0].tail(s.basis.free_count()));
  const MeshBackprojection mesh(s.model, g, pose_of(f.truth[0]));
  FeatureTracker tracker;
  for (auto _ : state) {
    TrackedFeatures tf = tracker.track(f.gray[0], f.gray[1], s.model, mesh.projected(), mesh.front_triangles());
    benchmark::DoNotOptimize(tf.current.data());
  }
}
BENCHMARK(BM_DecoupledFeatureTracking)->Unit(benchmark::kMicrosecond);

// Back-projection of the tracked points and RANSAC over the matches.
void BM_DecoupledRansac(benchmark::State& state) {
  const bench::Scene& s = bench::scene();
  const Frames& f = frames();
  const Eigen::VectorXd g = s.basis.shape(f.truth[0].tail(s.basis.free_count()));
  const MeshBackprojection mesh(s.model, g, pose_of(f.truth[0]));
  const TrackedFeatures tf = FeatureTracker().track(f.gray[0], f.gray[1], s.model, mesh.projected(), mesh.front_triangles());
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
