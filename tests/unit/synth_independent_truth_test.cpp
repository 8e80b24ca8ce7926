// `candide synth --truth-pose`: the truth is placed independently of the photo's fit, which
// only textures the mesh. An upright truth is upright with its mouth closed (the truth file
// says so), its σ is the prior's draw, and its frame 0, warped at the TRUE fit, gives back the
// photo's texture as the photo's fit samples it: the frame shows the face where the truth
// says, not where the fit was. A set pose starts there and turns about the upright pose.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/eval/ground_truth_sequence.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/fit_json.h"
#include "candide/synth/independent_truth.h"
#include "candide/texture/normalized_image.h"
#include "candide/texture/gray_image.h"
#include "test_support.h"

using namespace candide;

namespace {

std::string audrey() { return std::string(CANDIDE_ASSETS_DIR) + "/media/audrey.jpg"; }

// audrey.jpg's fit by the detector start (made once per test process): the texture's registration.
const std::string& audrey_fit() {
  static const std::string path = [] {
    const std::string p = test::temp_dir("synth_truth_fit") + "/fit.json";
    const auto r = test::run_candide("fit " + audrey() + " --detect -o " + p);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return p;
  }();
  return path;
}

// A frontal fit of the photo's face written by hand, for the tests that need a fit but not the
// detector's reading of the photo.
std::string frontal_fit(const std::string& dir) {
  Fit f;
  f.pose = Pose{0, 0, 0, 240, 300, 200};
  write_fit_file(dir + "/frontal_fit.json", f);
  return dir + "/frontal_fit.json";
}

}  // namespace

TEST(SynthIndependentTruth, UprightTruthIsUprightWithJawClosedAndFrameZeroShowsItThere) {
  const std::string dir = test::temp_dir("synth_truth_upright");
  const auto r = test::run_candide("synth --image " + audrey() + " --fit " + audrey_fit() +
                                   " --truth-pose upright --truth-shape 3 --frames 2 --renderer cpu -o " + dir + "/seq");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Model& model = test::real_model();
  const GroundTruthSequence seq = read_ground_truth_sequence(dir + "/seq", model);
  const Fit fit = read_fit_file(audrey_fit());

  // The truth file: rotation 0, every AU 0 (jaw drop too), the fit's place and size.
  const Eigen::VectorXd& b0 = seq.truth.rows[0].b;
  EXPECT_EQ(b0[0], 0.0);
  EXPECT_EQ(b0[1], 0.0);
  EXPECT_EQ(b0[2], 0.0);
  EXPECT_NEAR(b0[3], fit.pose.tx, 1e-6);
  EXPECT_NEAR(b0[4], fit.pose.ty, 1e-6);
  EXPECT_NEAR(b0[5], fit.pose.scale, 1e-6);
  ASSERT_NE(std::find(seq.truth.au_codes.begin(), seq.truth.au_codes.end(), "AUV11"), seq.truth.au_codes.end());
  for (int j = kPoseParams; j < b0.size(); ++j) EXPECT_EQ(b0[j], 0.0) << seq.truth.au_codes[j - kPoseParams];
  // σ is the prior's draw for seed 3, not the fit's: every unit set, within two spreads.
  const Eigen::VectorXd prior = prior_shape(model, 3);
  EXPECT_LT((seq.sigma - prior).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT((seq.sigma - shape_parameters_of(fit, model)).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LE(prior.cwiseAbs().maxCoeff(), 0.5);
  EXPECT_GT(prior.cwiseAbs().minCoeff(), 0.0);
  nlohmann::json j;
  std::ifstream(dir + "/seq/synth.json") >> j;
  EXPECT_EQ(j["truth_placement"]["pitch"], 0.0);
  EXPECT_EQ(j["truth_placement"]["shape_seed"], 3);

  // The fit read this face as pitched and with AUs: the test means something only if the
  // fit's placement and the truth's differ.
  ShapeBasis truth_basis(model, seq.truth.au_codes);
  truth_basis.set_shape_parameters(seq.sigma);
  const Eigen::VectorXd at_fit = fit_to_parameters(fit, truth_basis);
  const double apart_px = (project_parameters(at_fit, truth_basis) - seq.truth.vertices[0]).colwise().norm().mean();
  ASSERT_GT(at_fit.head<3>().cwiseAbs().maxCoeff(), 5.0) << "the fit is near upright: pick another photo";
  ASSERT_GT(apart_px, 3.0);

  // Frame 0 warped at its true fit is the photo warped at the photo's fit (its own σ)...
  ShapeBasis photo_basis(model, seq.truth.au_codes);
  photo_basis.set_shape_parameters(shape_parameters_of(fit, model));
  const Eigen::Matrix2Xd photo_points = project_parameters(fit_to_parameters(fit, photo_basis), photo_basis);
  const NormalizedImage ni(model);
  const cv::Mat frame0 = to_gray(cv::imread(dir + "/seq/frames/000000.png", cv::IMREAD_COLOR));
  const cv::Mat photo = to_gray(cv::imread(audrey(), cv::IMREAD_COLOR));
  const double at_truth = test::shape_free_correlation(ni, frame0, seq.truth.vertices[0], photo, photo_points);
  // ...and not at the fit's placement (what the frame would be if the fit's pose and AUs had
  // been drawn under the upright truth).
  const double at_fit_pose = test::shape_free_correlation(ni, frame0, project_parameters(at_fit, truth_basis), photo, photo_points);
  std::printf("fit's pose %.1f, %.1f, %.1f deg, its mesh %.1f px from the truth's; shape-free texture of frame 0 against "
              "the photo's: correlation %.4f at the truth, %.4f at the fit's pose and AUs\n",
              at_fit[0], at_fit[1], at_fit[2], apart_px, at_truth, at_fit_pose);
  // Shape-free textures of one face correlate highly anywhere near it: compare what is left.
  EXPECT_GT(at_truth, 0.97);
  EXPECT_LT(1 - at_truth, 0.1 * (1 - at_fit_pose));
}

TEST(SynthIndependentTruth, ASetPoseStartsThereAndTurnsAboutTheUprightHead) {
  const std::string dir = test::temp_dir("synth_truth_pose");
  const auto r = test::run_candide("synth --image " + audrey() + " --fit " + frontal_fit(dir) +
                                   " --truth-pose 12,-20 --truth-au AUV11=0.3 --rotation-range 20,35,10 --frames 2 "
                                   "--renderer cpu -o " + dir + "/seq");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const GroundTruthSequence seq = read_ground_truth_sequence(dir + "/seq", test::real_model());
  const Eigen::VectorXd& b0 = seq.truth.rows[0].b;
  EXPECT_EQ(b0[0], 12.0);
  EXPECT_EQ(b0[1], -20.0);
  EXPECT_EQ(b0[2], 0.0);
  for (int j = kPoseParams; j < b0.size(); ++j)
    EXPECT_EQ(b0[j], seq.truth.au_codes[j - kPoseParams] == "AUV11" ? 0.3 : 0.0) << seq.truth.au_codes[j - kPoseParams];
  nlohmann::json j;
  std::ifstream(dir + "/seq/synth.json") >> j;
  const auto& ranges = j["ranges"];
  EXPECT_EQ(ranges["rx"]["lo"], -20.0);
  EXPECT_EQ(ranges["rx"]["hi"], 20.0);
  EXPECT_EQ(ranges["ry"]["lo"], -35.0);
  EXPECT_EQ(ranges["ry"]["hi"], 35.0);
  EXPECT_EQ(ranges["rz"]["lo"], -10.0);
  EXPECT_EQ(ranges["rz"]["hi"], 10.0);
}

TEST(SynthIndependentTruth, BadTruthOptionsAreOneSentence) {
  const std::string dir = test::temp_dir("synth_truth_bad");
  const std::string base = "synth --image " + audrey() + " --fit " + frontal_fit(dir) + " --frames 2 --renderer cpu -o " + dir + "/seq ";
  const std::pair<std::string, std::string> cases[] = {
      {"--truth-pose 30,0", "beyond ±25°"},
      {"--truth-pose 1,2,3", "2 comma-separated numbers"},
      {"--truth-au AUV11=0.3", "give --truth-pose"},
      {"--truth-pose upright --truth-au AUV11=3", "outside its range"},
      {"--truth-pose upright --truth-au AUV11", "UNIT=VALUE"},
      {"--truth-pose upright --truth-au NOSUCH=0.1", "NOSUCH"},
      {"--truth-pose upright --random-shape 2", "--truth-shape"},
      {"--rotation-range 20,30", "3 comma-separated numbers"},
      {"--rotation-range 20,-1,15", "half ranges"},
  };
  for (const auto& [args, expected] : cases) {
    SCOPED_TRACE(args);
    const auto r = test::run_candide(base + args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/seq"));
}
