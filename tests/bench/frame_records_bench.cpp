// What the fits of a 100 000-frame video cost to hold in the GUI's session and in `candide
// track` (one FrameRecord a frame; the target: 100 000 frames in at most 100 MB),
// against the layout before, in which every record kept its 113 projected vertices, and what
// deriving one frame's vertices from its fit costs now that they are not kept
// (geometry/record_vertices.h), against reading the stored ones.
// Both layouts are filled from the same tracked project (bench_fixtures.h: a pose and the
// paper's six AUs that drift, σ non-zero), in the same run. Reported: heap bytes in use while
// held (glibc mallinfo2), per frame and in total, and sizeof the element.
// Run: build/tests/candide_bench --benchmark_filter='FrameRecords|FrameVertices'
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <vector>

#include "bench_fixtures.h"
#include "candide/geometry/record_vertices.h"
#include "candide/io/wfm_reader.h"
#include "candide/model/shape_basis.h"
#include "candide/project/project_frames.h"

using namespace candide;

namespace {

constexpr int kFrames = 100000;

double heap_bytes() { return double(mallinfo2().uordblks); }

const Model& model() {
  static const Model m = read_model_file(std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm");
  return m;
}

// The session's basis: the paper's six AUs free, and a person's shape (σ ≠ 0).
const ShapeBasis& basis() {
  static const ShapeBasis b = [] {
    ShapeBasis s(model(), default_animation_units());
    Eigen::VectorXd sigma = Eigen::VectorXd::Zero(static_cast<int>(model().shape_units.size()));
    for (int j = 0; j < sigma.size(); ++j) sigma[j] = 0.1 * ((j % 3) - 1);
    s.set_shape_parameters(sigma);
    return s;
  }();
  return b;
}

const Project& tracked() {
  static const Project p = [] {
    std::vector<std::string> units;
    for (int u = 0; u < basis().free_count(); ++u)
      units.push_back(model().animation_units[basis().unit_indices()[u]].name);
    return bench::tracked_project(kFrames, units);
  }();
  return p;
}

void report(benchmark::State& state, double heap0, size_t element_bytes) {
  const double held = heap_bytes() - heap0;
  state.counters["bytes_per_frame"] = held / kFrames;
  state.counters["total_MB"] = held / 1e6;
  state.counters["sizeof_element"] = double(element_bytes);
}

}  // namespace

// Today's layout: the fit only.
static void BM_FrameRecordsHeld100k(benchmark::State& state) {
  const Project& p = tracked();
  for (auto _ : state) {
    malloc_trim(0);
    const double heap0 = heap_bytes();
    std::vector<FrameRecord> frames(kFrames);
    for (const ProjectFrame& pf : p.frames) frames[pf.frame] = record_from_project_frame(pf, basis());
    benchmark::DoNotOptimize(frames.data());
    report(state, heap0, sizeof(FrameRecord));
  }
}
BENCHMARK(BM_FrameRecordsHeld100k)->Unit(benchmark::kMillisecond)->Iterations(1);

// The layout before: each record with its 2×113 projected vertices.
static void BM_FrameRecordsHeld100kWithVerticesBaseline(benchmark::State& state) {
  const Project& p = tracked();
  for (auto _ : state) {
    malloc_trim(0);
    const double heap0 = heap_bytes();
    std::vector<bench::FrameRecordWithVertices> frames(kFrames);
    for (const ProjectFrame& pf : p.frames) {
      frames[pf.frame].record = record_from_project_frame(pf, basis());
      frames[pf.frame].landmarks = record_vertices(frames[pf.frame].record, basis());
    }
    benchmark::DoNotOptimize(frames.data());
    report(state, heap0, sizeof(bench::FrameRecordWithVertices));
  }
}
BENCHMARK(BM_FrameRecordsHeld100kWithVerticesBaseline)->Unit(benchmark::kMillisecond)->Iterations(1);

// One frame's vertices derived from its fit, as drawing the current frame asks for them.
static void BM_FrameVerticesDerived(benchmark::State& state) {
  const FrameRecord r = record_from_project_frame(tracked().frames[1234], basis());
  for (auto _ : state) {
    Eigen::Matrix2Xd v = record_vertices(r, basis());
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(BM_FrameVerticesDerived);

// The baseline: the stored vertices copied out of the record (what a caller got before).
static void BM_FrameVerticesStoredBaseline(benchmark::State& state) {
  bench::FrameRecordWithVertices r;
  r.record = record_from_project_frame(tracked().frames[1234], basis());
  r.landmarks = record_vertices(r.record, basis());
  for (auto _ : state) {
    Eigen::Matrix2Xd v = r.landmarks;
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(BM_FrameVerticesStoredBaseline);
