// Fitting landmarks with the shape units σ solved too (the GUI's vertex drag with "shape"
// unlocked): a face made with known proportions is matched only when the shape columns are
// solved, the units keep to their range, and the weak pull holds σ where the points say
// nothing about it.
#include <gtest/gtest.h>

#include <cmath>

#include "candide/geometry/fit.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/fit/landmark_fit.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

ShapeBasis basis_with(const Eigen::VectorXd& sigma) {
  ShapeBasis b(test::real_model(), default_animation_units());
  b.set_shape_parameters(sigma);
  return b;
}

int unit(const std::string& name) { return *test::real_model().find_shape_unit(name); }

Eigen::VectorXd no_sigma() { return Eigen::VectorXd::Zero(static_cast<int>(test::real_model().shape_units.size())); }

// A face turned 15° and 8°, so that depth units show in the image too.
// b = [rx ry rz tx ty s | AUV11 AUV2 AUV14 AUV0 AUV3 AUV5].
Eigen::VectorXd turned_b() {
  Eigen::VectorXd b(12);
  b << 8, -15, 5, 180, 150, 95, 0.4, -0.2, 0.25, 0.15, -0.3, 0.45;
  return b;
}

// A person unlike the mean Candide face: a longer head, a wider mouth, lower eyes.
Eigen::VectorXd person_sigma() {
  Eigen::VectorXd s = no_sigma();
  s[unit("Head height")] = 0.25;
  s[unit("Mouth width")] = 0.3;
  s[unit("Eyes vertical position")] = -0.2;
  s[unit("Nose z-extension")] = 0.3;
  return s;
}

}  // namespace

// Measured: the mean face leaves 1.7 px RMS; with σ solved 0.05 px, the four units within
// 0.02 of the truth (the pull of μ = 1 costs the least visible one, the nose's depth, the
// most) and the others within 0.0032 of 0. The tolerances are about twice those.
TEST(LandmarkFitShape, RecoversAPersonsShapeUnitsOnlyWhenAskedTo) {
  const ShapeBasis mean = basis_with(no_sigma());
  const Eigen::Matrix2Xd target = project_parameters(turned_b(), basis_with(person_sigma()));
  Eigen::VectorXd start = turned_b();
  start[3] += 5;  // as after a drag: the pose a little off
  start[2] -= 3;

  const LandmarkFitResult pose_only = fit_landmarks(mean, target, nullptr, start);
  EXPECT_EQ(pose_only.sigma.size(), 0);
  EXPECT_GT(pose_only.rms, 1.0) << "the mean face cannot reach this person's vertices";

  const LandmarkFitResult r = fit_landmarks(mean, target, nullptr, start, ShapeUnitSolve{-1.0, 1.0, 1.0});
  ASSERT_EQ(r.sigma.size(), person_sigma().size());
  EXPECT_LT(r.rms, 0.1);
  for (const char* name : {"Head height", "Mouth width", "Eyes vertical position", "Nose z-extension"})
    EXPECT_NEAR(r.sigma[unit(name)], person_sigma()[unit(name)], 0.04) << name;
  for (int j = 0; j < r.sigma.size(); ++j)
    if (person_sigma()[j] == 0) {
      EXPECT_NEAR(r.sigma[j], 0.0, 0.01) << test::real_model().shape_units[j].name;
    }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.b[k], turned_b()[k], 0.02) << "rotation " << k;  // measured 0.0074°
  EXPECT_NEAR(r.b[5], turned_b()[5], 1e-4 * turned_b()[5]);                                  // measured 4.6e-5
  EXPECT_EQ(mean.shape_parameters(), no_sigma()) << "the basis is left as it was";
}

TEST(LandmarkFitShape, TheBlendedIbugPointsSolveTheShapeToo) {
  const ShapeBasis mean = basis_with(no_sigma());
  const Eigen::MatrixXd blend = ibug68_blend_matrix(mean.vertex_count());
  const Eigen::Matrix2Xd target = project_parameters(turned_b(), basis_with(person_sigma())) * blend.transpose();
  const LandmarkFitResult pose_only = fit_blended_landmarks(mean, blend, target, nullptr, turned_b());
  const LandmarkFitResult r = fit_blended_landmarks(mean, blend, target, nullptr, turned_b(), ShapeUnitSolve{});
  EXPECT_LT(r.rms, 0.5 * pose_only.rms);
  EXPECT_NEAR(r.sigma[unit("Mouth width")], 0.3, 0.02);  // measured 0.292
}

TEST(LandmarkFitShape, UnitsStayInsideTheRangeAsked) {
  Eigen::VectorXd wide = person_sigma();
  wide[unit("Mouth width")] = 0.6;
  const Eigen::Matrix2Xd target = project_parameters(turned_b(), basis_with(wide));
  const LandmarkFitResult r =
      fit_landmarks(basis_with(no_sigma()), target, nullptr, turned_b(), ShapeUnitSolve{-0.3, 0.3, 1.0});
  for (int j = 0; j < r.sigma.size(); ++j) {
    EXPECT_GE(r.sigma[j], -0.3);
    EXPECT_LE(r.sigma[j], 0.3);
  }
  EXPECT_DOUBLE_EQ(r.sigma[unit("Mouth width")], 0.3);
}

// The start σ is the basis' own; a unit that no weighted vertex can show (a depth unit in a
// frontal view: weak perspective drops z) stays exactly there, and a strong pull holds all of σ.
TEST(LandmarkFitShape, ThePullHoldsSigmaAtTheBasisOwn) {
  Eigen::VectorXd start_sigma = no_sigma();
  start_sigma[unit("Cheeks z")] = 0.2;
  start_sigma[unit("Head height")] = -0.1;
  const ShapeBasis person = basis_with(start_sigma);
  Eigen::VectorXd frontal = turned_b();
  frontal.head(3).setZero();
  Eigen::Matrix2Xd target = project_parameters(frontal, person);
  target(1, 10) += 8;  // the chin dragged down
  std::vector<double> w(113, 0.0);
  for (int i : {10, 14, 21, 47, 54, 0}) w[i] = 1;

  const LandmarkFitResult free = fit_landmarks(person, target, &w, frontal, ShapeUnitSolve{-1.0, 1.0, 1.0});
  EXPECT_NEAR(free.sigma[unit("Cheeks z")], 0.2, 1e-9);
  EXPECT_NEAR(project_parameters(free.b, basis_with(free.sigma))(1, 10), target(1, 10), 0.5);

  const LandmarkFitResult held = fit_landmarks(person, target, &w, frontal, ShapeUnitSolve{-1.0, 1.0, 1e9});
  EXPECT_LT((held.sigma - start_sigma).cwiseAbs().maxCoeff(), 1e-4);
  // Measured: the weak pull lets the drag move the head height by 0.015.
  EXPECT_GT((free.sigma - start_sigma).cwiseAbs().maxCoeff(), 0.005) << "a weak pull lets the drag move σ";
}

TEST(LandmarkFitShape, AnEmptyRangeOrABadPullIsOneSentence) {
  const ShapeBasis mean = basis_with(no_sigma());
  const Eigen::Matrix2Xd target = project_parameters(turned_b(), mean);
  for (const ShapeUnitSolve& bad : {ShapeUnitSolve{0.5, -0.5, 1.0}, ShapeUnitSolve{-1.0, 1.0, -1.0},
                                    ShapeUnitSolve{-1.0, 1.0, std::nan("")}})
    EXPECT_THROW(fit_landmarks(mean, target, nullptr, turned_b(), bad), InputError);
}
