#pragma once
// What `candide bench` measures: each case is one operation timed on the real scene, with
// the naive baseline it is compared to (another case of the same run) and the paper's
// figure for it (Dornaika & Ahlberg §2.2 and §5, on a 1.5 GHz PC), when the paper gives one.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/bench_timing.h"
#include "bench/benchmark_scene.h"

namespace candide::cli {

struct BenchCase {
  std::string name;
  std::string what;      // one line: what one operation is
  std::string baseline;  // the case this one is compared to, or empty
  double paper_ms = 0;   // the paper's time for the same operation; 0 when it gives none
  long paper_evaluations = 0;  // the paper's evaluations per frame (538), 0 when not a frame
  Measurement timing;
  // Adapter frames: counted over one sweep of the scene's frames, outside the timing.
  bool per_frame = false;
  nlohmann::json counts = nlohmann::json::object();
  double evaluations_per_frame() const;
};

// The cases whose name contains one of the comma-separated words of `filter` (all when it
// is empty), measured in this order: warps, evaluations, adapter frames.
std::vector<BenchCase> run_bench_cases(const BenchmarkScene& scene, const TimingPlan& micro, const TimingPlan& frames,
                                       const std::string& filter);

// Throws InputError when `filter` selects no case.
void check_bench_filter(const std::string& filter);

// The case names, for the help text and to reject a filter that matches nothing.
const std::vector<std::string>& bench_case_names();

}  // namespace candide::cli
