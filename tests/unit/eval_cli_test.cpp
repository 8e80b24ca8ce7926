// `candide eval` end to end on a tiny synthetic sequence (made here by the synth engine
// from the test scene's skin texture): the report's files exist, errors.csv has a row per
// frame and method and a column per parameter, summary.json parses and agrees with
// errors.csv, the figures are real PNGs; and bad input is one sentence with exit code 1.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "candide/adapt/exhaustive_search.h"
#include "candide/eval/evaluation_report.h"
#include "candide/eval/face_relative_errors.h"
#include "candide/eval/sequence_evaluation.h"
#include "candide/eval/start_errors.h"
#include "candide/eval/tracking_errors.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/synth/synthetic_sequence.h"
#include "synthetic_scene.h"
#include "test_support.h"

using namespace candide;
namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 12;

// A 12-frame smooth sequence of the test scene, written as `candide synth` writes one.
std::string make_tiny_sequence(const std::string& name) {
  const Model& model = test::real_model();
  const std::string dir = test::temp_dir(name);
  test::SyntheticFace face(model);
  ShapeBasis basis(model, default_animation_units());
  cv::Mat skin, background;
  cv::cvtColor(face.skin, skin, cv::COLOR_GRAY2BGR);
  cv::cvtColor(face.background, background, cv::COLOR_GRAY2BGR);
  CpuFaceRenderer renderer(model, skin, face.skin_points);
  SynthSettings s;
  s.frames = kFrames;
  write_synthetic_sequence(dir, s, basis, test::typical_parameters(basis), background, renderer, nlohmann::json::object());
  return dir;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(test::read_text(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST(EvalCli, WritesAReportThatAgreesWithItself) {
  const std::string seq = make_tiny_sequence("eval_cli_seq");
  const std::string out = test::temp_dir("eval_cli_report");
  const auto r = test::run_candide("eval " + seq + " --methods aam,exhaustive,decoupled --train-frames 4 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("eval: exhaustive"), std::string::npos) << "progress on stderr: " << r.err;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  for (const char* f : {"errors.csv", "summary.json", "summary.md", "figure6.png", "vertex_error.png", "figures.gp"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;

  // errors.csv: a header, then one row per frame and method.
  const auto rows = read_csv(out + "/errors.csv");
  const std::vector<std::string> names = parameter_names(default_animation_units());
  std::vector<std::string> header = {"frame", "method", "status", "evaluations", "ms", "vertex_px"};
  header.insert(header.end(), names.begin(), names.end());
  ASSERT_EQ(rows.size(), 1u + 3 * kFrames);
  EXPECT_EQ(rows[0], header);
  const std::vector<std::string> methods = {"aam", "exhaustive", "decoupled"};
  std::map<std::string, std::vector<std::vector<double>>> values;  // method → rows of numbers (frames 1…)
  std::map<std::string, int> lost;
  std::map<std::string, double> evaluations;
  for (size_t k = 1; k < rows.size(); ++k) {
    const auto& row = rows[k];
    ASSERT_EQ(row.size(), header.size()) << "row " << k;
    const int frame = std::stoi(row[0]);
    EXPECT_EQ(frame, int(k - 1) / 3);
    EXPECT_EQ(row[1], methods[(k - 1) % 3]);
    if (frame == 0) {
      EXPECT_EQ(row[2], "key");
      // The start is the truth: its parameters exactly, its vertices up to truth.csv's printing.
      EXPECT_NEAR(std::stod(row[5]), 0.0, 1e-4);
      for (size_t c = 6; c < row.size(); ++c) EXPECT_EQ(std::stod(row[c]), 0.0) << header[c];
      continue;
    }
    EXPECT_TRUE(row[2] == "propagated" || row[2] == "lost") << row[2];
    lost[row[1]] += row[2] == "lost";
    evaluations[row[1]] += std::stod(row[3]);
    std::vector<double> v;
    for (size_t c = 5; c < row.size(); ++c) {
      v.push_back(std::stod(row[c]));
      EXPECT_TRUE(std::isfinite(v.back()));
      EXPECT_GE(v.back(), 0.0);
    }
    values[row[1]].push_back(v);
  }

  // summary.json: the statistics of those rows.
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out + "/summary.json"));
  EXPECT_EQ(j["frames"], kFrames);
  EXPECT_EQ(j["training"]["frame_count"], 4);
  EXPECT_EQ(j["method_order"], nlohmann::json(methods));
  for (const auto& m : methods) {
    SCOPED_TRACE(m);
    const auto& jm = j["methods"][m];
    EXPECT_EQ(jm["frames"], kFrames - 1);
    EXPECT_EQ(jm["lost_count"], lost[m]);
    EXPECT_NEAR(jm["evaluations_per_frame"].get<double>(), evaluations[m] / (kFrames - 1), 1e-9);
    EXPECT_GT(jm["evaluations_per_frame"].get<double>(), 0);
    for (size_t c = 0; c < names.size() + 1; ++c) {
      const std::string name = c == 0 ? "vertex_px" : names[c - 1];
      std::vector<double> column;
      for (const auto& v : values[m]) column.push_back(v[c]);
      const Statistics s = statistics(column);
      const auto& js = jm["errors"][name];
      // errors.csv holds six significant digits.
      EXPECT_NEAR(js["mean"].get<double>(), s.mean, 1e-5 * (1 + s.mean)) << name;
      EXPECT_NEAR(js["median"].get<double>(), s.median, 1e-5 * (1 + s.median)) << name;
      EXPECT_NEAR(js["max"].get<double>(), s.max, 1e-5 * (1 + s.max)) << name;
    }
  }
  // The start's own errors: from the truth, none, as made and as tracked from.
  for (const char* which : {"as_made", "tracked_from"}) {
    SCOPED_TRACE(which);
    const auto& s = j["start_errors"][which];
    ASSERT_TRUE(s.is_object()) << j["start_errors"].dump();
    for (const auto& name : names) EXPECT_EQ(s["errors"][name].get<double>(), 0.0) << name;
    EXPECT_NEAR(s["vertex_fraction_of_eye_distance"].get<double>(), 0.0, 1e-5);
  }
  // The worst frame of each statistic is the frame whose row holds its max.
  for (const auto& m : methods) {
    const auto& ry = j["methods"][m]["errors"]["ry"];
    const int worst = ry["worst_frame"];
    ASSERT_GE(worst, 1);
    EXPECT_NEAR(values[m][worst - 1][2], ry["max"].get<double>(), 1e-5 * (1 + ry["max"].get<double>())) << m;
  }
  const std::string md = test::read_text(out + "/summary.md");
  EXPECT_NE(md.find("frames 0–3"), std::string::npos) << md;
  EXPECT_NE(md.find("## The start's errors at frame 0"), std::string::npos) << md;
  EXPECT_NE(md.find("| exhaustive |"), std::string::npos) << md;
  EXPECT_NE(md.find("![figure6.png](figure6.png)"), std::string::npos) << md;

  // The figures are images of the size the script asks for.
  const cv::Mat fig = cv::imread(out + "/figure6.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(fig.empty());
  EXPECT_EQ(fig.size(), cv::Size(1200, 860));
  cv::Scalar mean, stddev;
  cv::meanStdDev(fig, mean, stddev);
  EXPECT_GT(stddev[0], 10) << "a blank image";
  const cv::Mat vertex = cv::imread(out + "/vertex_error.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(vertex.empty());
  EXPECT_EQ(vertex.size(), cv::Size(1000, 420));
}

// A start that is the truth moved by known amounts (2° of pitch, 0.1 of one AU, 3 px right):
// the report's start errors at frame 0, as made and as tracked from (nothing refines it), are
// those amounts, and the vertex error is the distance of the moved mesh from the true one.
TEST(EvalStartErrors, AKnownPerturbationIsReportedAsItsOffset) {
  const std::string seq_dir = make_tiny_sequence("eval_start_offset_seq");
  const Model& model = test::real_model();
  const GroundTruthSequence seq = read_ground_truth_sequence(seq_dir, model);
  EvaluationSettings settings;
  settings.methods = {Method::exhaustive};
  settings.train_frames = 3;
  ShapeBasis basis(model, seq.truth.au_codes);
  basis.set_shape_parameters(seq.sigma);
  // Any start path but the truth's, given the moved fit under the true σ (a given fit is not
  // refined, so as made and as tracked from are the same).
  settings.start.kind = StartKind::landmarks;
  Eigen::VectorXd moved = seq.truth.rows[0].b;
  moved[0] += 2;
  moved[kPoseParams + 1] += 0.1;
  moved[3] += 3;
  settings.start.request.choice = StartChoice::given_fit;
  settings.start.request.fit = parameters_to_fit(moved, basis);
  settings.start.request.review = false;
  SequenceEvaluation evaluation(model, seq, settings);
  EvaluationReport report;
  report.sequence = &seq;
  report.settings = &evaluation.settings();
  report.training = &evaluation.training();
  report.model = &model;
  report.runs.push_back(evaluation.run(Method::exhaustive));

  const double moved_px =
      (project_parameters(moved, basis) - seq.truth.vertices[0]).colwise().norm().mean();
  ASSERT_GT(moved_px, 2.0);
  const nlohmann::json j = nlohmann::json::parse(summary_json(report));
  const std::vector<std::string> names = parameter_names(seq.truth.au_codes);
  for (const char* which : {"as_made", "tracked_from"}) {
    SCOPED_TRACE(which);
    const auto& s = j["start_errors"][which];
    for (size_t i = 0; i < names.size(); ++i) {
      const double expected = i == 0 ? 2.0 : i == 3 ? 3.0 : i == kPoseParams + 1 ? 0.1 : 0.0;
      EXPECT_NEAR(s["errors"][names[i]].get<double>(), expected, 1e-9) << names[i];
    }
    EXPECT_NEAR(s["vertex_px"].get<double>(), moved_px, 1e-4);
    EXPECT_NEAR(s["vertex_fraction_of_eye_distance"].get<double>(), moved_px / eye_centre_distance(seq.truth.vertices[0]), 1e-6);
  }
}

// A pure translation of the start by (3, 4) px moves every vertex 5 px: that is its error.
TEST(EvalStartErrors, ATranslatedStartIsFivePixelsOffAtEveryVertex) {
  const std::string seq_dir = make_tiny_sequence("eval_start_shift_seq");
  const Model& model = test::real_model();
  const GroundTruthSequence seq = read_ground_truth_sequence(seq_dir, model);
  Eigen::VectorXd b = seq.truth.rows[0].b;
  b[3] += 3;
  b[4] -= 4;
  const StartError e = start_error(seq, model, b, Eigen::VectorXd());
  EXPECT_NEAR(e.errors.vertex_px, 5.0, 1e-4);  // truth.csv's vertices are printed to 1e-6 px
  EXPECT_NEAR(e.vertex_fraction, 5.0 / eye_centre_distance(seq.truth.vertices[0]), 1e-5);
  EXPECT_NEAR(start_error(seq, model, Eigen::VectorXd(), Eigen::VectorXd()).errors.vertex_px, 0.0, 1e-4);
}

TEST(EvalCli, SearchPaperRunsSection51AsWritten) {
  // §5.1 as written costs n = dim·N·T (+ n_refi when the exploration moved) per frame, with
  // N = 11 and dim = 12 here; the default's first sweep has N = 7 and its finer levels add
  // sweeps, so its counts do not fit that form. The report says which search ran.
  const std::string seq = make_tiny_sequence("eval_cli_search_seq");
  const ExhaustiveSettings paper = paper_exhaustive_settings();
  const long per_step = long(kPoseParams + default_animation_units().size()) * paper.values;
  std::map<std::string, int> fits;  // search → frames whose count has the form dim·N·T (+ n_refi)
  for (const std::string search : {"paper", "default"}) {
    SCOPED_TRACE(search);
    const std::string out = test::temp_dir("eval_cli_search_" + search);
    const auto r = test::run_candide("eval " + seq + " --methods exhaustive --search " + search +
                                     " --train-frames 4 --gnuplot /nonexistent -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = read_csv(out + "/errors.csv");
    ASSERT_EQ(rows.size(), 1u + kFrames);
    for (size_t k = 2; k < rows.size(); ++k) {  // frames 1…
      const long n = std::stol(rows[k][3]);
      const long rest = n % per_step;
      fits[search] += n >= per_step && (rest == 0 || rest == paper.refinement_values);
    }
    const std::string stated = nlohmann::json::parse(test::read_text(out + "/summary.json"))["exhaustive_search"];
    EXPECT_EQ(stated.find("as written") != std::string::npos, search == "paper") << stated;
    EXPECT_NE(test::read_text(out + "/summary.md").find(stated), std::string::npos);
  }
  EXPECT_EQ(fits["paper"], kFrames - 1);
  EXPECT_LT(fits["default"], kFrames - 1);
  // A value it does not know is refused by the option parser, before any work.
  const auto bad = test::run_candide("eval " + seq + " --search fastest -o " + test::temp_dir("eval_cli_search_bad"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--search"), std::string::npos) << bad.err;
}

TEST(EvalCli, WithoutGnuplotItSaysSoAndWritesTheRest) {
  const std::string seq = make_tiny_sequence("eval_cli_nognuplot");
  const std::string out = test::temp_dir("eval_cli_nognuplot_report");
  const auto r = test::run_candide("eval " + seq + " --methods aam --train-frames 2 --gnuplot /no/such/gnuplot -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("/no/such/gnuplot') is not installed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out + "/errors.csv"));
  EXPECT_FALSE(fs::exists(out + "/figure6.png"));
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out + "/summary.json"));
  EXPECT_TRUE(j["figures"].empty());
  EXPECT_NE(j["figure_note"].get<std::string>().find("not installed"), std::string::npos);
}

TEST(EvalCli, BadInputIsOneSentenceAndExitOne) {
  const std::string seq = make_tiny_sequence("eval_cli_bad");
  const std::string out = test::temp_dir("eval_cli_bad_report");
  test::expect_one_sentence_exit_1("eval /no/such/sequence -o " + out, "/no/such/sequence");
  test::expect_one_sentence_exit_1("eval " + seq + " --methods aam,kalman -o " + out, "'kalman'");
  test::expect_one_sentence_exit_1("eval " + seq + " --train-frames 13 -o " + out, "--train-frames 13");
  test::expect_one_sentence_exit_1("eval " + seq + " --train-frames 0 -o " + out, "--train-frames 0");

  // A truth.csv cut in the middle of a row.
  const std::string cut = test::temp_dir("eval_cli_cut");
  fs::copy(seq, cut, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::string truth = test::read_text(cut + "/truth.csv");
  test::write_text(cut + "/truth.csv", truth.substr(0, truth.size() * 2 / 3));
  test::expect_one_sentence_exit_1("eval " + cut + " -o " + out, "truth.csv");

  // Vertices that are not the projection of the parameters: the truth is inconsistent.
  const std::string moved = test::temp_dir("eval_cli_moved");
  fs::copy(seq, moved, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  FrameTable t = read_frame_table(moved + "/truth.csv");
  t.rows[5].b[3] += 3;
  write_frame_table(moved + "/truth.csv", t);
  test::expect_one_sentence_exit_1("eval " + moved + " -o " + out, "frame 5");

  // One image fewer than the truth describes.
  const std::string short_seq = test::temp_dir("eval_cli_short");
  fs::copy(seq, short_seq, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(short_seq + "/frames/" + synthetic_frame_name(kFrames - 1));
  test::expect_one_sentence_exit_1("eval " + short_seq + " -o " + out, "11 images");

  // No synth.json: an unfinished sequence.
  const std::string unfinished = test::temp_dir("eval_cli_unfinished");
  fs::copy(seq, unfinished, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(unfinished + "/synth.json");
  test::expect_one_sentence_exit_1("eval " + unfinished + " -o " + out, "synth.json");
  EXPECT_FALSE(fs::exists(out + "/errors.csv")) << "nothing written for bad input";
}
