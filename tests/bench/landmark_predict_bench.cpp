// One prediction of the 68-point shape predictor, ours (adapt/landmark_cascade.h) against
// dlib::shape_predictor, in the same run, on the same frames and boxes (issue 26: the start
// and every review check run it). Frames 0, 1200 and 3000 of franck.mp4 in the boxes dlib's
// HOG detector draws around their faces, one frame after the other.
//   warm:    the predictions back to back, so the leaves they read stay in the caches;
//   evicted: a 64 MB write between two predictions (not timed), as a review check meets the
//            model after 25 frames of tracking: its leaf values come from memory.
// Run: build/tests/candide_bench --benchmark_filter=LandmarkPredict
#include <benchmark/benchmark.h>

#include <dlib/image_processing/shape_predictor.h>
#include <dlib/opencv/cv_image.h>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "candide/adapt/landmark_cascade_cache.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/track/frame_source.h"

using namespace candide;

namespace {

struct Face {
  cv::Mat grey;
  cv::Rect box;
};

const std::vector<Face>& faces() {
  static const std::vector<Face> all = [] {
    std::vector<Face> out;
    auto source = open_frame_source(std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4");
    for (const int f : {0, 1200, 3000}) {
      cv::Mat bgr;
      Face face;
      source->read(f, bgr);
      cv::cvtColor(bgr, face.grey, cv::COLOR_BGR2GRAY);
      if (const auto found = shared_landmark_detector().detect(face.grey)) {
        face.box = found->box;
        out.push_back(face);
      }
    }
    return out;
  }();
  return all;
}

// Writes more memory than any cache holds, so the next prediction reads its model from memory.
void evict_caches() {
  static std::vector<char> junk(64 << 20);
  static char value = 0;
  ++value;
  for (size_t i = 0; i < junk.size(); i += 64) junk[i] = value;
  benchmark::DoNotOptimize(junk.data());
}

template <typename Predict>
void run(benchmark::State& state, bool evicted, Predict predict) {
  const std::vector<Face>& all = faces();
  if (all.empty()) {
    state.SkipWithError("no face detected on franck.mp4");
    return;
  }
  size_t k = 0;
  for (auto _ : state) {
    if (evicted) {
      state.PauseTiming();
      evict_caches();
      state.ResumeTiming();
    }
    const Face& face = all[k++ % all.size()];
    predict(face);
  }
}

void BM_LandmarkPredictOurs(benchmark::State& state) {
  std::string why;
  static const auto cascade = cached_landmark_cascade(shape_predictor_path(), &why);
  if (!cascade) {
    state.SkipWithError(why.c_str());
    return;
  }
  run(state, state.range(0) != 0, [&](const Face& f) {
    const Eigen::Matrix2Xd points = cascade->predict(f.grey, f.box);
    benchmark::DoNotOptimize(points.data());
  });
}

void BM_LandmarkPredictDlib(benchmark::State& state) {
  static const dlib::shape_predictor predictor = [] {
    dlib::shape_predictor p;
    dlib::deserialize(shape_predictor_path()) >> p;
    return p;
  }();
  run(state, state.range(0) != 0, [&](const Face& f) {
    const cv::Rect& b = f.box;
    const dlib::full_object_detection d = predictor(dlib::cv_image<unsigned char>(f.grey),
                                                    dlib::rectangle(b.x, b.y, b.x + b.width - 1, b.y + b.height - 1));
    benchmark::DoNotOptimize(d.part(0));
  });
}

}  // namespace

BENCHMARK(BM_LandmarkPredictOurs)->ArgName("evicted")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LandmarkPredictDlib)->ArgName("evicted")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
