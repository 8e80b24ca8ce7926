// Decoding ahead on its own thread (engine/candide/track/prefetching_frame_source.h) against
// decoding inline, in the same run: the first 300 frames of franck.mp4 tracked as `candide
// track` does (a detection, a template texture model, the exhaustive search with Eq. 7).
// Reported per batch: frames per second of wall time, and frames per CPU-second of the whole
// process (both threads): the rate one core sustains, which is what a job array of one CPU
// per task gets. Run: build/tests/candide_bench --benchmark_filter=DecodeAhead
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <string>

#include "bench_fixtures.h"
#include "candide/io/wfm_reader.h"
#include "candide/track/prefetching_frame_source.h"

using namespace candide;

namespace {

constexpr int kFrames = 300;

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void track_batch(benchmark::State& state, bool decode_ahead) {
  const std::string assets = CANDIDE_ASSETS_DIR;
  const Model model = read_model_file(assets + "/candide3.wfm");
  double wall = 0, cpu = 0;
  int tracked = 0, batches = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_seconds();
    std::unique_ptr<FrameSource> source = open_frame_source(assets + "/media/franck.mp4");
    if (decode_ahead) source = std::make_unique<PrefetchingFrameSource>(std::move(source));
    std::vector<FrameRecord> frames(kFrames);
    const std::optional<int> fitted = bench::track_from_face_box(model, *source, frames);
    if (!fitted) {
      state.SkipWithError("no face in frame 0");
      return;
    }
    tracked += *fitted;
    ++batches;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += process_cpu_seconds() - c0;
  }
  state.counters["frames"] = double(tracked) / batches;
  state.counters["fps_wall"] = tracked / wall;
  state.counters["fps_per_cpu_s"] = tracked / cpu;
  state.counters["cpus_busy"] = cpu / wall;
}

}  // namespace

static void BM_DecodeAheadTrackBatch(benchmark::State& state) { track_batch(state, true); }
static void BM_DecodeAheadInlineBaseline(benchmark::State& state) { track_batch(state, false); }
BENCHMARK(BM_DecodeAheadInlineBaseline)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_DecodeAheadTrackBatch)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
