// What a 100 000-frame project costs to hold (the target: at most 100 MB), against holding it
// the way the GUI's session did, as one FrameRecord a frame with its 113 projected vertices
// (2 × 113 doubles, 1.8 kB a frame). The project is read by load_project; the vertices are
// derived from a frame's fit when drawn or exported (geometry/record_vertices.h).
// Reported: heap bytes in use while held (glibc mallinfo2), and the growth of the resident set.
// Run: build/tests/candide_bench --benchmark_filter=ProjectHeld
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <filesystem>

#include "bench_fixtures.h"
#include "candide/geometry/record_vertices.h"
#include "candide/io/frame_table.h"
#include "candide/io/project_file.h"
#include "candide/model/shape_basis.h"
#include "candide/project/project_frames.h"
#include "candide/io/wfm_reader.h"

using namespace candide;

namespace {

constexpr int kFrames = 100000;

double heap_mb() { return double(mallinfo2().uordblks) / 1e6; }

// A tracked 100 000-frame project on disk (bench_fixtures.h; the paper's six AUs).
std::string project_on_disk(const Model& model) {
  const std::string path = bench::bench_folder("candide_memory_bench") + "/p.json";
  const ShapeBasis basis(model, default_animation_units());
  std::vector<std::string> units;
  for (int u = 0; u < basis.free_count(); ++u) units.push_back(model.animation_units[basis.unit_indices()[u]].name);
  save_project(path, bench::tracked_project(kFrames, units));
  return path;
}

const Model& model() {
  static const Model m = read_model_file(std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm");
  return m;
}

void report(benchmark::State& state, double heap0, double rss0) {
  state.counters["heap_MB"] = heap_mb() - heap0;
  state.counters["rss_growth_MB"] = bench::resident_mb() - rss0;
}

}  // namespace

static void BM_ProjectHeld100k(benchmark::State& state) {
  const std::string path = project_on_disk(model());
  malloc_trim(0);
  for (auto _ : state) {
    const double heap0 = heap_mb(), rss0 = bench::resident_mb();
    Project p = load_project(path);
    benchmark::DoNotOptimize(p.frames.data());
    report(state, heap0, rss0);
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}
BENCHMARK(BM_ProjectHeld100k)->Unit(benchmark::kMillisecond)->Iterations(1);

static void BM_ProjectHeld100kWithVerticesBaseline(benchmark::State& state) {
  const std::string path = project_on_disk(model());
  const ShapeBasis basis(model(), default_animation_units());
  malloc_trim(0);
  for (auto _ : state) {
    const double heap0 = heap_mb(), rss0 = bench::resident_mb();
    const Project p = load_project(path);
    std::vector<bench::FrameRecordWithVertices> records(p.media_frame_count);
    for (const ProjectFrame& pf : p.frames) {
      records[pf.frame].record = record_from_project_frame(pf, basis);
      records[pf.frame].landmarks = record_vertices(records[pf.frame].record, basis);
    }
    benchmark::DoNotOptimize(records.data());
    report(state, heap0, rss0);
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}
BENCHMARK(BM_ProjectHeld100kWithVerticesBaseline)->Unit(benchmark::kMillisecond)->Iterations(1);
