// Saving and loading a 100 000-frame project (the target: under two seconds each), with the
// naive nlohmann::json way beside it in the same run: build the whole document as a DOM and
// dump it; parse the whole text into a DOM and walk it.
// Run: build/tests/candide_bench --benchmark_filter=Project
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench_fixtures.h"
#include "candide/io/atomic_file.h"
#include "candide/io/fit_json.h"
#include "candide/io/project_file.h"

using namespace candide;

namespace {

constexpr int kFrames = 100000;

// A project like one the tracker leaves (bench_fixtures.h), with the project-wide fields a
// tracked one also carries.
const Project& big_project() {
  static const Project p = [] {
    Project q = bench::tracked_project(kFrames, {"Jaw drop", "Lip stretcher", "Lip corner depressor",
                                                 "Upper lip raiser", "Brow lowerer", "Outer brow raiser"});
    q.model_sha256 = std::string(64, 'a');
    q.sigma["Head height"] = 0.0125;
    return q;
  }();
  return p;
}

std::string bench_path(const char* name) { return bench::bench_folder("candide_project_bench") + "/" + name; }

// ---- the naive baseline: a DOM of the whole project
std::string naive_project_text(const Project& p) {
  nlohmann::json j;
  j["format_version"] = Project::kFormatVersion;
  j["media"] = {{"path", p.media_path}, {"frame_count", p.media_frame_count}, {"hash", p.media_hash}};
  j["model"] = {{"path", p.model_path}, {"sha256", p.model_sha256}};
  j["sigma"] = p.sigma;
  j["adapter"] = {{"method", to_string(p.adapter.method)}, {"error", p.adapter.error}, {"free_units", p.adapter.free_units}};
  j["trained_models_dir"] = p.trained_models_dir;
  j["frames"] = nlohmann::json::array();
  for (const auto& f : p.frames) {
    nlohmann::json fit = fit_to_json(f.fit);
    fit.erase("su");
    j["frames"].push_back({{"frame", f.frame},
                           {"status", to_string(f.status)},
                           {"source", to_string(f.source)},
                           {"error", std::isfinite(f.error) ? nlohmann::json(f.error) : nlohmann::json(nullptr)},
                           {"fit", fit}});
  }
  return j.dump(1) + "\n";
}

Project naive_project_from_text(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  Project p;
  p.media_path = j.at("media").at("path").get<std::string>();
  p.media_frame_count = j.at("media").at("frame_count").get<int>();
  for (const auto& f : j.at("frames")) {
    ProjectFrame pf;
    pf.frame = f.at("frame").get<int>();
    pf.status = frame_status_from_string(f.at("status").get<std::string>());
    pf.source = parse_record_source(f.at("source").get<std::string>()).value();
    if (!f.at("error").is_null()) pf.error = f.at("error").get<double>();
    pf.fit = fit_from_json(f.at("fit"), "bench");
    p.frames.push_back(std::move(pf));
  }
  return p;
}

}  // namespace

static void BM_ProjectSave100k(benchmark::State& state) {
  const Project& p = big_project();
  const std::string path = bench_path("save.json");
  for (auto _ : state) save_project(path, p);
  state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_ProjectSave100k)->Unit(benchmark::kMillisecond);

static void BM_ProjectSave100kNaiveDomBaseline(benchmark::State& state) {
  const Project& p = big_project();
  const std::string path = bench_path("save_naive.json");
  for (auto _ : state) write_file_atomically(path, naive_project_text(p), true);
  state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_ProjectSave100kNaiveDomBaseline)->Unit(benchmark::kMillisecond);

static void BM_ProjectLoad100k(benchmark::State& state) {
  const std::string path = bench_path("load.json");
  save_project(path, big_project());
  for (auto _ : state) {
    Project q = load_project(path);
    benchmark::DoNotOptimize(q.frames.data());
  }
}
BENCHMARK(BM_ProjectLoad100k)->Unit(benchmark::kMillisecond);

static void BM_ProjectLoad100kNaiveDomBaseline(benchmark::State& state) {
  const std::string path = bench_path("load_naive.json");
  save_project(path, big_project());
  for (auto _ : state) {
    Project q = naive_project_from_text(read_text_file(path, "project"));
    benchmark::DoNotOptimize(q.frames.data());
  }
}
BENCHMARK(BM_ProjectLoad100kNaiveDomBaseline)->Unit(benchmark::kMillisecond);
