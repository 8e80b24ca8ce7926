// Decoding ahead on its own thread (engine/track/prefetching_frame_source.h) against
// decoding inline, in the same run: the first 300 frames of franck.mp4 tracked as `candide
// track` does (a detection, a template texture model, the exhaustive search with Eq. 7).
// Reported per batch: frames per second of wall time, and frames per CPU-second of the whole
// process (both threads): the rate one core sustains, which is what a job array of one CPU
// per task gets. Run: build/tests/candide_bench --benchmark_filter=DecodeAhead
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <string>

#include "adapt/face_detector.h"
#include "geometry/fit.h"
#include "io/wfm_reader.h"
#include "track/prefetching_frame_source.h"
#include "texture/gray_image.h"
#include "track/propagation.h"
#include "track/tracking_models.h"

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
    TrackingModels models(model, TrackerSettings{});
    cv::Mat bgr;
    source->read(0, bgr);
    const cv::Mat gray = to_gray(bgr);
    const auto face = detect_face(bgr);
    if (!face) {
      state.SkipWithError("no face in frame 0");
      return;
    }
    const Eigen::VectorXd b = fit_to_parameters(initial_fit_from_detection(model, *face), models.basis);
    models.train({gray}, {b});
    TextureError scorer(models.basis, models.image, models.texture);
    TextureError adapter_error(models.basis, models.image, models.texture);
    auto adapter = models.make_adapter(adapter_error);
    const LostRule lost = LostRule::from_accepted(scorer, {gray}, {b});
    std::vector<FrameRecord> frames(kFrames);
    frames[0].b = b;
    frames[0].status = FrameStatus::adapted;
    PropagationContext ctx{*source, *adapter, scorer, lost};
    const PropagationSummary s = propagate(ctx, frames, 0, kFrames - 1);
    tracked += s.adapted + 1;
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
