// What the GUI's edits cost on the UI thread: one vertex-drag solve (made at every pointer
// move) for the outer eye corner dragged 7 px with the shape locked, with the far-face hold
// (fit/drag_fit.h) and without it (hold weight 0, the drag as it was); and one key frame's
// re-fit after a shape change (Mouth width 0.35, franck's key frame 0), minimising the largest
// vertex move (fit/key_refit.h) against the plain least squares it replaced (fit_landmarks).
// Run: build/tests/candide_bench --benchmark_filter='VertexDrag|KeyRefit'
#include <benchmark/benchmark.h>

#include "candide/fit/drag_fit.h"
#include "candide/fit/key_refit.h"
#include "candide/fit/landmark_fit.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/wfm_reader.h"

using namespace candide;

namespace {

const Model& model() {
  static const Model m = read_model_file(std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm");
  return m;
}

void BM_VertexDrag(benchmark::State& state, bool hold) {
  const ShapeBasis basis(model(), default_animation_units());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kPoseParams + 6);
  b.head(kPoseParams) << 0, 0, 0, 198.0, 138.96, 115.61;  // franck's first frame after the Haar Auto-fit
  const Eigen::Vector2d cursor = project_parameters(b, basis).col(53) + Eigen::Vector2d(0, 7);
  DragFitSettings settings;
  if (!hold) settings.hold_weight = 0;
  int iterations = 0;
  for (auto _ : state) {
    const DragFitResult r = fit_vertex_drag(basis, b, 53, cursor, {}, false, settings);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.b.data());
  }
  state.counters["lm_iterations"] = iterations;
}
BENCHMARK_CAPTURE(BM_VertexDrag, hold, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_VertexDrag, no_hold_baseline, false)->Unit(benchmark::kMicrosecond);

struct MouthWidthChange {
  ShapeBasis old_basis{model(), default_animation_units()}, basis{model(), default_animation_units()};
  Eigen::VectorXd b{kPoseParams + 6};
  Eigen::Matrix2Xd approved;
  MouthWidthChange() {
    b << -19.171, -3.774, 7.513, 195.992, 142.944, 104.318, 0.3577, 0.2899, 0.1173, -0.6, 0.0707, 0.2130;
    Eigen::VectorXd sigma = Eigen::VectorXd::Zero(static_cast<int>(model().shape_units.size()));
    sigma[*model().find_shape_unit("Mouth width")] = 0.35;
    basis.set_shape_parameters(sigma);
    approved = project_parameters(b, old_basis);
  }
};

void BM_KeyRefit_largest_move(benchmark::State& state) {
  const MouthWidthChange c;
  KeyRefitResult r;
  for (auto _ : state) {
    r = refit_key_to_vertices(c.basis, c.approved, c.b);
    benchmark::DoNotOptimize(r.b.data());
  }
  state.counters["largest_move_px"] = r.largest_move;
  state.counters["rounds"] = r.rounds;
}
BENCHMARK(BM_KeyRefit_largest_move)->Unit(benchmark::kMillisecond);

void BM_KeyRefit_least_squares_baseline(benchmark::State& state) {
  const MouthWidthChange c;
  LandmarkFitResult r;
  for (auto _ : state) {
    r = fit_landmarks(c.basis, c.approved, nullptr, c.b);
    benchmark::DoNotOptimize(r.b.data());
  }
  state.counters["largest_move_px"] = (project_parameters(r.b, c.basis) - c.approved).colwise().norm().maxCoeff();
}
BENCHMARK(BM_KeyRefit_least_squares_baseline)->Unit(benchmark::kMillisecond);

}  // namespace
