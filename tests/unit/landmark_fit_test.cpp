// Fitting pose and animation units to landmarks: known parameters are recovered from their own
// projection, exactly without noise and within stated tolerances with 0.5 px noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "candide/geometry/fit.h"
#include "candide/fit/landmark_fit.h"
#include "candide/fit/landmark_start.h"
#include "candide/io/pts_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

const ShapeBasis& basis() {
  static const ShapeBasis b(test::real_model(), default_animation_units());
  return b;
}

// b = [rx ry rz tx ty s | AUV11 AUV2 AUV14 AUV0 AUV3 AUV5].
Eigen::VectorXd known_b(int variant) {
  Eigen::VectorXd b(12);
  switch (variant) {
    case 0: b << 8, -15, 5, 180, 150, 95, 0.4, -0.2, 0.25, 0.15, -0.3, 0.45; break;
    case 1: b << -12, 25, -10, 210.5, 130.25, 140, 0.8, 0.5, -0.4, -0.3, 0.35, -0.5; break;
    case 2: b << 0, 0, 0, 360, 288, 300, 0, 0, 0, 0, 0, 0; break;
    default: b << 20, -30, 15, 90, 200, 60, 0.1, 0.9, 0.6, 0.7, 0.1, 0.2; break;
  }
  return b;
}

void expect_close(const Eigen::VectorXd& got, const Eigen::VectorXd& want, double deg, double px, double scale_rel,
                  double au) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], deg) << "rotation " << k;
  for (int k = 3; k < 5; ++k) EXPECT_NEAR(got[k], want[k], px) << "translation " << k;
  EXPECT_NEAR(got[5], want[5], scale_rel * want[5]) << "scale";
  for (int k = 6; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], au) << basis().unit_codes()[k - 6];
}

}  // namespace

TEST(LandmarkFit, RecoversKnownParametersWithoutNoise) {
  for (int v = 0; v < 4; ++v) {
    SCOPED_TRACE(v);
    const Eigen::VectorXd truth = known_b(v);
    const LandmarkFitResult r = fit_landmarks(basis(), project_parameters(truth, basis()));
    expect_close(r.b, truth, 1e-3, 1e-3, 1e-4 / truth[5], 1e-4);
    EXPECT_LT(r.rms, 1e-6);
    if (v != 2) {
      EXPECT_GT(r.initial_rms, 1.0);  // the linear start (α = 0) is not the answer
    }
    EXPECT_LE(r.iterations, 50);
  }
}

// Gaussian noise of σ = 0.5 px per coordinate, faces of 95 and 140 px per model unit (the
// mesh 115 and 170 px wide). Over 300 draws per face the worst errors were 0.68°, 0.18 px,
// 0.4% of the scale and 0.10 in a unit, and the RMS at most 0.78 px (≈ 0.5·√2, less what
// the 12 parameters absorb); the tolerances are about twice those.
TEST(LandmarkFit, RecoversKnownParametersWithHalfPixelNoise) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (int v : {0, 1}) {
    const Eigen::VectorXd truth = known_b(v);
    for (int draw = 0; draw < 10; ++draw) {
      SCOPED_TRACE(testing::Message() << "variant " << v << " draw " << draw);
      Eigen::Matrix2Xd target = project_parameters(truth, basis());
      for (int i = 0; i < target.cols(); ++i) target.col(i) += Eigen::Vector2d(noise(rng), noise(rng));
      const LandmarkFitResult r = fit_landmarks(basis(), target);
      expect_close(r.b, truth, 1.5, 0.4, 0.01, 0.2);
      EXPECT_LT(r.rms, 0.85);
    }
  }
}

TEST(LandmarkFit, ZeroWeightVerticesAreIgnored) {
  const Eigen::VectorXd truth = known_b(0);
  Eigen::Matrix2Xd target = project_parameters(truth, basis());
  std::vector<double> w(113, 1.0);
  for (int i = 0; i < 113; i += 3) {
    w[i] = 0;
    target.col(i) << 1e6, -1e6;  // garbage a weight of 0 must not see
  }
  target.col(0) << std::nan(""), HUGE_VAL;  // the GUI may leave unpinned points undefined
  expect_close(fit_parameters_to_landmarks(basis(), target, &w), truth, 1e-3, 1e-3, 1e-6, 1e-4);
}

// The GUI's vertex drag: start from the current fit, pin a few vertices, move one.
TEST(LandmarkFit, StartsFromAGivenFitAndFollowsAPinnedDrag) {
  const Eigen::VectorXd truth = known_b(0);
  Eigen::VectorXd start = truth;
  start[3] += 6;
  start[0] -= 4;
  start[6] = 0;
  const Eigen::VectorXd b = fit_parameters_to_landmarks(basis(), project_parameters(truth, basis()), nullptr, start);
  expect_close(b, truth, 1e-3, 1e-3, 1e-6, 1e-4);

  Eigen::Matrix2Xd target = project_parameters(truth, basis());
  std::vector<double> w(113, 0.0);
  for (int i : {0, 10, 14, 47, 21, 54}) w[i] = 1;
  w[10] = 10;                 // the chin, dragged 6 px down
  target(1, 10) += 6;
  const Eigen::VectorXd dragged = fit_parameters_to_landmarks(basis(), target, &w, truth);
  const Eigen::Matrix2Xd p = project_parameters(dragged, basis());
  EXPECT_NEAR(p(1, 10), target(1, 10), 0.5);
  EXPECT_THROW(fit_parameters_to_landmarks(basis(), target, nullptr, Eigen::VectorXd::Zero(5)), InputError);
}

TEST(LandmarkFit, UnitsStayInsideTheirRanges) {
  // The brow lowerer folds the mesh beyond +0.5; a target made with 0.9 must not pull it past.
  Eigen::VectorXd truth = known_b(0);
  const int brow = 6 + 4;  // AUV3
  ASSERT_EQ(basis().unit_codes()[4], "AUV3");
  truth[brow] = 0.9;
  const Eigen::VectorXd b = fit_parameters_to_landmarks(basis(), project_parameters(truth, basis()));
  for (int j = 0; j < basis().free_count(); ++j) {
    EXPECT_GE(b[6 + j], basis().range(j).lo);
    EXPECT_LE(b[6 + j], basis().range(j).hi);
  }
  EXPECT_DOUBLE_EQ(b[brow], basis().range(4).hi);
}

TEST(LandmarkFit, WrongInputsGiveOneSentence) {
  const Eigen::Matrix2Xd target = project_parameters(known_b(0), basis());
  try {
    fit_parameters_to_landmarks(basis(), target.leftCols(67));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("have 67 points, but the Candide model has 113 vertices"), std::string::npos)
        << e.what();
  }
  std::vector<double> few(113, 0.0);
  few[0] = few[10] = few[21] = 1;
  EXPECT_THROW(fit_parameters_to_landmarks(basis(), target, &few), InputError);  // 3 points, no start
  std::vector<double> negative(113, 1.0);
  negative[5] = -1;
  EXPECT_THROW(fit_parameters_to_landmarks(basis(), target, &negative), InputError);
  std::vector<double> short_weights(112, 1.0);
  EXPECT_THROW(fit_parameters_to_landmarks(basis(), target, &short_weights), InputError);
  Eigen::Matrix2Xd nan_target = target;
  nan_target(0, 3) = std::nan("");
  EXPECT_THROW(fit_parameters_to_landmarks(basis(), nan_target), InputError);
}

TEST(LandmarkFit, FromAPtsFile) {
  const std::string dir = test::temp_dir("landmark_fit_pts");
  const Eigen::VectorXd truth = known_b(1);
  write_pts(dir + "/face.pts", project_parameters(truth, basis()));
  const Fit fit = start_from_landmark_files(basis(), {dir + "/face.pts"}, ShapeMode::fixed).fits.at(0);
  // The file holds 9 significant digits, so the answer is as exact as that.
  EXPECT_NEAR(fit.pose.rx, truth[0], 1e-4);
  EXPECT_NEAR(fit.pose.ry, truth[1], 1e-4);
  EXPECT_NEAR(fit.pose.tx, truth[3], 1e-4);
  EXPECT_NEAR(fit.pose.scale, truth[5], 1e-4);
  EXPECT_NEAR(fit.au.at(test::real_model().animation_units[basis().unit_indices()[0]].name), truth[6], 1e-5);

  write_pts(dir + "/ibug68.pts", project_parameters(truth, basis()).leftCols(67));
  try {
    start_from_landmark_files(basis(), {dir + "/ibug68.pts"}, ShapeMode::fixed).fits.at(0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "The landmark file '" + dir + "/ibug68.pts' has 67 points; expected 113 (Candide-3) or 68 (iBUG).");
  }
}
