#include "cli/bench_report.h"

#include <cstdio>
#include <string>

namespace candide::cli {

namespace {

const BenchCase* find(const std::vector<BenchCase>& cases, const std::string& name) {
  for (const auto& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

// "8.12 µs" below a millisecond, "7.70 ms" above.
std::string time_text(double us) {
  char s[32];
  if (us < 1000) std::snprintf(s, sizeof s, "%.2f us", us);
  else std::snprintf(s, sizeof s, "%.2f ms", us / 1000);
  return s;
}

std::string ratio_text(double r) {
  char s[32];
  std::snprintf(s, sizeof s, r >= 100 ? "%.0fx" : "%.1fx", r);
  return s;
}

}  // namespace

nlohmann::json bench_json(const std::vector<BenchCase>& cases, const nlohmann::json& context) {
  nlohmann::json j = context;
  j["paper"] = {{"machine", "1500 MHz PC (Dornaika & Ahlberg, sections 2.2 and 5)"},
                {"warp_ms", 0.3},
                {"evaluation_eq4_ms", 0.6},
                {"evaluation_eq7_ms", 0.3},
                {"evaluations_per_frame", 538},
                {"exhaustive_eq4_frame_ms", 322},
                {"exhaustive_eq7_frame_ms", 161},
                {"decoupled_frame_ms", 100}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : cases) {
    const TimeStats& t = c.timing.stats;
    nlohmann::json e = {{"name", c.name},
                        {"what", c.what},
                        {"median_us", t.median},
                        {"min_us", t.min},
                        {"max_us", t.max},
                        {"p25_us", t.p25},
                        {"p75_us", t.p75},
                        {"mad_us", t.mad},
                        {"wall_median_us", t.wall_median},
                        {"repetitions", c.timing.repetitions},
                        {"iterations_per_repetition", c.timing.iterations_per_repetition},
                        {"counts", c.counts}};
    if (c.per_frame) e["evaluations_per_frame"] = c.evaluations_per_frame();
    if (!c.baseline.empty()) {
      e["baseline"] = c.baseline;
      if (const BenchCase* b = find(cases, c.baseline)) {
        e["baseline_median_us"] = b->timing.stats.median;
        e["speedup_over_baseline"] = b->timing.stats.median / t.median;
      }
    }
    if (c.paper_ms > 0) {
      e["paper_ms"] = c.paper_ms;
      e["speedup_over_paper"] = c.paper_ms * 1000 / t.median;
    }
    if (c.paper_evaluations > 0) e["paper_evaluations_per_frame"] = c.paper_evaluations;
    list.push_back(e);
  }
  j["cases"] = list;
  return j;
}

void print_bench_table(std::ostream& out, const std::vector<BenchCase>& cases, const nlohmann::json& context) {
  out << "Scene: " << context["scene"]["media"].get<std::string>() << " frames "
      << context["scene"]["first_frame"].get<int>() << ".."
      << context["scene"]["first_frame"].get<int>() + context["scene"]["frames"].get<int>() - 1 << ", "
      << context["scene"]["pixels"].get<int>() << "-pixel normalised image, " << context["scene"]["texture_modes"].get<int>()
      << " texture modes\n"
      << "Time: " << context["clock"].get<std::string>() << "; load average " << context["load_average"].get<std::string>()
      << " at start\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %11s %23s %11s %9s   %-22s %11s %9s %9s %9s\n", "case", "median", "p25 .. p75",
                "min", "evals", "baseline", "its median", "speed-up", "paper", "vs paper");
  out << line;
  for (const auto& c : cases) {
    const TimeStats& t = c.timing.stats;
    const std::string spread = time_text(t.p25) + " .. " + time_text(t.p75);
    std::string evals = "", base = "", base_t = "", base_r = "", paper = "", paper_r = "";
    if (c.per_frame) {
      char s[32];
      std::snprintf(s, sizeof s, "%.0f", c.evaluations_per_frame());
      evals = s;
    }
    if (const BenchCase* b = c.baseline.empty() ? nullptr : find(cases, c.baseline)) {
      base = b->name;
      base_t = time_text(b->timing.stats.median);
      base_r = ratio_text(b->timing.stats.median / t.median);
    }
    if (c.paper_ms > 0) {
      paper = time_text(c.paper_ms * 1000);
      paper_r = ratio_text(c.paper_ms * 1000 / t.median);
    }
    std::snprintf(line, sizeof line, "%-26s %11s %23s %11s %9s   %-22s %11s %9s %9s %9s\n", c.name.c_str(),
                  time_text(t.median).c_str(), spread.c_str(), time_text(t.min).c_str(), evals.c_str(), base.c_str(),
                  base_t.c_str(), base_r.c_str(), paper.c_str(), paper_r.c_str());
    out << line;
  }
  out << "\nspeed-up: the baseline's median over ours; vs paper: the paper's time (1500 MHz PC) over ours.\n"
         "evals: error evaluations per frame, counted (the paper's exhaustive search: 538 = 12·11·4 + 10).\n";
}

}  // namespace candide::cli
