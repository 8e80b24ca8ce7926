// The person's shape units through the command line: `--init-landmarks` fits σ (fit and
// track), `--shape fixed` keeps it, σ reaches the fit JSON, the project and the CSV's
// sidecar (which `train` reads), `fit-shape` fits one σ to several files, `eval --start
// landmarks` runs the real landmark path, and bad landmark files are one sentence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "candide/fit/shape_from_landmarks.h"
#include "candide/geometry/fit.h"
#include "candide/io/fit_json.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/io/project_file.h"
#include "candide/io/pts_file.h"
#include "candide/io/shape_sidecar.h"
#include "test_support.h"

using namespace candide;
namespace fs = std::filesystem;

namespace {

const ShapeBasis& basis() {
  static const ShapeBasis b(test::real_model(), default_animation_units());
  return b;
}

// A person: every unit non-zero, |σ_j| ≤ 0.3.
Eigen::VectorXd person_sigma() {
  const int m = static_cast<int>(test::real_model().shape_units.size());
  Eigen::VectorXd s(m);
  for (int j = 0; j < m; ++j) s[j] = (j % 3 == 0 ? -1 : 1) * (0.08 + 0.02 * j);
  return s;
}

// Frame 0 of franck.mp4 is 360×288 (the still 720×576): a face in the middle of either.
Eigen::VectorXd pose_b(double yaw, double cx, double cy, double scale) {
  Eigen::VectorXd b(12);
  b << 3, yaw, -2, cx, cy, scale, 0.1, -0.1, 0.05, 0.0, 0.1, -0.05;
  return b;
}

Eigen::Matrix2Xd vertices_of(const Eigen::VectorXd& b, const Eigen::VectorXd& sigma) {
  ShapeBasis person = basis();
  person.set_shape_parameters(sigma);
  return project_parameters(b, person);
}

std::string still() { return std::string(CANDIDE_ASSETS_DIR) + "/media/franck_02045.jpg"; }
std::string video() { return std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4"; }

// The largest |σ error| over the units a view of this yaw sees well: all of them once the
// head is turned; the depth-only units ("Cheeks z", "Nose z-extension") are left out, since
// a near-frontal view shows them only as a pixel or two (they are checked from many views
// in shape_from_frames_test).
double max_sigma_error(const Eigen::VectorXd& got, const Eigen::VectorXd& want) {
  Eigen::VectorXd e = (got - want).cwiseAbs();
  for (int j : depth_only_shape_units(test::real_model())) e[j] = 0;
  return e.maxCoeff();
}

}  // namespace

TEST(ShapeCli, FitFromExactLandmarksReproducesSigmaAndFixedKeepsTheMeanShape) {
  const std::string dir = test::temp_dir("shape_cli_fit");
  const Eigen::VectorXd b = pose_b(15, 360, 290, 200);
  write_pts(dir + "/face.pts", vertices_of(b, person_sigma()));
  auto r = test::run_candide("fit " + still() + " --init-landmarks " + dir + "/face.pts -o " + dir + "/fit.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Fit fit = read_fit_file(dir + "/fit.json");
  const Eigen::VectorXd sigma = shape_parameters_of(fit, test::real_model());
  // Turned 15°, so every unit, the depth-only ones too, shows.
  EXPECT_LE((sigma - person_sigma()).cwiseAbs().maxCoeff(), 0.01) << sigma.transpose();
  EXPECT_EQ(fit.su.size(), person_sigma().size());

  r = test::run_candide("fit " + still() + " --init-landmarks " + dir + "/face.pts --shape fixed -o " + dir + "/fixed.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(read_fit_file(dir + "/fixed.json").su.empty()) << "--shape fixed fitted the shape";
}

TEST(ShapeCli, TrackWritesSigmaToProjectAndSidecarAndFixedKeepsTheProjects) {
  const std::string dir = test::temp_dir("shape_cli_track");
  const Model& model = test::real_model();
  write_pts(dir + "/a.pts", vertices_of(pose_b(10, 180, 150, 95), person_sigma()));
  auto r = test::run_candide("track " + video() + " --init-landmarks " + dir + "/a.pts --frames 0:3 -o " + dir +
                             "/a.csv --project " + dir + "/p.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto side = read_shape_sidecar(dir + "/a.csv", model);
  ASSERT_TRUE(side.has_value()) << "no " << shape_sidecar_path(dir + "/a.csv");
  EXPECT_LE(max_sigma_error(*side, person_sigma()), 0.01);
  const Eigen::VectorXd project_sigma = shape_parameters_of(load_project(dir + "/p.json").sigma, model, "p.json");
  EXPECT_LE(max_sigma_error(project_sigma, person_sigma()), 0.01);

  // Landmarks of the mean shape, tracked into the same project with the shape held: the
  // project's σ (the person's) stays, and is the one the CSV was made with.
  write_pts(dir + "/b.pts", vertices_of(pose_b(-5, 185, 150, 95), Eigen::VectorXd::Zero(person_sigma().size())));
  r = test::run_candide("track " + video() + " --init-landmarks " + dir + "/b.pts --shape fixed --frames 0:3 -o " + dir +
                        "/b.csv --project " + dir + "/p.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(shape_parameters_of(load_project(dir + "/p.json").sigma, model, "p.json"), project_sigma);
  EXPECT_EQ(*read_shape_sidecar(dir + "/b.csv", model), project_sigma);

  // `train` reads the sidecar: a broken one is one sentence naming it.
  test::write_text(shape_sidecar_path(dir + "/b.csv"), "{\"su\": {\"No such unit\": 0.1}}");
  r = test::run_candide("train --media " + video() + " --fits " + dir + "/b.csv -o " + dir + "/models");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(shape_sidecar_path(dir + "/b.csv")), std::string::npos) << r.err;
}

TEST(ShapeCli, FitShapeFitsOneSigmaToSeveral68PointFiles) {
  const std::string dir = test::temp_dir("shape_cli_fit_shape");
  fs::create_directories(dir + "/lm");
  int k = 0;
  for (double yaw : {-25.0, 0.0, 25.0}) {
    char name[64];
    std::snprintf(name, sizeof name, "/lm/frame_%06d.pts", 10 * k++);
    write_pts(dir + name, ibug68_from_vertices(vertices_of(pose_b(yaw, 180, 150, 100), person_sigma())));
  }
  const auto r = test::run_candide("fit-shape " + video() + " --landmarks " + dir + "/lm -o " + dir + "/fit.json --fits-dir " +
                                   dir + "/fits");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Eigen::VectorXd sigma = shape_parameters_of(read_fit_file(dir + "/fit.json"), test::real_model());
  const int cheeks = *test::real_model().find_shape_unit("Cheeks z");
  for (int j = 0; j < sigma.size(); ++j) {
    if (j == cheeks)
      EXPECT_EQ(sigma[j], 0.0) << "Cheeks z is no iBUG point's: it keeps its prior";
    else
      EXPECT_NEAR(sigma[j], person_sigma()[j], 0.01) << test::real_model().shape_units[j].name;
  }
  EXPECT_TRUE(fs::exists(dir + "/fits/frame_000020.json"));
  EXPECT_NE(r.out.find("--frames 0:"), std::string::npos) << r.out;
}

TEST(ShapeCli, LandmarksThatGiveNoShapeAreOneSentenceAndABoundIsAWarning) {
  const std::string dir = test::temp_dir("shape_cli_bad");
  Eigen::Matrix2Xd line(2, 113);
  for (int i = 0; i < 113; ++i) line.col(i) = Eigen::Vector2d(100 + 2 * i, 50 + 1.5 * i);
  write_pts(dir + "/line.pts", line);
  auto r = test::run_candide("fit " + still() + " --init-landmarks " + dir + "/line.pts -o " + dir + "/out.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'" + dir + "/line.pts' has its points on one line"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out.json"));

  // One file of 113, one of 68: fit-shape names the one that differs.
  write_pts(dir + "/a.pts", vertices_of(pose_b(0, 180, 150, 100), person_sigma()));
  write_pts(dir + "/b.pts", ibug68_from_vertices(vertices_of(pose_b(0, 180, 150, 100), person_sigma())));
  r = test::run_candide("fit-shape " + video() + " --landmarks " + dir + "/a.pts," + dir + "/b.pts -o " + dir + "/f.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'" + dir + "/b.pts' has 68 points"), std::string::npos) << r.err;

  // A face whose mouth is wider than the unit's range: σ ends at the bound, with a warning.
  Eigen::VectorXd wide = Eigen::VectorXd::Zero(person_sigma().size());
  const int mouth = *test::real_model().find_shape_unit("Mouth width");
  wide[mouth] = 1.6;
  write_pts(dir + "/wide.pts", vertices_of(pose_b(0, 360, 290, 200), wide));
  r = test::run_candide("fit " + still() + " --init-landmarks " + dir + "/wide.pts -o " + dir + "/wide.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: The shape unit 'Mouth width'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ended at its bound 1"), std::string::npos) << r.err;
}

TEST(ShapeCli, EvalStartsFromLandmarksThroughTheRealPathAndStatesIt) {
  // A short sequence of another person (audrey.jpg) with shape units of her own.
  const std::string dir = test::temp_dir("shape_cli_eval");
  ASSERT_NO_FATAL_FAILURE(test::make_random_shape_sequence(dir, 6, 4));
  const nlohmann::json synth = nlohmann::json::parse(test::read_text(dir + "/seq/synth.json"));
  auto r = test::run_candide("eval " + dir + "/seq --methods exhaustive --train-frames 3 --start landmarks --gnuplot /nonexistent -o " + dir +
                        "/report");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(test::read_text(dir + "/report/summary.json"));
  EXPECT_EQ(s["start"], "landmarks");
  EXPECT_TRUE(fs::exists(dir + "/report/frame0_true_vertices.pts"));
  EXPECT_LE(s["start_shape_unit_error"]["max"].get<double>(), 0.01) << s.dump(1);
  const auto& m = s["methods"]["exhaustive"];
  EXPECT_LE(m["frame0_vertex_px"].get<double>(), 0.2);
  EXPECT_GT(m["vertex_fraction_of_eye_distance"]["mean"].get<double>(), 0.0);
  EXPECT_GE(m["share_of_frames_above_threshold"].get<double>(), 0.0);
  EXPECT_NE(test::read_text(dir + "/report/summary.md").find("Start: landmarks"), std::string::npos);

  // --start truth states the truth start; an unknown start is refused.
  r = test::run_candide("eval " + dir + "/seq --methods exhaustive --train-frames 3 --start guess -o " + dir + "/r2");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--start"), std::string::npos) << r.err;
}
