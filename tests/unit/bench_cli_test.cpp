// `candide bench --json`: every case is there with a positive, ordered spread of times, and
// the evaluation counts agree with the adapters' settings (no timing thresholds: speed is
// the benchmark's business, not a test's).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "candide/adapt/decoupled_adapter.h"
#include "candide/adapt/directed_search.h"
#include "candide/adapt/exhaustive_search.h"
#include "candide/geometry/projection.h"
#include "test_support.h"

namespace candide {
namespace {

using nlohmann::json;

// One run shared by the tests (it takes a while). No assertion runs inside the static
// initialiser: the run is kept as it came, and the first test checks it.
struct BenchRun {
  test::CommandResult result;
  json output;
};
const BenchRun& bench_run() {
  static const BenchRun run = [] {
    BenchRun b;
    b.result = test::run_candide("bench --json --repetitions 3");
    b.output = json::parse(b.result.out, nullptr, false);
    return b;
  }();
  return run;
}
const json& bench_output() { return bench_run().output; }

TEST(BenchCli, RunsAndPrintsJson) {
  EXPECT_EQ(bench_run().result.exit_code, 0) << bench_run().result.err;
  EXPECT_TRUE(bench_output().is_object()) << bench_run().result.out;
}

const json& find_case(const std::string& name) {
  static const json none;
  for (const auto& c : bench_output()["cases"])
    if (c["name"] == name) return c;
  ADD_FAILURE() << "no case " << name;
  return none;
}

TEST(BenchCli, EveryCaseHasAPositiveOrderedSpread) {
  ASSERT_TRUE(bench_output().is_object());
  for (const char* name : {"warp", "warp_sample_only", "warp_per_triangle", "eval_eq4", "eval_eq7", "frame_aam",
                           "frame_exhaustive_eq7", "frame_exhaustive_eq7_paper", "frame_exhaustive_eq4",
                           "frame_decoupled"}) {
    SCOPED_TRACE(name);
    const json& c = find_case(name);
    ASSERT_TRUE(c.is_object());
    EXPECT_EQ(c["repetitions"], 3);
    EXPECT_GT(c["iterations_per_repetition"].get<long>(), 0);
    EXPECT_GT(c["median_us"].get<double>(), 0);
    EXPECT_LE(c["min_us"].get<double>(), c["p25_us"].get<double>());
    EXPECT_LE(c["p25_us"].get<double>(), c["median_us"].get<double>());
    EXPECT_LE(c["median_us"].get<double>(), c["p75_us"].get<double>());
    EXPECT_LE(c["p75_us"].get<double>(), c["max_us"].get<double>());
    EXPECT_GE(c["mad_us"].get<double>(), 0);
    EXPECT_GT(c["wall_median_us"].get<double>(), 0);
  }
}

TEST(BenchCli, BaselinesAndPaperFiguresSitBesideOurs) {
  // Which figure of the paper goes with which case (§2.2 and §5.1–5.2).
  const std::map<std::string, double> paper = {{"warp", 0.3},
                                               {"eval_eq4", 0.6},
                                               {"eval_eq7", 0.3},
                                               {"frame_exhaustive_eq4", 322},
                                               {"frame_exhaustive_eq7", 161},
                                               {"frame_exhaustive_eq7_paper", 161},
                                               {"frame_decoupled", 100}};
  for (const auto& [name, ms] : paper) {
    const json& c = find_case(name);
    EXPECT_DOUBLE_EQ(c["paper_ms"].get<double>(), ms) << name;
    EXPECT_GT(c["speedup_over_paper"].get<double>(), 0) << name;
  }
  // The speed-ups are checked against each other, not recomputed by the formula that made
  // them: two cases with the same paper figure rank as their medians do, and the speed-up
  // over a baseline agrees with the two cases' speed-ups over the paper (a unit slip, an
  // inverted ratio or the wrong median in either field breaks the agreement).
  const json& eq7 = find_case("frame_exhaustive_eq7");
  const json& eq7_paper = find_case("frame_exhaustive_eq7_paper");
  EXPECT_EQ(eq7["speedup_over_paper"].get<double>() > eq7_paper["speedup_over_paper"].get<double>(),
            eq7["median_us"].get<double>() < eq7_paper["median_us"].get<double>());
  for (const char* name : {"frame_exhaustive_eq7", "frame_exhaustive_eq7_paper", "frame_decoupled"}) {
    const json& c = find_case(name);
    const json& base = find_case("frame_exhaustive_eq4");
    const double via_paper = c["speedup_over_paper"].get<double>() / base["speedup_over_paper"].get<double>() *
                             base["paper_ms"].get<double>() / c["paper_ms"].get<double>();
    EXPECT_NEAR(c["speedup_over_baseline"].get<double>() / via_paper, 1.0, 1e-6) << name;
  }
  const std::map<std::string, std::string> baseline = {{"warp", "warp_per_triangle"},
                                                       {"eval_eq7", "eval_eq4"},
                                                       {"frame_exhaustive_eq7", "frame_exhaustive_eq4"},
                                                       {"frame_exhaustive_eq7_paper", "frame_exhaustive_eq4"},
                                                       {"frame_decoupled", "frame_exhaustive_eq4"},
                                                       {"frame_aam", "frame_exhaustive_eq4"}};
  for (const auto& [name, base] : baseline) {
    const json& c = find_case(name);
    EXPECT_EQ(c["baseline"], base) << name;
    EXPECT_DOUBLE_EQ(c["baseline_median_us"].get<double>(), find_case(base)["median_us"].get<double>()) << name;
    EXPECT_GT(c["speedup_over_baseline"].get<double>(), 0) << name;
  }
  EXPECT_EQ(find_case("frame_exhaustive_eq4")["paper_evaluations_per_frame"], 538);
}

TEST(BenchCli, AnEvaluationCaseCountsOneEvaluationPerCall) {
  for (const char* name : {"eval_eq4", "eval_eq7"}) {
    const json& counts = find_case(name)["counts"];
    EXPECT_GT(counts["calls"].get<long>(), 0) << name;
    EXPECT_EQ(counts["evaluations"], counts["calls"]) << name;
  }
}

TEST(BenchCli, ExhaustiveCountsFollowThePapersFormula) {
  // n = dim(b)·N·T + n_refi points scored per frame, summed over the scene's frames; the
  // refinement runs on the frames where the exploration moved (T > 1). Our default adds its
  // fine levels' sweeps, each scoring Nf values of every parameter but the centre, already
  // known, the pattern moves tried after the sweeps that moved and the Newton step tried at
  // each level's end (at most one a level). The evaluations are the points less those scored before in the same frame
  // (exhaustive_search_scores.h): some in our default, none in the paper's preset.
  const ExhaustiveSettings paper = paper_exhaustive_settings(), ours;
  const int dim = kPoseParams + static_cast<int>(default_animation_units().size());
  for (const char* name : {"frame_exhaustive_eq7", "frame_exhaustive_eq7_paper", "frame_exhaustive_eq4"}) {
    SCOPED_TRACE(name);
    const bool is_paper = std::string(name) != "frame_exhaustive_eq7";
    const ExhaustiveSettings& es = is_paper ? paper : ours;
    const json& c = find_case(name)["counts"];
    const long frames = c["frames"], steps = c["steps"], refined = c["refined_frames"], fine = c["fine_steps"];
    EXPECT_EQ(c["paper_settings"].get<bool>(), is_paper);
    EXPECT_EQ(c["parameters"], dim);
    EXPECT_EQ(c["values"], es.values);
    EXPECT_GT(frames, 0);
    EXPECT_GE(steps, frames);  // T ≥ 1 on every frame
    EXPECT_LE(refined, frames);
    const long per_fine_sweep = es.fine_levels > 0 ? dim * (es.fine_values - es.fine_values % 2) : 0;
    if (is_paper) EXPECT_EQ(fine, 0);
    else EXPECT_GE(fine, frames * es.fine_levels);  // every level sweeps at least once
    const long points = c["points"], reused = c["reused"], pattern = c["pattern_points"];
    if (is_paper) EXPECT_EQ(pattern, 0);
    else EXPECT_LE(pattern, es.fine_pattern_moves * fine);  // at most that many after each sweep
    const long newton = c["newton_points"];
    if (is_paper) EXPECT_EQ(newton, 0);
    else EXPECT_LE(newton, es.fine_levels * frames);
    EXPECT_EQ(points, dim * es.values * steps + es.refinement_values * refined + per_fine_sweep * fine + pattern +
                          newton);
    EXPECT_EQ(c["evaluations"].get<long>(), points - reused);
    if (is_paper) EXPECT_EQ(reused, 0);
    else EXPECT_GT(reused, 0);
    EXPECT_DOUBLE_EQ(find_case(name)["evaluations_per_frame"].get<double>(), double(c["evaluations"]) / double(frames));
  }
}

TEST(BenchCli, AamAndDecoupledCountsFitTheirSettings) {
  const DirectedSettings directed;
  const json& aam = find_case("frame_aam")["counts"];
  const long frames = aam["frames"], iterations = aam["iterations"], evaluations = aam["evaluations"];
  // One evaluation at the start of each frame, then per iteration between 1 (a full step
  // accepted) and step_halvings (none accepted) evaluations.
  EXPECT_GE(evaluations, frames + iterations);
  EXPECT_LE(evaluations, frames + iterations * directed.step_halvings);

  const DecoupledSettings decoupled;
  const json& d = find_case("frame_decoupled")["counts"];
  // At least: the previous pose scored on Eq. 4, then one sweep of the AU search, whose
  // centre b, one of each parameter's values, is scored once when the search reuses scores.
  const long units = long(default_animation_units().size()), N = decoupled.animation.values;
  const long per_frame = 1 + (decoupled.animation.reuse_scores ? units * (N - 1) + 1 : units * N);
  EXPECT_GE(d["evaluations"].get<long>(), d["frames"].get<long>() * per_frame);
  EXPECT_GT(d["matches"].get<long>(), 0);
  EXPECT_LE(d["inliers"].get<long>(), d["matches"].get<long>());
}

TEST(BenchCli, AFilterMatchingNoCaseIsOneSentence) {
  const test::CommandResult r = test::run_candide("bench --filter no_such_case");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--filter 'no_such_case' matches none of the benchmark cases."), std::string::npos) << r.err;
}

TEST(BenchCli, AMissingMediaFileIsNamed) {
  const test::CommandResult r = test::run_candide("bench --media /nonexistent/clip.mp4");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("/nonexistent/clip.mp4"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace candide
