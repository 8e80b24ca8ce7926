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

#include <fstream>
#include <string>

#include "adapt/face_detector.h"
#include "geometry/fit.h"
#include "io/frame_table.h"
#include "io/wfm_reader.h"
#include "texture/gray_image.h"
#include "track/propagation.h"
#include "track/tracking_models.h"

using namespace candide;

namespace {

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
    before = resident_mb();
    auto source = open_frame_source(assets + "/media/franck.mp4");
    TrackerSettings settings;  // the exhaustive search with Eq. 7, which tracks all 4800 frames
    TrackingModels models(model, settings);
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
    std::vector<FrameRecord> frames(n);
    frames[0].b = b;
    frames[0].status = FrameStatus::adapted;
    PropagationContext ctx{*source, *adapter, scorer, lost};
    const PropagationSummary s = propagate(ctx, frames, 0, n - 1);
    tracked = s.adapted + 1;
    after = resident_mb();
    benchmark::DoNotOptimize(frames.data());
  }
  state.counters["frames_tracked"] = tracked;
  state.counters["peak_rss_MB"] = peak_resident_mb();
  state.counters["rss_growth_MB_per_1000_frames"] = (after - before) * 1000.0 / n;
}
BENCHMARK(BM_LongVideoTrackMemory)->Arg(1200)->Arg(4800)->Iterations(1)->Unit(benchmark::kSecond);
