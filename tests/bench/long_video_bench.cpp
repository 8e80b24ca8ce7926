// Memory over a long video (the target: the 4800-frame sample tracked end to end with peak RSS
// under 500 MB): tracks the first N frames of franck.mp4 as `candide track` does (a detection,
// a template texture model, the exhaustive search, one FrameRecord a frame) and reports the peak
// resident set and how much the resident set grew per 1000 frames, for N = 1200 and 4800, so
// what grows with the length shows as the difference. Run it alone, since the peak is the
// process's:  build/tests/candide_bench --benchmark_filter=LongVideo
// The whole command, with its CSV, is measured by
//   /usr/bin/time -v build/candide track assets/media/franck.mp4 --detect -o /tmp/f.csv
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <string>

#include "bench_fixtures.h"
#include "candide/io/wfm_reader.h"

using namespace candide;

namespace {

double peak_resident_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

}  // namespace

static void BM_LongVideoTrackMemory(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string assets = CANDIDE_ASSETS_DIR;
  const Model model = read_model_file(assets + "/candide3.wfm");
  double before = 0, after = 0;
  int tracked = 0;
  for (auto _ : state) {
    before = bench::resident_mb();
    auto source = open_frame_source(assets + "/media/franck.mp4");
    // The default settings: the exhaustive search with Eq. 7, which tracks all 4800 frames.
    std::vector<FrameRecord> frames(n);
    const std::optional<int> fitted = bench::track_from_face_box(model, *source, frames);
    if (!fitted) {
      state.SkipWithError("no face in frame 0");
      return;
    }
    tracked = *fitted;
    after = bench::resident_mb();
    benchmark::DoNotOptimize(frames.data());
  }
  state.counters["frames_tracked"] = tracked;
  state.counters["peak_rss_MB"] = peak_resident_mb();
  state.counters["rss_growth_MB_per_1000_frames"] = (after - before) * 1000.0 / n;
}
BENCHMARK(BM_LongVideoTrackMemory)->Arg(1200)->Arg(4800)->Iterations(1)->Unit(benchmark::kSecond);
