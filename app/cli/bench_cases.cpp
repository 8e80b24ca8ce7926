#include "cli/bench_cases.h"

#include <functional>
#include <sstream>

#include "candide/adapt/decoupled_adapter.h"
#include "candide/adapt/directed_search.h"
#include "candide/adapt/exhaustive_search.h"
#include "candide/geometry/projection.h"
#include "candide/texture/per_triangle_warp.h"
#include "candide/util/input_error.h"

namespace candide::cli {

double BenchCase::evaluations_per_frame() const {
  if (!per_frame || !counts.contains("frames") || counts["frames"].get<long>() == 0) return 0;
  return counts["evaluations"].get<double>() / counts["frames"].get<double>();
}

namespace {

// Keeps a computed value alive so the compiler cannot drop the work that made it.
volatile double g_sink = 0;

const std::vector<std::string> kNames = {"warp",     "warp_sample_only",  "warp_per_triangle",    "eval_eq4",
                                         "eval_eq7", "frame_aam",         "frame_exhaustive_eq7", "frame_exhaustive_eq7_paper",
                                         "frame_exhaustive_eq4", "frame_decoupled"};

bool selected(const std::string& name, const std::string& filter) {
  if (filter.empty()) return true;
  std::stringstream words(filter);
  std::string w;
  while (std::getline(words, w, ','))
    if (!w.empty() && name.find(w) != std::string::npos) return true;
  return false;
}

// Candidates like an exhaustive sweep's: the probe fit with one parameter moved by a fifth
// of its search window, in turn (half of them change the shape, half only the pose).
std::vector<Eigen::VectorXd> sweep_candidates(const BenchmarkScene& s) {
  const ExhaustiveSettings es = s.models.settings.exhaustive;
  TextureError error(s.models.basis, s.models.image, s.models.texture);
  const ExhaustiveSearch ranges(error, es);
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < s.probe_fit().size(); ++i) {
    Eigen::VectorXd b = s.probe_fit();
    b[i] += 0.2 * ranges.range_of(i, b);
    clamp_parameters(b, s.models.basis);
    out.push_back(b);
  }
  return out;
}

// One adapter frame per iteration, cycling through frames 1…n−1, each started from the fit
// of the frame before (every adapter does the same work); plus one counting sweep.
struct FrameCase {
  const BenchmarkScene& scene;
  Adapter& adapter;
  std::function<void(const AdaptResult&, nlohmann::json&)> count;

  AdaptResult run(int t) const {
    AdaptInput in;
    in.gray = &scene.gray[t];
    in.previous_gray = &scene.gray[t - 1];
    in.start = scene.fits[t - 1];
    return adapter.adapt(in);
  }
  void measure_into(BenchCase& c, TimingPlan plan) const {
    const int n = static_cast<int>(scene.gray.size()) - 1;
    c.per_frame = true;
    nlohmann::json counts = {{"frames", n}, {"evaluations", 0L}};
    for (int t = 1; t <= n; ++t) {
      const AdaptResult r = run(t);
      counts["evaluations"] = counts["evaluations"].get<long>() + r.evaluations;
      if (count) count(r, counts);
    }
    c.counts = counts;
    plan.granularity = n;
    c.timing = measure([&](long i) { g_sink = run(1 + int(i % n)).error; }, plan);
  }
};

BenchCase make_case(std::string name, std::string what, std::string baseline = "", double paper_ms = 0,
                    long paper_evaluations = 0) {
  BenchCase c;
  c.name = std::move(name);
  c.what = std::move(what);
  c.baseline = std::move(baseline);
  c.paper_ms = paper_ms;
  c.paper_evaluations = paper_evaluations;
  return c;
}

void add(nlohmann::json& j, const char* key, long v) { j[key] = (j.contains(key) ? j[key].get<long>() : 0L) + v; }

}  // namespace

const std::vector<std::string>& bench_case_names() { return kNames; }

void check_bench_filter(const std::string& filter) {
  bool any = false;
  for (const auto& n : kNames) any = any || selected(n, filter);
  if (!any) throw InputError("--filter '" + filter + "' matches none of the benchmark cases.");
}

namespace {

// The warp, and the sampling alone, against the per-triangle baseline (micro timings).
void add_warp_cases(const BenchmarkScene& s, const TimingPlan& micro, const std::string& filter, std::vector<BenchCase>& out) {
  const TrackingModels& m = s.models;
  const cv::Mat& frame = s.probe_frame();
  const Eigen::Matrix2Xd points = s.probe_points();
  if (selected("warp", filter)) {
    BenchCase c = make_case("warp", "one normalised texture (NormalizedImage::warp: sample and photometric normalisation)",
                "warp_per_triangle", 0.3);
    Eigen::VectorXf x(m.image.pixel_count());
    c.timing = measure([&](long) { g_sink = m.image.warp(frame, points, x.data()); }, micro);
    out.push_back(c);
  }
  if (selected("warp_sample_only", filter)) {
    BenchCase c = make_case("warp_sample_only", "the warp's sampling alone, no normalisation (what the baseline does)",
                "warp_per_triangle");
    Eigen::VectorXf x(m.image.pixel_count());
    c.timing = measure([&](long) { m.image.sample(frame, points, x.data()); g_sink = x[0]; }, micro);
    out.push_back(c);
  }
  if (selected("warp_per_triangle", filter)) {
    BenchCase c = make_case("warp_per_triangle", "baseline: one cv::warpAffine per triangle, masked into the image (PerTriangleWarp)");
    const PerTriangleWarp naive(s.model, m.image);
    cv::Mat img;
    c.timing = measure([&](long) { naive.warp(frame, points, img); g_sink = img.at<float>(0, 0); }, micro);
    out.push_back(c);
  }
}

// One evaluation of Eq. 4 and of Eq. 7 over the sweep's candidates (micro timings).
void add_evaluation_cases(const BenchmarkScene& s, const TimingPlan& micro, const std::string& filter, std::vector<BenchCase>& out) {
  const TrackingModels& m = s.models;
  const cv::Mat& frame = s.probe_frame();
  const std::vector<Eigen::VectorXd> candidates = sweep_candidates(s);
  for (ErrorKind kind : {ErrorKind::pca, ErrorKind::previous}) {
    const bool eq4 = kind == ErrorKind::pca;
    const std::string name = eq4 ? "eval_eq4" : "eval_eq7";
    if (!selected(name, filter)) continue;
    BenchCase c = make_case(name,
                eq4 ? "one evaluation of Eq. 4 (shape, projection, warp, PCA reconstruction, residual)"
                    : "one evaluation of Eq. 7 (shape, projection, warp, distance to the previous reconstruction)",
                eq4 ? "" : "eval_eq4", eq4 ? 0.6 : 0.3);
    TextureError e(m.basis, m.image, m.texture);
    e.set_kind(kind);
    e.set_frame(frame);
    const long n = long(candidates.size());
    long calls = 0;
    c.timing = measure([&](long i) { ++calls; g_sink = e(candidates[size_t(i % n)]); }, micro);
    c.counts = {{"calls", calls}, {"evaluations", e.evaluations()}};
    out.push_back(c);
  }
}

// One frame of the AAM directed search.
void add_aam_case(const BenchmarkScene& s, const TimingPlan& frames, const std::string& filter, std::vector<BenchCase>& out) {
  const TrackingModels& m = s.models;
  if (selected("frame_aam", filter)) {
    BenchCase c = make_case("frame_aam", "one frame of the AAM directed search (§4, Eq. 5–6, Eq. 4)", "frame_exhaustive_eq4");
    TextureError e(m.basis, m.image, m.texture);
    DirectedSearch a(e, m.gradient, m.settings.directed);
    FrameCase{s, a, [](const AdaptResult& r, nlohmann::json& j) { add(j, "iterations", long(r.error_history.size()) - 1); }}
        .measure_into(c, frames);
    out.push_back(c);
  }
}

// One frame of our default search (§5.1 plus the finer levels, exhaustive_search.h), and of
// §5.1 as the paper wrote it with Eq. 7 and, the baseline, with Eq. 4 (the paper's 161 and 322 ms).
void add_exhaustive_cases(const BenchmarkScene& s, const TimingPlan& frames, const std::string& filter, std::vector<BenchCase>& out) {
  const TrackingModels& m = s.models;
  struct ExhaustiveVariant {
    const char* name;
    ErrorKind kind;
    bool paper;
    const char* what;
  };
  const ExhaustiveVariant variants[] = {
      {"frame_exhaustive_eq7", ErrorKind::previous, false,
       "one frame of the exhaustive and directed search (§5.1, then the finer levels; our default) with Eq. 7"},
      {"frame_exhaustive_eq7_paper", ErrorKind::previous, true,
       "one frame of the exhaustive and directed search, §5.1 as written, with Eq. 7"},
      {"frame_exhaustive_eq4", ErrorKind::pca, true,
       "baseline: one frame of the exhaustive and directed search, §5.1 as written, with Eq. 4"}};
  for (const ExhaustiveVariant& v : variants) {
    if (!selected(v.name, filter)) continue;
    const bool eq4 = v.kind == ErrorKind::pca;
    BenchCase c = make_case(v.name, v.what, eq4 ? "" : "frame_exhaustive_eq4", eq4 ? 322.0 : 161.0, 538);
    TextureError e(m.basis, m.image, m.texture);
    ExhaustiveSettings es = v.paper ? paper_exhaustive_settings() : m.settings.exhaustive;
    es.error = v.kind;
    ExhaustiveSearch a(e, es);
    FrameCase{s, a, [&a](const AdaptResult&, nlohmann::json& j) {
                add(j, "steps", a.last_steps());
                add(j, "refined_frames", a.last_steps() > 1 ? 1 : 0);  // the exploration moved b
                add(j, "fine_steps", a.last_fine_steps());
                add(j, "pattern_points", a.last_pattern_points());
                add(j, "newton_points", a.last_newton_points());
                add(j, "points", a.last_points());  // scored, by the paper's count
                add(j, "reused", a.last_reused());  // of those, scored before in the frame: no evaluation
              }}
        .measure_into(c, frames);
    c.counts["parameters"] = m.basis.free_count() + kPoseParams;
    c.counts["values"] = es.values;
    c.counts["refinement_values"] = es.refinement_values;
    c.counts["fine_values"] = es.fine_levels > 0 ? es.fine_values : 0;
    c.counts["paper_settings"] = v.paper;
    out.push_back(c);
  }
}

// One frame of the decoupled adapter.
void add_decoupled_case(const BenchmarkScene& s, const TimingPlan& frames, const std::string& filter, std::vector<BenchCase>& out) {
  const TrackingModels& m = s.models;
  if (selected("frame_decoupled", filter)) {
    BenchCase c = make_case("frame_decoupled", "one frame of the decoupled adapter (§5.2: features, RANSAC, Eq. 4 pose check, AUs on Eq. 7)",
                "frame_exhaustive_eq4", 100.0);
    TextureError e(m.basis, m.image, m.texture);
    DecoupledAdapter a(e, m.settings.decoupled);
    FrameCase{s, a, [](const AdaptResult& r, nlohmann::json& j) {
                add(j, "matches", r.matches);
                add(j, "inliers", r.inliers);
              }}
        .measure_into(c, frames);
    out.push_back(c);
  }
}

}  // namespace

std::vector<BenchCase> run_bench_cases(const BenchmarkScene& s, const TimingPlan& micro, const TimingPlan& frames,
                                       const std::string& filter) {
  check_bench_filter(filter);
  std::vector<BenchCase> out;
  add_warp_cases(s, micro, filter, out);
  add_evaluation_cases(s, micro, filter, out);
  add_aam_case(s, frames, filter, out);
  add_exhaustive_cases(s, frames, filter, out);
  add_decoupled_case(s, frames, filter, out);
  return out;
}

}  // namespace candide::cli
