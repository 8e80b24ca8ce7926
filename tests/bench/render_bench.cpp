// Milliseconds per 640×480 overlay frame, headless: upload the video frame, draw the
// wireframe with vertex dots, read the picture back into a cv::Mat (what `candide render`
// does per frame, less the video encoding). Beside it, in the same run, the naive baseline:
// the same overlay drawn on the CPU with cv::line and cv::circle. llvmpipe runs on one thread
// (pin_deterministic_gl_driver), the configuration the goldens use.
//   build/tests/candide_bench --benchmark_filter=Overlay
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <opencv2/imgproc.hpp>

#include "candide/geometry/projection.h"
#include "candide/io/wfm_reader.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/reference_scene.h"

namespace candide {
namespace {

const cv::Size kSize(640, 480);

struct OverlayScene {
  Model model = read_model_file(std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm");
  cv::Mat frame = reference_background(kSize);
  Eigen::Matrix2Xd points = project(reference_pose(kSize), reference_shape(model));
  WireStyle style = wire_style_for(kSize);
};

OverlayScene& scene() {
  static OverlayScene s;
  return s;
}

struct Gl {
  Gl() : context((pin_deterministic_gl_driver(), cv::Size(1, 1))), renderer(scene().model) {}
  OsmesaContext context;
  SceneRenderer renderer;
};

Gl& gl() {
  static Gl g;
  g.context.make_current();
  return g;
}

void BM_OverlayFrameHeadlessGl(benchmark::State& state) {
  OverlayScene& s = scene();
  SceneRenderer& r = gl().renderer;
  cv::Mat out;
  for (auto _ : state) {
    r.begin_frame(kSize);
    r.draw_frame(s.frame);
    r.draw_wireframe(s.points, FrameStatus::adapted, s.style);
    r.read_back(out);
    benchmark::DoNotOptimize(out.data);
  }
}

// The parts: drawing alone (glFinish so the work is done) and read-back alone.
void BM_OverlayDrawOnlyGl(benchmark::State& state) {
  OverlayScene& s = scene();
  SceneRenderer& r = gl().renderer;
  for (auto _ : state) {
    r.begin_frame(kSize);
    r.draw_frame(s.frame);
    r.draw_wireframe(s.points, FrameStatus::adapted, s.style);
    glFinish();
  }
}

void BM_OverlayReadBackOnlyGl(benchmark::State& state) {
  SceneRenderer& r = gl().renderer;
  r.begin_frame(kSize);
  r.draw_frame(scene().frame);
  cv::Mat out;
  for (auto _ : state) {
    r.read_back(out);
    benchmark::DoNotOptimize(out.data);
  }
}

// Naive baseline: copy the frame and draw the same edges and dots with OpenCV on the CPU.
void BM_OverlayFrameOpenCvBaseline(benchmark::State& state) {
  OverlayScene& s = scene();
  const auto edges = gl().renderer.edges();
  const cv::Scalar colour(255, 191, 77);  // the adapted colour, BGR
  cv::Mat out;
  for (auto _ : state) {
    s.frame.copyTo(out);
    for (const auto& e : edges)
      cv::line(out, cv::Point2d(s.points(0, e[0]), s.points(1, e[0])), cv::Point2d(s.points(0, e[1]), s.points(1, e[1])),
               colour, 1, cv::LINE_8);
    for (int i = 0; i < s.points.cols(); ++i)
      cv::circle(out, cv::Point2d(s.points(0, i), s.points(1, i)), 2, colour, cv::FILLED, cv::LINE_8);
    benchmark::DoNotOptimize(out.data);
  }
}

BENCHMARK(BM_OverlayFrameHeadlessGl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_OverlayDrawOnlyGl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_OverlayReadBackOnlyGl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_OverlayFrameOpenCvBaseline)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace candide
