// What a 100 000-frame project costs to hold (the target: at most 100 MB), against holding it
// the way the GUI's session did, as one FrameRecord a frame with its 113 projected vertices
// (2 × 113 doubles, 1.8 kB a frame). The project is read by load_project; the vertices are
// derived from a frame's fit when drawn or exported (geometry/fit.h, project_parameters).
// Reported: heap bytes in use while held (glibc mallinfo2), and the growth of the resident set.
// Run: build/tests/candide_bench --benchmark_filter=ProjectHeld
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "geometry/fit.h"
#include "io/frame_table.h"
#include "io/project_file.h"
#include "model/shape_basis.h"
#include "io/wfm_reader.h"

using namespace candide;

namespace {

constexpr int kFrames = 100000;

double heap_mb() { return double(mallinfo2().uordblks) / 1e6; }

double resident_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::getline(in, key);
  }
  return 0;
}

// A tracked 100 000-frame project on disk (every frame fitted, the paper's six AUs).
std::string project_on_disk(const Model& model) {
  const auto dir = std::filesystem::temp_directory_path() / ("candide_memory_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "p.json").string();
  Project q;
  q.media_path = "/data/long_video.mp4";
  q.media_frame_count = kFrames;
  q.media_hash = "sha256-1mib:" + std::string(64, 'c') + ":123456789";
  q.model_path = "/data/candide3.wfm";
  q.frames.resize(kFrames);
  const ShapeBasis basis(model, default_animation_units());
  for (int f = 0; f < kFrames; ++f) {
    ProjectFrame& pf = q.frames[f];
    pf.frame = f;
    pf.status = f % 500 == 0 ? FrameStatus::key : FrameStatus::propagated;
    pf.source = f % 500 == 0 ? "person" : "exhaustive";
    pf.error = 100 + 25 * std::sin(f * 0.01);
    pf.fit.pose = Pose{3 * std::sin(f * 0.003), 5 * std::cos(f * 0.002), 0.7 * std::sin(f * 0.011),
                       180 + 20 * std::sin(f * 0.001), 144 + 9 * std::cos(f * 0.0017), 95 + 4 * std::sin(f * 0.0007)};
    for (int u = 0; u < basis.free_count(); ++u)
      pf.fit.au[model.animation_units[basis.unit_indices()[u]].name] = 0.3 * std::sin(f * 0.01 + u);
  }
  save_project(path, q);
  return path;
}

const Model& model() {
  static const Model m = read_model_file(std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm");
  return m;
}

void report(benchmark::State& state, double heap0, double rss0) {
  state.counters["heap_MB"] = heap_mb() - heap0;
  state.counters["rss_growth_MB"] = resident_mb() - rss0;
}

}  // namespace

static void BM_ProjectHeld100k(benchmark::State& state) {
  const std::string path = project_on_disk(model());
  malloc_trim(0);
  for (auto _ : state) {
    const double heap0 = heap_mb(), rss0 = resident_mb();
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
    const double heap0 = heap_mb(), rss0 = resident_mb();
    const Project p = load_project(path);
    std::vector<FrameRecord> records(p.media_frame_count);
    for (const ProjectFrame& pf : p.frames) {
      FrameRecord& r = records[pf.frame];
      r.frame = pf.frame;
      r.status = pf.status;
      r.source = pf.source;
      r.error = pf.error;
      r.b = fit_to_parameters(pf.fit, basis);
      r.landmarks = project_parameters(r.b, basis);
    }
    benchmark::DoNotOptimize(records.data());
    report(state, heap0, rss0);
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}
BENCHMARK(BM_ProjectHeld100kWithVerticesBaseline)->Unit(benchmark::kMillisecond)->Iterations(1);
