// `candide eval SEQ --annotate` (issue 27) end to end on a short independent-truth sequence
// with a cut to black and an occlusion: the simulated person reaches the target, the oracle's picks need no more
// corrections than every N-th frame, and the interpolation baseline with every frame a key is
// the truth itself; bad options are one sentence with exit code 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "candide/eval/annotation_truth.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/eval/interpolation_baseline.h"
#include "test_support.h"

using namespace candide;

namespace {

constexpr int kFrames = 24;

std::string audrey() { return std::string(CANDIDE_ASSETS_DIR) + "/media/audrey.jpg"; }

// 24 frames of fast motion, the truth placed upright on its own (not the photo's fit), black
// over 10–12 (10:13), the lower face hidden over 14–19.
const std::string& black_span_sequence() {
  static const std::string dir = [] {
    const std::string d = test::temp_dir("annotate_seq");
    auto r = test::run_candide("fit " + audrey() + " --detect -o " + d + "/fit.json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = test::run_candide("synth --image " + audrey() + " --fit " + d + "/fit.json --truth-pose upright --frames " +
                          std::to_string(kFrames) + " --motion fast --black-frames 10:13 --occlude 14:20 --renderer cpu -o " + d + "/seq");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d + "/seq";
  }();
  return dir;
}

const nlohmann::json* find_run(const nlohmann::json& summary, const std::string& tool, const std::string& pick) {
  for (const auto& run : summary["runs"])
    if (run["tool"] == tool && run["pick"] == pick) return &run;
  return nullptr;
}

}  // namespace

TEST(EvalAnnotate, OracleReachesTheTargetInNoMoreCorrectionsThanUniform) {
  const std::string out = test::temp_dir("annotate_report");
  // A budget of 10 for the 21 counted frames, most of them above the target after the first
  // track: reached only when the re-propagation carries each correction to the frames around it.
  const auto r = test::run_candide("eval " + black_span_sequence() + " --annotate --pick oracle,uniform --every 8 --budget 10 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(out + "/annotate_summary.json"));
  EXPECT_EQ(summary["frames"], kFrames);
  EXPECT_EQ(summary["counted_frames"], kFrames - 3) << "the black frames have nothing to annotate";
  const double target = summary["target_d"];
  const nlohmann::json* oracle = find_run(summary, "candide", "oracle");
  const nlohmann::json* uniform = find_run(summary, "candide", "uniform");
  ASSERT_TRUE(oracle && uniform) << summary.dump(1);
  // The track alone does not reach the target (so the loop has work), the corrections do.
  // (null: some counted frame has no fit at all, the worst there is)
  const nlohmann::json& start_worst = (*oracle)["start_worst_d"];
  if (!start_worst.is_null()) {
    EXPECT_GT(double(start_worst), target);
  }
  EXPECT_GT(int((*oracle)["corrections"]), 0);
  EXPECT_GT(int((*oracle)["frames_tracked"]), 0) << "the corrections were re-propagated";
  ASSERT_TRUE((*oracle)["reached"]) << oracle->dump(1);
  ASSERT_FALSE((*oracle)["worst_d"].is_null());
  EXPECT_LE(double((*oracle)["worst_d"]), target) << "every counted frame within the target after the loop";
  EXPECT_EQ(int((*oracle)["above_target"]), 0);
  if ((*uniform)["reached"]) EXPECT_LE(int((*oracle)["corrections"]), int((*uniform)["corrections"])) << summary.dump(1);
  else EXPECT_LT(int((*oracle)["corrections"]), int((*uniform)["corrections"])) << summary.dump(1);
  // The baseline beside it, run to the target with the same picks.
  for (const char* pick : {"oracle", "uniform"}) {
    const nlohmann::json* b = find_run(summary, "interpolation", pick);
    ASSERT_TRUE(b) << pick;
    EXPECT_TRUE((*b)["reached"]) << b->dump(1);
    EXPECT_GT(int((*b)["corrections"]), 0) << pick;
  }
  EXPECT_FALSE(test::read_text(out + "/annotate.csv").empty());
}

TEST(EvalAnnotate, InterpolationWithEveryFrameAKeyIsTheTruth) {
  const Model& model = test::real_model();
  const GroundTruthSequence sequence = read_ground_truth_sequence(black_span_sequence(), model);
  const AnnotationTruth truth = annotation_truth(sequence);
  InterpolationTool tool(truth);
  for (double e : tool.errors()) EXPECT_TRUE(std::isinf(e)) << "no key, no points";
  for (int f = 0; f < truth.frame_count(); ++f) tool.correct(f);
  for (double e : tool.errors()) EXPECT_EQ(e, 0.0);
  // Two keys: the frame halfway between them holds the mean of their points.
  InterpolationTool two(truth);
  two.correct(0);
  two.correct(8);
  EXPECT_TRUE(two.points(4).isApprox(0.5 * (truth.vertices[0] + truth.vertices[8]), 1e-12));
  EXPECT_TRUE(two.points(20).isApprox(truth.vertices[8], 1e-12)) << "held at the last key";
}

TEST(EvalAnnotate, BadOptionsAreOneSentence) {
  const std::string seq = black_span_sequence(), out = test::temp_dir("annotate_bad");
  test::expect_one_sentence_exit_1("eval " + seq + " --annotate --pick sideways -o " + out, "--pick wants review, oracle or uniform");
  test::expect_one_sentence_exit_1("eval " + seq + " --annotate --pick oracle,oracle -o " + out, "twice");
  test::expect_one_sentence_exit_1("eval " + seq + " --annotate --target 0 -o " + out, "--target must be");
  test::expect_one_sentence_exit_1("eval " + seq + " --annotate --budget 0 -o " + out, "--budget must be");
  test::expect_one_sentence_exit_1("eval " + seq + " --pick oracle -o " + out, "belongs to --annotate");
  test::expect_one_sentence_exit_1("eval " + seq + " --annotate --start truth -o " + out, "--annotate starts as a user starts");
}
